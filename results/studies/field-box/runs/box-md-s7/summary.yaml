experiences: 1001
completed: true
final_rmse: 0.01815034359245756
evaluations: 20
