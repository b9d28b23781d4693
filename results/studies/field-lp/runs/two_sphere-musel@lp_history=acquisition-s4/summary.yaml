experiences: 3001
completed: true
final_rmse: 0.025424016642431324
evaluations: 30
