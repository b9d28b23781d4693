experiences: 3001
completed: true
final_rmse: 0.029280967840337496
evaluations: 30
