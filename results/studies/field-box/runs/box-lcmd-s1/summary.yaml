experiences: 1001
completed: true
final_rmse: 0.01619160763156216
evaluations: 20
