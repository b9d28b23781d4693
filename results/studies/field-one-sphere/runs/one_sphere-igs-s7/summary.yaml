experiences: 3001
completed: true
final_rmse: 0.02152610866657617
evaluations: 30
