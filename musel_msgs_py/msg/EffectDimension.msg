# One effect dimension of a task (musel_ros.task.EffectDimension); effect rows list the dimensions in order.
string name          # e.g. dx
string unit          # e.g. m
float64 scale        # its typical size in that unit (the model divides it by this); 0: not declared, the run measures it
