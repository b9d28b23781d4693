experiences: 3001
completed: true
final_rmse: 0.02334055263253723
evaluations: 30
