experiences: 1001
completed: true
final_rmse: 0.0168183311632457
evaluations: 20
