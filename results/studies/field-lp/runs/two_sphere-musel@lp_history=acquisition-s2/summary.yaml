experiences: 3001
completed: true
final_rmse: 0.020223537334377147
evaluations: 30
