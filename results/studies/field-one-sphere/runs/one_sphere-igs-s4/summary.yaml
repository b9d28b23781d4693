experiences: 3001
completed: true
final_rmse: 0.021955646752336796
evaluations: 30
