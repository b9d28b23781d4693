experiences: 3001
completed: true
final_rmse: 0.031780511548846216
evaluations: 30
