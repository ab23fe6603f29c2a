"""ROS 2 nodes: thin rclpy adapters over the models and the lockstep protocol (one process each)."""
