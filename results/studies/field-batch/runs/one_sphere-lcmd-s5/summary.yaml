experiences: 3001
completed: true
final_rmse: 0.030709629043631913
evaluations: 30
