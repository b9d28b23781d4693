experiences: 1001
completed: true
final_rmse: 0.01884367541111222
evaluations: 20
