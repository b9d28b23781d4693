experiences: 3001
completed: true
final_rmse: 0.024088636371982938
evaluations: 30
