experiences: 3001
completed: true
final_rmse: 0.028595934453725737
evaluations: 30
