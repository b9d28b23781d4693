# One input dimension of a task (musel_ros.task.InputDimension); raw input rows list the dimensions in order.
string name          # e.g. alpha
string unit          # e.g. rad
string kind          # angle (encoded as sin, cos) or linear (scaled to [0, 1] over [lower, upper])
float64 lower
float64 upper
