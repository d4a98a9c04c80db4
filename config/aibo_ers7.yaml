# Robot profile: Sony AIBO ERS-7, the 12 leg joints.
#
# One source of truth for joint names, order, limits and the URBI boundary. Every package reads this file:
# cpg_core (output mapping and clamping), sim_bridge (URDF joint names and limits), aibo_bridge (URBI devices).
#
# Order: legs in the paper's oscillator numbering (1 LF, 2 RF, 3 RH, 4 LH), joints J1, J2, J3 within a leg.
# This is also the order of the names in every sensor_msgs/JointState the stack publishes.
#
# Angles on ROS topics are radians (REP 103). The sign convention is the Sony/Webots mechanical one, which is
# the paper's (its Fig. 11): J1 (rotator, axis = body y) positive swings a FRONT leg forward and a HIND leg
# backward; J2 (abductor, axis = body x) positive moves the leg outward; J3 (knee) positive bends the knee.
# lower/upper: mechanical limits (Sony/Webots), radians. max_velocity: Sony's joint speed limit, rad/s.
#
# urbi: the URBI 1 boundary (degrees there only). URBI value = sign * degrees(angle) + offset_deg, clamped to
# range_deg (the URBI device range). The URBI device page lists the J1 ranges mirrored left/right
# (LF/LH -120..134, RF/RH -134..120) while Sony and Tekkotsu mirror them front/hind; the sources disagree on
# the J1 sign convention, so sign and offset are per device. Default: sign +1, offset 0 everywhere; check the
# direction of each J1 on your robot with small motions before walking and flip `sign` where needed.
name: aibo_ers7
legs: [LF, RF, RH, LH]
joints:
  - {name: lf_j1_rotator, leg: LF, role: j1, lower: -2.094395, upper: 2.356194, max_velocity: 4.87,
     urbi: {device: legLF1, sign: 1.0, offset_deg: 0.0, range_deg: [-120, 134]}}
  - {name: lf_j2_abductor, leg: LF, role: j2, lower: -0.261799, upper: 1.623156, max_velocity: 5.28,
     urbi: {device: legLF2, sign: 1.0, offset_deg: 0.0, range_deg: [-9, 91]}}
  - {name: lf_j3_knee, leg: LF, role: j3, lower: -0.523599, upper: 2.216568, max_velocity: 5.28,
     urbi: {device: legLF3, sign: 1.0, offset_deg: 0.0, range_deg: [-29, 119]}}
  - {name: rf_j1_rotator, leg: RF, role: j1, lower: -2.094395, upper: 2.356194, max_velocity: 4.87,
     urbi: {device: legRF1, sign: 1.0, offset_deg: 0.0, range_deg: [-134, 120]}}
  - {name: rf_j2_abductor, leg: RF, role: j2, lower: -0.261799, upper: 1.623156, max_velocity: 5.28,
     urbi: {device: legRF2, sign: 1.0, offset_deg: 0.0, range_deg: [-9, 91]}}
  - {name: rf_j3_knee, leg: RF, role: j3, lower: -0.523599, upper: 2.216568, max_velocity: 5.28,
     urbi: {device: legRF3, sign: 1.0, offset_deg: 0.0, range_deg: [-29, 119]}}
  - {name: rh_j1_rotator, leg: RH, role: j1, lower: -2.356194, upper: 2.094395, max_velocity: 4.87,
     urbi: {device: legRH1, sign: 1.0, offset_deg: 0.0, range_deg: [-134, 120]}}
  - {name: rh_j2_abductor, leg: RH, role: j2, lower: -0.261799, upper: 1.623156, max_velocity: 5.28,
     urbi: {device: legRH2, sign: 1.0, offset_deg: 0.0, range_deg: [-9, 91]}}
  - {name: rh_j3_knee, leg: RH, role: j3, lower: -0.523599, upper: 2.216568, max_velocity: 5.28,
     urbi: {device: legRH3, sign: 1.0, offset_deg: 0.0, range_deg: [-29, 119]}}
  - {name: lh_j1_rotator, leg: LH, role: j1, lower: -2.356194, upper: 2.094395, max_velocity: 4.87,
     urbi: {device: legLH1, sign: 1.0, offset_deg: 0.0, range_deg: [-120, 134]}}
  - {name: lh_j2_abductor, leg: LH, role: j2, lower: -0.261799, upper: 1.623156, max_velocity: 5.28,
     urbi: {device: legLH2, sign: 1.0, offset_deg: 0.0, range_deg: [-9, 91]}}
  - {name: lh_j3_knee, leg: LH, role: j3, lower: -0.523599, upper: 2.216568, max_velocity: 5.28,
     urbi: {device: legLH3, sign: 1.0, offset_deg: 0.0, range_deg: [-29, 119]}}
