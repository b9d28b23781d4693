experiences: 3001
completed: true
final_rmse: 0.028638286597843975
evaluations: 30
