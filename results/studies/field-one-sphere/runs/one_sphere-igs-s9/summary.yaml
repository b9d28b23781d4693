experiences: 3001
completed: true
final_rmse: 0.022246920696903857
evaluations: 30
