# Steering (cpg_core.steering): cmd_vel -> gait frequency + stride modulation, and the heading loop.
# cpg_node (cmd_vel) and the sans-ROS runner (sim_bridge.runner, `drive=`) read this file. Units SI, radians.
#
# How a Twist becomes motion (details in cpg_core/steering.py):
# - linear.x -> (frequency, stride) along the gait's path (below) through its measured speed map (speed_map,
#   written by `sim_speed_map`, never by hand).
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
  max_differential: 0.8           # |turn differential| at most this (default; a gait below may ask for less:
                                  # beyond its peak a larger differential turns less, and the loop would wind up)
  coefficient_range: [0.35, 1.6]  # (default; a gait below may override) a joint's swing between these multiples of its mapped swing. Not lower:
                                  # a stride cut to 0 (or reversed) does not turn the walk (measured: J1
                                  # L0/R1 -0.01 rad/s, L0.5/R1 +0.37 rad/s); the shorter side is raised instead
  coefficient_rate_per_s: 3.0     # stride/turn coefficients slew at this rate (no step in the joint targets)
heading:
  # yaw-rate demand = command + kp e + ki int(e) + kd (command - measured rate), e = reference - heading;
  # demand / (the speed map's yaw gain) = differential.
  kp_per_s: 1.5
  ki_per_s2: 0.8
  kd: 0.3
  max_heading_error_rad: 0.4      # the PI's error is clipped to this; a turn command beyond what the gait can
                                  # turn drags the reference along at this error (anti-windup)
  max_reference_lead_rad: 0.8     # a turn the gait can do but lags behind is carried up to this much and
                                  # finished by the next command of the drive (the corner of a square; through
                                  # ROS the walk's 90 deg corners lagged past 0.4 rad and lost 20-30 deg)
  max_integral_rad_s: 0.3         # the integral term's yaw rate is limited to this
  filter_s: 0.5                   # heading error and yaw rate averaged over this window (one cycle at 2 Hz): the
                                  # trunk yaws +-5 deg (+-2 rad/s) within every stride, which the loop must not
                                  # chase. A window mean (delay 0.25 s) instead of a first-order low-pass (0.5 s):
                                  # sans-ROS trot mu 0.9 straight +5.3 -> -3.1 deg/10 s, through ROS the square
                                  # closed 0.47 -> 0.07 m (one run each)
auto_gait:
  # `gait: auto` (cpg_node's gait parameter or cpg/gait; cpg_core/auto_gait.py): while cmd_vel drives, its speed
  # picks the gait, through the CPG's smooth transition: the first gait of `order` whose measured speed range
  # (the speed map) holds the speed, so the walk serves every speed it can make and the trot takes over above.
  order: [walk, trot]
  hysteresis_mps: 0.03   # the gait in force keeps a speed this far beyond its range (saturating there)
  min_dwell_s: 2.0       # after a switch, the next waits this long: a transition takes about a cycle, and the
                         # heading loop needs another to settle on the new gait's yaw gain
