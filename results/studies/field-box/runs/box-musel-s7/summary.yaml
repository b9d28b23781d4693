experiences: 1001
completed: true
final_rmse: 0.016899219950040102
evaluations: 20
