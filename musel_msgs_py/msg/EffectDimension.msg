# One effect dimension of a task (musel_ros.task.EffectDimension); effect rows list the dimensions in order.
string name          # e.g. dx
string unit          # e.g. m
