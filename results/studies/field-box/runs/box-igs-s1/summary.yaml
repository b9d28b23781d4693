experiences: 1001
completed: true
final_rmse: 0.016310137378015854
evaluations: 20
