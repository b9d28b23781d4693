"""The selector_node package: MUSEL sample selection served over ROS 2."""
