"""The learner_node package: the SVDKL effect model served over ROS 2."""
