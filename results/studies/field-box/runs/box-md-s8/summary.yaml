experiences: 1001
completed: true
final_rmse: 0.017637819136662635
evaluations: 20
