experiences: 1001
completed: true
final_rmse: 0.019453234606198768
evaluations: 20
