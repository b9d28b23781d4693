experiences: 3001
completed: true
final_rmse: 0.027786190148479963
evaluations: 30
