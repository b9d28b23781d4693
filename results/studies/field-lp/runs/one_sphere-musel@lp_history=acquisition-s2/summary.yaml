experiences: 3001
completed: true
final_rmse: 0.02834061959256711
evaluations: 30
