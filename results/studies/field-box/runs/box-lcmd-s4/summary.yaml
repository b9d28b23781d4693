experiences: 1001
completed: true
final_rmse: 0.016961291038565487
evaluations: 20
