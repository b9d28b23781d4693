experiences: 3001
completed: true
final_rmse: 0.025611092591465816
evaluations: 30
