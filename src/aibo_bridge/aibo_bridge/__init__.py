"""ROS 2 bridge that drives a real Sony AIBO ERS-7 over the URBI 1 TCP protocol, plus a mock URBI server for dry
runs."""
