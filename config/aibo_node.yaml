# aibo_node (`ros2 run aibo_bridge aibo_node`): drives a Sony AIBO ERS-7 over URBI 1 (TCP).
# These are the defaults of every parameter (the node reads this file at start-up; one source of truth).
# Override with `--ros-args -p host:=<robot address>` or pass an edited copy with `--ros-args --params-file FILE`.
# `/**` matches the node under any name or namespace.
/**:
  ros__parameters:
    host: 127.0.0.1                  # the robot's (or mock_urbi_server's) address
    port: 54000                      # URBI's TCP port
    profile: aibo_ers7               # joints, URBI devices, sign/offset/range: config/aibo_ers7.yaml
    base_frame_id: base_link         # header.frame_id of `imu` (the trunk, as sim_node's base_frame_id)
    frame_period_s: 0.032              # s between joint frames: the ERS-7 servo buffer (31.25 Hz)
    value_decimals: 3                # decimals of every degree value sent (0.001 deg)
    connect_timeout_s: 2.0             # s for TCP connect, for the banner's ident line, and for a blocked write
    reconnect_backoff_initial_s: 0.25  # s before the first reconnect attempt; doubles after every failure
    reconnect_backoff_max_s: 5.0       # s, cap of the reconnect back-off
    reconnect_backoff_reset_after_s: 3.0  # s a connection must stay up with read-back arriving before a failure
                                     # starts the back-off afresh (a server that accepts and closes backs off)
    targets_timeout_s: 0.5             # s without new joint_targets (CPG node gone) -> no frames: the servos hold
    silence_timeout_s: 1.0             # s without any byte from the robot (it streams every 32 ms) -> reconnect
    ping_period_s: 1.0                 # s between tagged round-trip queries (latency on /diagnostics)
    diagnostics_period_s: 1.0          # s between /diagnostics messages
    motors_off_on_shutdown: true     # send `motors off;` before closing (the robot goes limp)
    realtime_priority: 0             # > 0: SCHED_FIFO priority of the frame thread (needs CAP_SYS_NICE); 0 = off
    reject_log_period_s: 2.0         # s: the same rejection is logged once in this time; robot errors,
                                     # connects and disconnects at most once per kind in this time
