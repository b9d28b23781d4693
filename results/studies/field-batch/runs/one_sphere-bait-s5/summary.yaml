experiences: 3001
completed: true
final_rmse: 0.029671081788245294
evaluations: 30
