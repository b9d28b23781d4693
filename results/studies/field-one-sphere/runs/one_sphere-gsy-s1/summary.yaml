experiences: 3001
completed: true
final_rmse: 0.02835239777268945
evaluations: 30
