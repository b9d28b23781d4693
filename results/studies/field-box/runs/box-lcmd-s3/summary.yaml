experiences: 1001
completed: true
final_rmse: 0.01830904344602786
evaluations: 20
