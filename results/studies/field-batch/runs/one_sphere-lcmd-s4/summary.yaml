experiences: 3001
completed: true
final_rmse: 0.029687665723745798
evaluations: 30
