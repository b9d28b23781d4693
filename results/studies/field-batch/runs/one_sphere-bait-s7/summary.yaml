experiences: 3001
completed: true
final_rmse: 0.030787258132449955
evaluations: 30
