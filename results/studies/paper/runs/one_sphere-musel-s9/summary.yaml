experiences: 3001
completed: true
final_rmse: 0.02243386693521315
evaluations: 30
