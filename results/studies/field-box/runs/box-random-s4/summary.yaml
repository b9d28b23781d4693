experiences: 1001
completed: true
final_rmse: 0.020116842193168047
evaluations: 20
