experiences: 1001
completed: true
final_rmse: 0.01746915978821432
evaluations: 20
