experiences: 3001
completed: true
final_rmse: 0.027965772252415654
evaluations: 30
