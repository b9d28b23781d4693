experiences: 3001
completed: true
final_rmse: 0.030008579472018255
evaluations: 30
