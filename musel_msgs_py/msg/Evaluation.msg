# Test-grid evaluation of the model after an iteration.
uint32 iteration
uint32 n_train          # training-set size at evaluation
uint32 n_test           # test-grid points
float64 rmse            # RMSE over all test points and both effect components [m]
float64[2] rmse_per_output  # (dx, dy) [m]
