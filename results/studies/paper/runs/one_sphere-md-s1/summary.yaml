experiences: 3001
completed: true
final_rmse: 0.024972246870476254
evaluations: 30
