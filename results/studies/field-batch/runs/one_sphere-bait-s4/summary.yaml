experiences: 3001
completed: true
final_rmse: 0.030243572712016154
evaluations: 30
