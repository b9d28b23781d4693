experiences: 3001
completed: true
final_rmse: 0.02814908467515314
evaluations: 30
