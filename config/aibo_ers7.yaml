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
# Where each leg is on the body (x forward, y left: REP 103). Every package asks the profile, never the leg's name.
# The output mapping cpg_node uses in front of the REAL robot (aibo.launch.py, bringup.launch.py bridge:=aibo,
# make demo-aibo): eq. (4) as published. The sim_* mappings are tuned on PyBullet's servo model, not on a robot.
hardware_mapping: paper
# Link lengths and offsets of the legs (cpg_core.kinematics; the simulator's URDF is built from the same file):
# what a foot-path mapping (config/mapping_sim_feet.yaml) solves its inverse kinematics with.
leg_geometry: aibo_ers7_geometry.yaml
leg_layout:
  LF: {end: front, side: left}
  RF: {end: front, side: right}
  RH: {end: hind, side: right}
  LH: {end: hind, side: left}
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

# Sensors streamed over URBI (aibo_bridge.urbi.sensors reads this section; aibo_node publishes `imu` and
# `foot_contacts`, mock_urbi_server simulates the same devices from it).
#
# Accelerometer: the ERS-7 has a 3-axis accelerometer and no gyroscope. URBI's accelX/Y/Z carry OPEN-R's three
# acceleration sensors (a1 front/back, a2 left/right, a3 up/down). Their convention, taken from Tekkotsu
# (Shared/ERS7Info.h, which reads the same OPEN-R sensors): specific force in m/s^2 (gravity included) along the
# body's BACKWARD, LEFT and DOWNWARD axes: "backward acceleration, positive for a faceplant", "to the robot's left,
# negative lying on its left side", "downward, negative standing up". So a robot standing still reads
# accelZ = -9.81. The reference (aibo_ers7.md) names the devices but gives neither axes nor units; the Sony OPEN-R
# samples call a1/a2 "Y"/"X", so check on your robot: stand it still (accelZ ~ -9.81), nose down (accelX > 0),
# left side down (accelY < 0), and fix `device`/`sign` here if it disagrees.
# Each REP 103 trunk axis (x forward, y left, z up) = sign * scale * (its device's value). This is the only
# place the axes are converted (aibo_bridge.urbi.sensors.SensorMap).
# range: readings outside it are taken as impossible for the sensor and rejected, never published: +-2 g, the
# usual range of the AIBO's accelerometer (an assumption: the reference gives none; widen it if your robot
# reports more). noise_mps2: standard deviation at rest, published as the Imu's
# linear_acceleration_covariance (an assumption, not a measurement: measure the std of accelZ on your robot).
# Paw switches: one binary switch in each foot ball (URBI pawLF/RF/RH/LH), 1 pressed, 0 released; values outside
# range are rejected; a value >= pressed_at counts as pressed.
sensors:
  accelerometer:
    x: {device: accelX, sign: -1.0}
    y: {device: accelY, sign: 1.0}
    z: {device: accelZ, sign: -1.0}
    scale: 1.0                       # device unit -> m/s^2 (OPEN-R reports m/s^2)
    range: [-19.6133, 19.6133]       # device units: +-2 g
    noise_mps2: 0.1
  paws:
    devices: {LF: pawLF, RF: pawRF, RH: pawRH, LH: pawLH}
    range: [0.0, 1.0]
    pressed_at: 0.5
# The simulator's model beyond the joints (sim_bridge.robot_model): the generated URDF (<name>.urdf, from
# aibo_ers7_geometry.yaml) with its foot balls on the shank links, so only the leg length is given here.
simulation:
  leg_length_m: 0.135   # J1/J2 axes to foot-ball centre, straight (thigh 0.0695 + shank 0.0654-0.0676 m): Froude numbers
