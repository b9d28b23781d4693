experiences: 3001
completed: true
final_rmse: 0.021565204224842215
evaluations: 30
