experiences: 3001
completed: true
final_rmse: 0.02150100363035976
evaluations: 30
