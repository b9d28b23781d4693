experiences: 1001
completed: true
final_rmse: 0.019295619604703943
evaluations: 20
