# Evaluation of the model after an iteration (musel_ros.run.measures).
uint32 iteration
uint32 n_train          # training-set size at evaluation
uint32 n_test           # test-grid points
float64 rmse            # RMSE over all test points and effect components, in their unit (push tasks: m)
float64[] rmse_per_output   # one per effect dimension, each in its unit
float64 nrmse           # units-free: each effect's RMSE over its spread on the test grid, RMS over effects
float64 nll             # mean Gaussian NLL of the true effects per point and output [nats, effects in m]
float64 within_1_sigma  # share of errors within 1 predictive std (68.3 % if calibrated)
float64 within_2_sigma  # share of errors within 2 predictive std (95.4 % if calibrated)
float64 sigma_error_spearman  # Spearman rank correlation of sigma(x) with the error norm
string measure          # what rmse .. sigma_error_spearman measure: grid, holdout or prequential
float64 holdout_rmse    # over the held-out set (NaN: the run has none)
float64 prequential_rmse  # each experience since the last evaluation predicted before it was learned
uint32 n_prequential    # how many experiences that was
float64 max_sigma       # the largest sigma over the run's stop set (unlabelled random inputs)
float64 prediction_change  # units-free RMS change of the stop set's predicted effects since the last evaluation
