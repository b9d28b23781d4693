experiences: 1001
completed: true
final_rmse: 0.01794631657493881
evaluations: 20
