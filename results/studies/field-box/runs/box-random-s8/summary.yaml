experiences: 1001
completed: true
final_rmse: 0.019609513512962695
evaluations: 20
