experiences: 3001
completed: true
final_rmse: 0.030817484301415333
evaluations: 30
