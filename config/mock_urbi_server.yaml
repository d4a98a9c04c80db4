# Mock URBI 1 AIBO server (`ros2 run aibo_bridge mock_urbi_server`): the defaults of every option.
# Command-line flags override them (see `mock_urbi_server --help`). Leg joints come from the robot profile.
host: 127.0.0.1            # bind address (loopback only by default)
port: 54000                # URBI's default TCP port; --port 0 picks a free one and prints it
profile: aibo_ers7         # the 12 leg joints: URBI device names, ranges, max speed
cycle_ms: 32               # server cycle: servo update and one iteration of every `loop` (ERS-7: 32 ms buffers)
# rate_limited: joints move toward their target at most at max_velocity (an ERS-7);
# instant: .val reads back the assigned value at once (a URBI kernel without a robot, as in the reference log).
servo_model: rate_limited
ident_base: 94596130975280 # connection ids are U<ident_base + n>, n = 0, 1, 2, ...
banner:                    # `[time:start] *** <line>` lines sent on connect, before the ident line
  - "URBI Language specif 1.0 - Copyright (C) 2006  Gostai SAS"
  - "URBI Kernel version 1.0 rev.kernel1 (mock_urbi_server of aibo_bridge)"
  - ""
  - "Licensed under the GNU General Public License (this mock: Apache-2.0)"
  - ""
  - "URBI Server for Aibo ERS-7 (simulated: no robot attached)"
  - "Joints: legLF1..legLH3, neck, headTilt, headPan, tailPan, tailTilt, mouth"
  - ""
# Non-leg URBI joints of the ERS-7 (degrees). Their speed is not documented; the knee's 5.28 rad/s is assumed.
other_joints:
  neck:     {range_deg: [-79, 2],   max_velocity: 5.28}
  headTilt: {range_deg: [-16, 44],  max_velocity: 5.28}
  headPan:  {range_deg: [-91, 91],  max_velocity: 5.28}
  tailPan:  {range_deg: [-59, 59],  max_velocity: 5.28}
  tailTilt: {range_deg: [2, 63],    max_velocity: 5.28}
  mouth:    {range_deg: [-58, -3],  max_velocity: 5.28}
# Read-only sensors and the constant value each reads (a robot standing still on a floor). The accelerometer
# (accelX/Y/Z) and the paw switches (pawLF/RF/RH/LH) are not here: they are simulated (`body` below), with the
# device names, axes, signs and ranges of the robot profile's `sensors:` section (config/aibo_ers7.yaml).
sensors:
  distanceNear: 500.0
  distanceFar: 1000.0
  distanceChest: 900.0
  chinSensor: 0.0
  headSensor: 0.0
  backSensorF: 0.0
  backSensorM: 0.0
  backSensorR: 0.0
# The simulated body (aibo_bridge.mock.body), updated every cycle after the servos moved:
# - accelerometer: gravity only (no walking accelerations) in a trunk held at `tilt` (REP 103 senses: roll > 0
#   lifts the left side, pitch > 0 puts the nose down), or following `tilt_script` (server time since start,
#   linear between keys, the last key held); `--tilt ROLL PITCH` or `world.set_tilt(roll, pitch)` in tests.
#   Level: accelZ = -9.81, accelX = accelY = 0 (OPEN-R's convention, see the profile).
# - paws: pressed (1) when the lowest point of the foot ball, by forward kinematics of the leg's simulated (not
#   commanded) J1/J2/J3, is at least paw_stance_height_m below the J1/J2 axes, the trunk taken as level; else 0.
#   The stance pose (mapping centres) puts the balls' bottoms 0.128 m (front) / 0.134 m (hind) below; legs
#   straight down 0.146 m; a walking swing lifts them to 0.08 m.
body:
  gravity_mps2: 9.80665
  tilt: {roll_deg: 0.0, pitch_deg: 0.0}
  tilt_script: []            # e.g. [{t_s: 0, roll_deg: 0, pitch_deg: 0}, {t_s: 5, roll_deg: 0, pitch_deg: 20}]
  paw_stance_height_m: 0.12
default_gains: {PGain: 28.0, IGain: 8.0, DGain: 1.0}   # OPEN-R raw units (J1/knee defaults)
# Fault injection, for rehearsing failures (all off by default). Seconds; null = never.
faults:
  drop_after_s: null       # close every connection this long after it was accepted
  latency_ms: 0            # delay every line the server sends by this much
  silent_after_s: null     # after this long (from server start) stop answering: read input, do nothing
  garble_after_s: null     # after this long send one garbled line to every client
  garbage: "\u00ff\u00fe[garbled:line \u0000 not URBI"   # the garbled line's text (latin-1 bytes), newline added
