experiences: 3001
completed: true
final_rmse: 0.021973332624812592
evaluations: 30
