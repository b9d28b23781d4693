experiences: 3001
completed: true
final_rmse: 0.029304817247289592
evaluations: 30
