experiences: 3001
completed: true
final_rmse: 0.029531452892976498
evaluations: 30
