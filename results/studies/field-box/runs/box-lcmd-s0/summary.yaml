experiences: 1001
completed: true
final_rmse: 0.016628385081509343
evaluations: 20
