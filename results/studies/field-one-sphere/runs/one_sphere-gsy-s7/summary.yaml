experiences: 3001
completed: true
final_rmse: 0.029341238015852564
evaluations: 30
