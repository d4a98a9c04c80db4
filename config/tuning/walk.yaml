# Search space and evaluation conditions of `tune_gait walk` (sim_bridge.tuning; schema in
# src/sim_bridge/sim_bridge/tuning/space.py). Starts from the walk of mapping_sim_gaits.yaml (trial 0).
# Same structure as trot.yaml (see there why these parameters): frequency schedules tuned slice by slice
# (`tune_gait walk --frequency F`), joined by `assemble_mapping`. Bounds: a box around today's walk, wider in
# J2 (stance width against the roll) and the knees (how long a foot is up: the duty factor).
study: walk
gait: walk
profile: aibo_ers7
base_mapping: sim_gaits
output_mapping: walk_tuned
parameters:
  - {name: front_j1_centre, paths: [gaits.walk.legs.LF.j1.centre_deg, gaits.walk.legs.RF.j1.centre_deg],
     low: -25.0, high: 0.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: front_j1_gain, paths: [gaits.walk.legs.LF.j1.gain_deg, gaits.walk.legs.RF.j1.gain_deg],
     low: 18.0, high: 36.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: hind_j1_centre, paths: [gaits.walk.legs.RH.j1.centre_deg, gaits.walk.legs.LH.j1.centre_deg],
     low: -25.0, high: 0.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: hind_j1_gain, paths: [gaits.walk.legs.RH.j1.gain_deg, gaits.walk.legs.LH.j1.gain_deg],
     low: 18.0, high: 36.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: front_knee_centre, paths: [gaits.walk.legs.LF.j3.centre_deg, gaits.walk.legs.RF.j3.centre_deg],
     low: 40.0, high: 75.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: front_knee_gain, paths: [gaits.walk.legs.LF.j3.gain_deg, gaits.walk.legs.RF.j3.gain_deg],
     low: 20.0, high: 45.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: front_knee_lead, paths: [gaits.walk.legs.LF.j3.lead_cycles, gaits.walk.legs.RF.j3.lead_cycles],
     low: 0.1, high: 0.4, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: hind_knee_centre, paths: [gaits.walk.legs.RH.j3.centre_deg, gaits.walk.legs.LH.j3.centre_deg],
     low: 62.0, high: 85.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: hind_knee_gain, paths: [gaits.walk.legs.RH.j3.gain_deg, gaits.walk.legs.LH.j3.gain_deg],
     low: 30.0, high: 55.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: hind_knee_lead, paths: [gaits.walk.legs.RH.j3.lead_cycles, gaits.walk.legs.LH.j3.lead_cycles],
     low: -0.05, high: 0.25, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: j2_centre, path: gaits.walk.joints.j2.centre_deg, low: 5.0, high: 30.0,
     knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: j2_gain, path: gaits.walk.joints.j2.gain_deg, low: 0.0, high: 18.0,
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
  min_mean_duty_factor: 0.55    # a walk keeps >= 2-3 feet down (issue 9's best-cell floor, asked of every condition)
prune:
  screen_s: 4.0
  max_lag_error_cycles: 0.2
