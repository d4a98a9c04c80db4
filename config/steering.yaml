# Steering (cpg_core.steering): cmd_vel -> gait frequency + stride modulation, and the heading loop.
# cpg_node (cmd_vel) and the sans-ROS runner (sim_bridge.runner, `drive=`) read this file. Units SI, radians.
#
# How a Twist becomes motion (details in cpg_core/steering.py):
# - linear.x -> (frequency, stride) through the measured speed map of the gait (speed_map below, written by
#   `sim_speed_map`, never by hand): stride first at the gait's base frequency, then frequency at full stride.
# - angular.z -> a turn differential d: the joints listed in turn_weights swing (1 + w d) on the right legs and
#   (1 - w d) on the left legs (positive d turns left, REP 103). The oscillators are untouched, so the footfall
#   pattern stays the gait's.
# - with heading feedback (cpg_node `feedback`, the runner's closed loop) a heading/yaw-rate loop adds to d.
speed_map: speed_map_{mapping}.yaml   # per mapping profile: config/speed_map_<mapping>.yaml
limits:
  # Backwards walking is rejected: measured in the sim (8 s runs, 2 Hz, mu 0.9), a time-reversed stride
  # (every joint's swing played backwards) still walks FORWARD (walk +0.24 m/s, trot +0.06 m/s), a mirrored J1
  # alone goes nowhere (walk +0.02, trot +0.08), and the knee moved half a cycle walks backwards at only
  # 0.10 m/s while spinning 0.23 rad/s (walk) or falls (trot).
  linear_x_mps: [0.0, 1.0]        # accepted cmd_vel.linear.x; above the gait's measured maximum it saturates
  backward_reason: "backwards walking is not supported: no time-reversed stride walks backwards in the simulator"
  angular_z_rad_s: [-1.5, 1.5]    # accepted cmd_vel.angular.z; beyond what the gait can turn it saturates
stride:
  max_differential: 0.8           # |turn differential| at most this
  max_coefficient: 1.6            # a joint's swing at most this multiple of its mapped swing
  coefficient_rate_per_s: 3.0     # stride/turn coefficients slew at this rate (no step in the joint targets)
heading:
  # yaw-rate demand = command + kp e + ki int(e) + kd (command - measured rate), e = reference - heading;
  # demand / (the speed map's yaw gain) = differential.
  kp_per_s: 1.5
  ki_per_s2: 0.4
  kd: 0.3
  max_heading_error_rad: 0.4      # the reference is dragged along beyond this error (anti-windup)
  max_integral_rad_s: 0.3         # the integral term's yaw rate is limited to this
gaits:
  # Which joint roles carry the stride (speed) and the turn differential, per gait (measured, see README).
  walk:
    stride_weights: {j1: 1.0}     # walk: the J1 stroke sets the speed (stride 0: 0.08 m/s, 1: 0.31 m/s)
    turn_weights: {j1: 1.0}       # +-0.25 J1 differential: +-0.35 rad/s
  trot:
    stride_weights: {j1: 1.0, j2: 1.0, j3: 1.0}   # trot: the knees push; the whole swing scales the speed
    turn_weights: {j1: 1.0}
