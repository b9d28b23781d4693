experiences: 3001
completed: true
final_rmse: 0.024098326708054115
evaluations: 30
