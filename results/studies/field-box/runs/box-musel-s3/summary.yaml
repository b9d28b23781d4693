experiences: 1001
completed: true
final_rmse: 0.019012410154505714
evaluations: 20
