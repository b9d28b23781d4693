experiences: 1001
completed: true
final_rmse: 0.016737691887981403
evaluations: 20
