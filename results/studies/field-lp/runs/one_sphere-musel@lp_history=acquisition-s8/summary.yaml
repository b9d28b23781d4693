experiences: 3001
completed: true
final_rmse: 0.027437362539574007
evaluations: 30
