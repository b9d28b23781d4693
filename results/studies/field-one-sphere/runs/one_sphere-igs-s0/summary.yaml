experiences: 3001
completed: true
final_rmse: 0.022742513029474824
evaluations: 30
