# Learning progress of every region after a training round (regions over raw alpha x pos_x x pos_y).
uint32 iteration
uint32[3] bins                # regions per axis (alpha, pos_x, pos_y)
float64[] learning_progress   # bins[0]*bins[1]*bins[2] values, C order, in [1e-4, 1]
float64[] mean_error          # latest E^t(r) per region [m]; NaN where a region holds no sample
uint32[] history_length       # error-history points per region (<= p)
