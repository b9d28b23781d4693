experiences: 3001
completed: true
final_rmse: 0.030564783606925838
evaluations: 30
