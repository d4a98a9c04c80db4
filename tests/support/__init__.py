"""Shared helpers for the test suite: start nodes the way `ros2 run` does, wait on events with deadlines."""
