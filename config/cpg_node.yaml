# Parameters of cpg_ros/cpg_node, in the ROS 2 params-file format (`--params-file`), and the node's ONLY
# source of defaults: the node reads this file (cpg_core.config.load_yaml) and declares every parameter with
# the value below, so running it without a params file behaves exactly like running it with this one.
# `/**` matches the node under any name or namespace (e.g. `--ros-args -r __ns:=/robot1`).
#
# Units: SI (Hz, seconds); the amplitude is a dimensionless scale of the nominal swing (1.0 = paper eq. 4).
# Ranges are inclusive [min, max]; a command or parameter outside them is rejected with the reason and the
# current motion is kept. Parameters marked (read-only) are fixed at start-up.
/**:
  ros__parameters:
    # --- what the CPG does (settable at run time: `ros2 param set`, or the cpg/* command topics) ---
    gait: walk                    # one of the gaits in gaits_file (walk, trot, pace, bound), or auto: a cmd_vel
                                  # drive picks walk or trot by its speed (steering_file's auto_gait)
    amplitude: 1.0                # swing scale; 1.0 = the paper's eq. (4) joint ranges
    frequency_hz: 0.0             # gait cycle frequency, Hz; 0.0 = the mapping's own frequency (2.0 Hz for the
                                  # shipped mappings), so the mapping file stays its one source

    # --- allowed command ranges (read-only) ---
    # frequency_range_hz and amplitude_range are parameters of the node too (`ros2 param get`), but their one
    # source is network_file's `commands:` section (config/cpg_network.yaml), which every user of the controller
    # reads; give them here or with -p only to narrow them for one node.
    rate_range_hz: [10.0, 1000.0]    # publish rate of joint_targets

    # --- loop timing ---
    rate_hz: 200.0                # joint_targets publish rate (settable at run time within rate_range_hz)
    state_rate_hz: 50.0           # cpg/state and cpg/outputs publish rate (read-only; at most rate_hz)
    max_tick_advance_s: 0.05      # (read-only) longest time the network advances in one tick (at least two
                                  # periods): after a stall or a /clock jump it advances by at most this, s (not
                                  # the integration sub-step: cpg_network.yaml integration.max_step_s)
    diagnostics_period_s: 1.0     # (read-only) /diagnostics period, wall time (also while /clock is paused)
    reject_log_period_s: 1.0      # (read-only) the same rejected command within this time is logged once, s
    realtime_priority: 0          # (read-only) 1-99: the tick's thread on SCHED_FIFO at this priority (as
                                  # ros2_control's thread_priority), the node's other threads one below, so other
                                  # processes cannot delay a tick; 0: off.
                                  # Needs root, CAP_SYS_NICE or an rtprio limit; refused: a warning, normal scheduling
    cpu_affinity: -1              # (read-only) on wall-clock time, the CPU the tick's thread stays on (as
                                  # ros2_control's cpu_affinity), e.g. a core kept free with isolcpus; -1: any CPU

    # --- which robot, network and mapping (read-only) ---
    profile: aibo_ers7            # robot profile: joint names, order and limits (config/aibo_ers7.yaml)
    gaits_file: gaits.yaml        # gait table (phase lags per leg)
    network_file: cpg_network.yaml  # oscillator parameters
    # Output mapping profile, config/mapping_<name>.yaml. sim_feet = the simulated ERS-7's foot-path mapping for
    # all four gaits (each foot on a locus under its hip, cpg_core/foot_path.py; what holds where: that file's
    # header and `sim_gait_grid`). sim_gaits = the same robot's joint-space mapping (eq. (4) re-tuned per gait:
    # faster, off its footfall pattern in most of the command range); sim_tuned = eq. (4) with only the hind
    # knees re-phased for walk and trot; `paper` is eq. (4) exactly as published; `reference` is derived from
    # the trajectory-based reference gait.
    mapping: sim_feet
    # (read-only) true: slew-limit every joint target to the profile's max_velocity, so joint_targets never ask
    # a servo for more than it can do (cpg_core/limits.py). false (default): the raw eq. (4) targets, up to ~2x
    # the knees' limit at 2 Hz (~9x at 5 Hz x 1.5); the servos saturate at max_velocity (the simulated ones do
    # so by model) and the shipped mappings were tuned on exactly that: limited, the sim_tuned walk drops from
    # 0.32 to 0.12 m/s with a 0.12-cycle lag error. /diagnostics reports the commanded/limit ratio either way.
    # The sans-ROS runner and the tuner read this same value.
    limit_joint_velocity: false

    # --- cmd_vel steering (read-only; cpg_ros.cmd_vel, cpg_core.steering, config/steering.yaml) ---
    cmd_vel_stamped: false        # false: cmd_vel is geometry_msgs/Twist; true: geometry_msgs/TwistStamped
    cmd_vel_timeout_s: 0.5        # no cmd_vel for this long while driving -> ramp to the stance pose
    feedback: imu                 # heading feedback: imu (sensor_msgs/Imu), odom (nav_msgs/Odometry) or none
    feedback_timeout_s: 0.5       # feedback older than this -> open loop (said on /diagnostics)
    steering_file: steering.yaml  # gains, limits and stride/turn joints; speed map config/speed_map_<mapping>.yaml

    # --- sensory feedback (cpg_ros.sensory_feedback, cpg_core.feedback; README "Sensory feedback") ---
    sensory_feedback: false       # foot_contacts -> oscillator phases, imu tilt -> joint centres (settable at run time)
    phase_feedback_gain_scale: 1.0  # factor [0, 3] on the file's phase gain sigma (settable at run time)
    posture_reflex_gain_scale: 1.0  # factor [0, 3] on the file's posture reflex gains (settable at run time)
    sensory_feedback_file: feedback.yaml  # (read-only) gains, lift-off phases, timeout and fade (config/)
