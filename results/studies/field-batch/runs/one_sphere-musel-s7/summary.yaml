experiences: 3001
completed: true
final_rmse: 0.0299673841874395
evaluations: 30
