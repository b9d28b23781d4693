experiences: 1001
completed: true
final_rmse: 0.017284962467157817
evaluations: 20
