"""The selection wing: which executions to make next (paper Sec. 3.4-3.5, Eqs. 3-8, Algorithm 1 lines 6-8) and
the peers' ways of choosing them.

Model uncertainty U_model(x) = sigma(x) * l(x) * LP(x) (Eq. 8) is the total predictive std (Eq. 3) divided by the
data-uncertainty estimate U_data = 1 / (l LP) (Eq. 4), with l the minimum distance to the training inputs (Eq. 5)
and LP the region-wise learning progress (Eqs. 6-7).

  strategies         the strategies' names and factors, and the check of a request (light: no numpy beyond)
  config             the selector's settings: LP's readings and MD's space
  distance           l(x), MD: the distance to the nearest training input
  learning_progress  LP per region from the model's errors
  utility            a strategy's score, the greedy top-k and the record of a selection
  selector           the two-phase Selector both backends drive (LP, candidates; then the picks)
  greedy_sampling    peers GSy and iGS (Wu, Lin & Huang 2019)
  kernel_batch       peers LCMD, BAIT, MaxDet and k-means++ through bmdal_reg (loaded only when asked for: torch)
  prediction_oriented  peers IVR and EPIG from the learner's joint posterior over candidates and reference inputs

Shapes: C candidates, N training inputs, R = prod(bins) regions; raw inputs are rows of the task's input dimensions
and encoded inputs rows of the model's inputs (push tasks: (alpha, x, y) and (sin a, cos a, x, y on the unit box)),
see musel_ros.task.
"""
