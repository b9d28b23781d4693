experiences: 3001
completed: true
final_rmse: 0.03198133394356817
evaluations: 30
