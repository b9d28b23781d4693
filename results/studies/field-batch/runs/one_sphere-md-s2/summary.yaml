experiences: 3001
completed: true
final_rmse: 0.027435265386112618
evaluations: 30
