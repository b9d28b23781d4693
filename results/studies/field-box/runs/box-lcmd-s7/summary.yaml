experiences: 1001
completed: true
final_rmse: 0.01752510933299778
evaluations: 20
