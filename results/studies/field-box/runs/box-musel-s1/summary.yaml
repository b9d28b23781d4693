experiences: 1001
completed: true
final_rmse: 0.017931184350079354
evaluations: 20
