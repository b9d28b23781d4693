experiences: 3001
completed: true
final_rmse: 0.03274884201888291
evaluations: 30
