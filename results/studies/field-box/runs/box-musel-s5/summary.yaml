experiences: 1001
completed: true
final_rmse: 0.018126893071015306
evaluations: 20
