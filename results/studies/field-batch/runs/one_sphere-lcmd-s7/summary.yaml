experiences: 3001
completed: true
final_rmse: 0.029695217184371007
evaluations: 30
