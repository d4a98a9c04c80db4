# sim_bridge sim_node: parameter defaults (the one source of truth; the node reads this file for its defaults,
# and it is also a valid ROS params file: `--ros-args --params-file <this file>`). `/**` matches the node under
# any name or namespace. Every parameter is read-only (fixed at start-up).
/**:
  ros__parameters:
    profile: aibo_ers7              # robot profile (config/<name>.yaml): joint names, order, limits
    physics_config: sim_physics.yaml  # PyBullet model settings (time step, gains, friction), see sim_bridge.physics
    gui: false                      # true opens the PyBullet window; false runs headless (DIRECT)
    # Time base. false: wall-paced real time, messages stamped with the system clock (the default).
    # true: simulated time starting at 0, published on /clock; run other nodes with use_sim_time:=true.
    sim_time: false
    real_time_factor: 1.0           # sim seconds per wall second when sim_time is true; 0 = as fast as possible
    state_rate_hz: 200.0            # joint_states, odom, foot_contacts (in sim time); divides the physics rate
    clock_rate_hz: 250.0            # /clock updates per simulated second (sim_time only)
    diagnostics_period_s: 1.0       # /diagnostics period, s of wall clock
    watchdog_timeout_s: 0.5         # no valid joint_targets for this long (sim time) -> stale: hold the last targets
    max_lag_s: 0.05                 # further behind the wall clock than this -> drop the backlog (counted)
    # On the wall clock (sim_time false): /diagnostics WARNs while the measured real-time factor is below this
    # (the controller then sees a faster gait than it commands; use simulated time). 0 = never warn.
    warn_real_time_factor_below: 0.9
    real_time_window_s: 5.0         # the real-time factor of that warning is measured over this much wall time, s
    odom_frame_id: odom             # header.frame_id of odom (REP 105)
    base_frame_id: base_link        # the trunk: odom's child frame, imu's header.frame_id
    reject_log_period_s: 2.0        # the same rejection within this time is logged once, s (cpg_node_kit.rejections)
    debug_latency: false            # true: publish ~/apply_latency per applied target message (for benchmarks)
    # imu (sensor_msgs/Imu in base_frame_id, at state_rate_hz; sim_bridge.imu): noise std devs and biases.
    # The covariances published are these variances.
    imu_orientation_noise_rad: 0.002  # imu orientation noise, std dev per axis, rad
    imu_gyro_noise_rad_s: 0.005     # imu angular velocity noise, std dev, rad/s
    imu_gyro_bias_z_rad_s: 0.0      # imu yaw-rate bias, rad/s; the orientation's yaw drifts at this rate
    imu_accel_noise_mps2: 0.05      # imu linear acceleration noise, std dev, m/s^2
    imu_accel_bias_mps2: 0.0        # imu linear acceleration bias on every axis, m/s^2
    imu_seed: 0                     # seed of the imu noise
    # Test conditions (sim_bridge.disturbances; README "Sensory feedback"). The ground: flat, rough (a
    # heightfield, heights uniform in +-terrain_height_m, from terrain_seed: the same seed, the same ground) or
    # slope (terrain_slope_deg about y, + = uphill along +x); its grid and extent: physics_config's `terrain`.
    terrain: flat                   # flat | rough | slope
    terrain_height_m: 0.01          # rough: heights within +- this, m
    terrain_seed: 0                 # rough: seed of the heights
    terrain_slope_deg: 0.0          # slope: incline, deg
    push_duration_s: 0.1            # a geometry_msgs/Wrench on `push` acts on the trunk this long (sim time), s
