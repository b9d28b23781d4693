experiences: 1001
completed: true
final_rmse: 0.018463309152535894
evaluations: 20
