experiences: 3001
completed: true
final_rmse: 0.021670216314651505
evaluations: 30
