experiences: 1001
completed: true
final_rmse: 0.019168243015130173
evaluations: 20
