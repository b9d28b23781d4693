experiences: 3001
completed: true
final_rmse: 0.024681471562590707
evaluations: 30
