experiences: 1001
completed: true
final_rmse: 0.01689501745458423
evaluations: 20
