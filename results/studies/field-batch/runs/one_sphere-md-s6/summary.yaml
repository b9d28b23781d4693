experiences: 3001
completed: true
final_rmse: 0.03055991660807257
evaluations: 30
