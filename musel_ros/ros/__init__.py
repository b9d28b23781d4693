"""The ROS wing: the only part of musel_ros that imports rclpy or musel_msgs. Node support (parameters, limits, the
main loop), the task-description client, record <-> message conversion, the graph as a run backend, and process
helpers. The nodes (sim_node, learner_node, selector_node) and the orchestrator build on it; the core never does."""
