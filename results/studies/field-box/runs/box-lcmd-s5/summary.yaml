experiences: 1001
completed: true
final_rmse: 0.01624166735517446
evaluations: 20
