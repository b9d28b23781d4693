experiences: 1001
completed: true
final_rmse: 0.01756686540769466
evaluations: 20
