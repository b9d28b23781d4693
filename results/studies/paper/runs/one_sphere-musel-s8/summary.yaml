experiences: 3001
completed: true
final_rmse: 0.024956939168559695
evaluations: 30
