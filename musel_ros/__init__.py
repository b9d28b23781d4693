"""MUSEL core: the algorithm, the model, the simulated world and the log, free of ROS."""
