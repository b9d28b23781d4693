experiences: 3001
completed: true
final_rmse: 0.023405207585138737
evaluations: 30
