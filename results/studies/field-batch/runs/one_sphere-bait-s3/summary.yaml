experiences: 3001
completed: true
final_rmse: 0.031538356625042084
evaluations: 30
