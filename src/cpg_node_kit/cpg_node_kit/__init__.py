"""What the workspace's nodes share (no base class): `run_node` (main and shutdown), `declare_parameters`
(YAML defaults and descriptions), `RejectionLog`, `diagnostic_status`, `summarise` (sample windows) and, for the
two bridges, `JointTargetContract`. Modules without rclpy (stop, stats, joint_targets, yaml_descriptions) can be
imported before rclpy is."""
