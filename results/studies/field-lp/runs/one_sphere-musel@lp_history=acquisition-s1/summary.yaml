experiences: 3001
completed: true
final_rmse: 0.0277475092497986
evaluations: 30
