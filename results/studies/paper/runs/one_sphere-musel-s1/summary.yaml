experiences: 3001
completed: true
final_rmse: 0.022838513837414812
evaluations: 30
