# Learning progress of every region after a training round (regions: a grid over the raw input box).
uint32 iteration
uint32[] bins                 # regions per input dimension (push tasks: alpha, pos_x, pos_y)
float64[] learning_progress   # bins[0]*bins[1]*bins[2] values, C order, in [1e-4, 1]
float64[] mean_error          # latest E^t(r) per region (effect units); NaN where a region holds no sample
uint32[] history_length       # error-history points per region (<= p)
