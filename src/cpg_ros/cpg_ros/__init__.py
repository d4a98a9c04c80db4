"""ROS 2 node that runs the cpg_core network and publishes sensor_msgs/JointState joint targets."""
