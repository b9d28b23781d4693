experiences: 1001
completed: true
final_rmse: 0.01755445036723764
evaluations: 20
