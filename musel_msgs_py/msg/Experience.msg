# One executed experience of the active-learning loop, as logged and published.
uint32 iteration               # loop iteration (0 for the m_init random ones)
string strategy                # selection strategy that chose the input
float64[] input_raw            # the task's input dimensions (push tasks: alpha [rad], pos_x [m], pos_y [m])
float64[] input_encoded        # what the model sees (push tasks: sin alpha, cos alpha, x and y on the unit box)
float64[] effect               # the task's effect dimensions (push tasks: dx, dy [m])
float64[] predicted            # the model's effect at the input just before it was learned (effect - predicted: the
                               # prequential error); empty for the m_init random experiences
float64 sigma                  # total predictive std at the pick [m]
float64 min_distance           # MD: distance to the nearest training input (encoded space)
float64 learning_progress      # LP of the pick's region, in [1e-4, 1]
float64 utility                # the strategy's score of the pick: U_model = sigma * MD * LP for musel
bool settled                   # the push came to rest within the time cap
float64 train_time             # wall time of the training round before the pick [s]
float64 select_time            # wall time of the selection [s]
float64 push_time              # wall time of the push [s]
bool failed                    # the execution failed after it started: not learned (failure says why)
string failure
uint32 attempt                 # 0: the input's first execution; n: its n-th retry
