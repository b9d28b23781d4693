experiences: 1001
completed: true
final_rmse: 0.017738825199176775
evaluations: 20
