"""The sim_node package: the pybullet world served over ROS 2."""
