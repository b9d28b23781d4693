experiences: 3001
completed: true
final_rmse: 0.028075732626251907
evaluations: 30
