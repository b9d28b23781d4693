experiences: 3001
completed: true
final_rmse: 0.027414039012784913
evaluations: 30
