experiences: 3001
completed: true
final_rmse: 0.02929457867919435
evaluations: 30
