"""PyBullet simulation of a Sony AIBO ERS-7 driven by joint targets over ROS 2."""
