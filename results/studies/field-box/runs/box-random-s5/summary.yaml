experiences: 1001
completed: true
final_rmse: 0.019703186655209155
evaluations: 20
