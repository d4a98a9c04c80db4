# Search space and evaluation conditions of `tune_gait trot` (sim_bridge.tuning; schema in
# src/sim_bridge/sim_bridge/tuning/space.py). Starts from the trot of mapping_sim_gaits.yaml (trial 0).
# Every parameter is a schedule over the commanded frequency with its knots at the grid's frequencies, so the
# study runs frequency by frequency (`tune_gait trot --frequency 2.0`: that frequency's conditions and knots
# only, a third of the dimensions) and `assemble_mapping` joins the slices' best trials into the schedules.
# Why these parameters: J1 centre and gain per front/hind pair set where each foot touches down and how far it
# pushes (stride); the knee's lead, centre and gain decide when and for how long a foot is off the ground (the
# duty factor and the footfall timing; the hind legs are mirrored, so their knees need other values), J2's centre
# and gain the stance width and side sway (roll). Servo speed caps the swing that is realised: J1 4.87 rad/s
# covers at most +-4.87/(4 f) rad (28 deg at 2.5 Hz), the knee +-5.28/(4 f) (30 deg at 2.5 Hz).
# Bounds: a box around today's trot (eq. 4 values, sim_tuned's hind knees), wider in the knee leads. A first
# slice at 2.5 Hz over twice these ranges (J1 centres -30..10, gains 15..40, knee centres 35..90) pruned 37 of
# 64 trials (falls, feet off the pattern) and found nothing better than the base values.
study: trot
gait: trot
profile: aibo_ers7
base_mapping: sim_gaits
output_mapping: trot_tuned
parameters:
  - {name: front_j1_centre, paths: [gaits.trot.legs.LF.j1.centre_deg, gaits.trot.legs.RF.j1.centre_deg],
     low: -22.0, high: -2.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: front_j1_gain, paths: [gaits.trot.legs.LF.j1.gain_deg, gaits.trot.legs.RF.j1.gain_deg],
     low: 20.0, high: 36.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: hind_j1_centre, paths: [gaits.trot.legs.RH.j1.centre_deg, gaits.trot.legs.LH.j1.centre_deg],
     low: -22.0, high: -2.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: hind_j1_gain, paths: [gaits.trot.legs.RH.j1.gain_deg, gaits.trot.legs.LH.j1.gain_deg],
     low: 20.0, high: 36.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: front_knee_centre, paths: [gaits.trot.legs.LF.j3.centre_deg, gaits.trot.legs.RF.j3.centre_deg],
     low: 45.0, high: 70.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: front_knee_gain, paths: [gaits.trot.legs.LF.j3.gain_deg, gaits.trot.legs.RF.j3.gain_deg],
     low: 22.0, high: 45.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: front_knee_lead, paths: [gaits.trot.legs.LF.j3.lead_cycles, gaits.trot.legs.RF.j3.lead_cycles],
     low: 0.1, high: 0.4, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: hind_knee_centre, paths: [gaits.trot.legs.RH.j3.centre_deg, gaits.trot.legs.LH.j3.centre_deg],
     low: 62.0, high: 80.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: hind_knee_gain, paths: [gaits.trot.legs.RH.j3.gain_deg, gaits.trot.legs.LH.j3.gain_deg],
     low: 40.0, high: 60.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: hind_knee_lead, paths: [gaits.trot.legs.RH.j3.lead_cycles, gaits.trot.legs.LH.j3.lead_cycles],
     low: -0.08, high: 0.2, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: j2_centre, path: gaits.trot.joints.j2.centre_deg, low: 5.0, high: 20.0,
     knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: j2_gain, path: gaits.trot.joints.j2.gain_deg, low: 5.0, high: 20.0,
     knots: {frequency_hz: [1.5, 2.0, 2.5]}}
conditions:                     # the grid's corners in amplitude and friction (its middle values lie in between)
  frequency_hz: [1.5, 2.0, 2.5]
  amplitude: [0.8, 1.2]
  friction: [0.6, 1.2]
  mass_scale: [1.0]
  seeds: [0]
  duration_s: 7.0
  warmup_s: 2.5
objective:
  max_lag_error_cycles: 0.05
  max_roll_pitch_rms_deg: 4.0
  speed_rising_with_frequency: true
prune:
  screen_s: 4.0
  max_lag_error_cycles: 0.2
