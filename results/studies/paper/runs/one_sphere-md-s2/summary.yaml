experiences: 3001
completed: true
final_rmse: 0.023695846201007342
evaluations: 30
