experiences: 3001
completed: true
final_rmse: 0.0349885743429754
evaluations: 30