gaits:
  # Which joint roles carry the stride (speed) and the turn differential, per gait (measured, see README).
  # path: the (frequency Hz, stride) points a rising speed command moves through, slow to fast; sim_speed_map
  # measures speed and yaw gain at each. The stride stays >= 0.6: with shorter J1 strides the J1 differential
  # stops turning the robot the commanded way (measured at 2 Hz, stride 0-0.25: the heading loop spun the walk
  # round), and the walk's turn gain changes sign at 3 Hz (measured -0.03 rad/s per unit), so it stops at 2.5 Hz.
  walk:
    stride_weights: {j1: 1.0}     # walk: the J1 stroke sets the speed (2 Hz: stride 0.5 0.19 m/s, 1.0 0.31 m/s)
    turn_weights: {j1: 1.0}       # J1 differential: right legs 1 + d, left legs 1 - d
    # The walk turns hardest with its shorter side at 0.5 (not 0.35) and d = 0.4; a larger d turns LESS, so the
    # loop must not go there (sans-ROS, 2 Hz stride 0.6, mu 0.9, 8 s open loop; yaw rad/s at d 0.25/0.4/0.55/0.8:
    # range [0.35, 1.6]: +0.245/+0.286/-/+0.256; range [0.5, 1.6]: +0.323/+0.406/+0.329/-; d -0.4: -0.397).
    coefficient_range: [0.5, 1.6]
    max_differential: 0.4
    path: [[1.2, 0.6], [2.0, 0.6], [2.0, 0.9], [2.0, 1.2], [2.5, 1.2]]
    # sim_feet's walk takes 7.8-7.9 cm strides at 1.5-2 Hz: with the heading held at 2 Hz, stride 1.2 spun it
    # (-166 deg, yaw gain -1.0) and stride 1.0 walked 0.094 m/s with its heading 42 deg off (yaw gain 0.21; the
    # longer side of the differential runs out of reach), where stride 0.8 walks 0.157 m/s with yaw gain 1.0; at
    # 2.5 Hz stride 1.0 turns (1.03) and 1.2 hardly (0.12). And a turn at 0.15 m/s (about 2 Hz, stride 0.8)
    # lengthened the outer strides out of reach: 27-32 deg of a commanded 90 deg corner at 0.3 rad/s, with the
    # outer side held at 1.0 and the inner one shortened to 0.3 instead 87-89 deg (sans-ROS, closed loop, mu 0.9).
    # `mappings: {<mapping profile>: {path, max_differential, coefficient_range, heading}}` overrides these for
    # one mapping.
    mappings:
      sim_feet:
        path: [[1.2, 0.6], [1.5, 0.8], [2.0, 0.8], [2.5, 1.0], [3.0, 1.0], [3.5, 1.0]]
        coefficient_range: [0.3, 1.0]
  trot:
    stride_weights: {j1: 1.0, j2: 1.0, j3: 1.0}   # trot: the knees push; J1 alone does not change its speed
    # The knees join the turn above 1.9 Hz: with J1 alone the trot turned hard only at its slowest point
    # (sans-ROS, mu 0.9, closed loop, +-0.3 rad/s commanded, 8 s after 3 s; yaw rad/s left/right at 0 / 0.1 /
    # 0.2 / 0.3 m/s: J1 alone, d 0.4: 0.21/0.23, 0.24/0.25, 0.05/0.07, 0.26/0.23; J1 and knee everywhere: the
    # on-the-spot turn weak or the wrong way (0.09/0.10 at d 0.4, -0.05/+0.06 at d 0.6)). Where J1 and a part of
    # the knee weight mix, the trot turns weakly (ramp 1.5 -> 2.0 Hz: 0.18/0.17 at 0.1 m/s), so the knees step in
    # over 1.9-1.95 Hz; with d 0.5, at 0.1 / 0.15 / 0.17 / 0.2 / 0.3 m/s: 0.30/0.28, 0.25/0.23, 0.18/0.19 (the step
    # is near 0.17 m/s), 0.24/0.23, 0.29/0.28. The speed map's points are at 1.5 and 2.0 Hz, outside the step.
    # Turning with the knees costs speed: at 0.2 m/s and 0.3 rad/s the trot slows to 0.07-0.13 m/s.
    turn_weights: {j1: 1.0, j3: {frequency_hz: [1.9, 1.95], values: [0.0, 1.0]}}
    # The trot's peak turn at its slowest point (J1 alone) is at d = 0.4 with the shorter side at 0.35 (1.5 Hz
    # stride 0.6, yaw rad/s at d 0.25/0.4/0.6: +0.140/+0.262/+0.222; with the shorter side at 0.5:
    # +0.208/+0.153/+0.158); 0.5 is the compromise with the faster points, where the knees turn it too.
    max_differential: 0.5
    path: [[1.5, 0.6], [2.0, 0.6], [2.0, 1.0], [2.5, 1.0], [2.5, 1.25], [3.0, 1.25]]
    # With the global gains the trot's heading swung +-4 deg with a period of about 3 s (a limit cycle: the loop's
    # phase margin, not drift), which read as -5.5 deg per 10 s at mu 0.9. More damping on the yaw-rate error and
    # a softer PI hold it (sans-ROS, 0.2 m/s, 10 s after 3 s, heading change / largest swing of the cycle means,
    # mu 0.6 / 0.9 / 1.2: global +0.8/-5.5/-1.3 deg, swing 0.9/6.7/4.1 deg; these +0.8/-1.3/-0.9 deg, swing
    # 0.6/1.8/1.5 deg). The walk keeps the global gains: every set with more damping let its mu 0.6 yaw bursts
    # run to 16-58 deg.
    heading: {kp_per_s: 1.0, ki_per_s2: 0.3, kd: 1.0}
    # sim_feet's trot runs on to 3.5 Hz since its 3 and 3.5 Hz knots were tuned (mapping_sim_feet.yaml); sans-ROS,
    # 12 s after 3 s, mu 0.9, open loop, m/s: 2.5 Hz stride 1.0 0.264, 1.25 0.312; 2.75 Hz 1.0 0.305; 3 Hz 1.0
    # 0.372; 3.25 Hz 1.05 0.346; 3.5 Hz 1.0 0.366, 1.1 0.380, 1.2 0.242 (0.15 cycle off its pattern); closed loop
    # (sim_speed_map, the gains above) 3 Hz 1.0 0.397, 1.15 0.407, 3.25 Hz 1.05 0.372, 3.5 Hz 1.1 0.391, so the
    # path ends at 3 Hz (with sim_feet's gains below: 1.0 0.400, 1.15 0.384, which the map drops as slower).
    # Before those knots it topped out at 0.31 m/s (3 Hz ran the 2.5 Hz values: stride 1.0 0.308, 1.25 0.145).
    mappings:
      sim_feet:
        path: [[1.5, 0.6], [2.0, 0.6], [2.0, 1.0], [2.5, 1.0], [3.0, 1.0], [3.0, 1.15]]
        # On the foot path the trot's heading hunted with the gains above: +-4-5 deg over a period of about 10 s at
        # 0.2 m/s, mu 0.9 (bench_steering's straight row read +5.7 deg per 10 s). A stiffer loop holds it (sans-ROS,
        # closed loop, 20 s after 3 s, largest deviation of the half-second means from the first, mu 0.6 / 0.9 /
        # 1.2, at 0.2 m/s: kp 1.0 ki 0.3 kd 1.0: 1.6 / 8.3 / 2.7 deg; kp 1.5: 2.2 / 4.0 / 2.4; kp 2.5: 1.7 / 3.3 /
        # 3.0; kp 3.0: 0.9 / 2.1 / 2.7; kp 2.5 kd 1.5: 1.6 / 2.4 / 1.6, and at 0.1 m/s 0.3 / 0.3 / 0.5 (0.7 / 0.6 /
        # 0.8 before), at 0.4 m/s 3.4 / 3.6 / 1.9 (6.4 / 2.0 / 1.8 before)).
        heading: {kp_per_s: 2.5, ki_per_s2: 0.3, kd: 1.5}
