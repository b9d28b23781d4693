"""The experiment_node package: a MUSEL run (musel-run's Algorithm 1 on the graph) served as a ROS 2 action."""
