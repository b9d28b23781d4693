experiences: 3001
completed: true
final_rmse: 0.031588834185611994
evaluations: 30
