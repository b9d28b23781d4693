experiences: 3001
completed: true
final_rmse: 0.028688829862907415
evaluations: 30
