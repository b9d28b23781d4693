experiences: 3001
completed: true
final_rmse: 0.027654339720104792
evaluations: 30
