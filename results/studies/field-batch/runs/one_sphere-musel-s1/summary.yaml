experiences: 3001
completed: true
final_rmse: 0.03105350861870513
evaluations: 30
