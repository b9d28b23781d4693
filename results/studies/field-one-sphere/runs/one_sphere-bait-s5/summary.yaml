experiences: 3001
completed: true
final_rmse: 0.029929897333506324
evaluations: 30
