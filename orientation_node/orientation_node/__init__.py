"""orientation_node: rotation conversions for ROS 2 and a plain-Python rotation library."""
