# Search space and evaluation conditions of `tune_gait bound` (sim_bridge.tuning; schema in
# src/sim_bridge/sim_bridge/tuning/space.py). Starts from the bound of mapping_sim_gaits.yaml (trial 0).
# Same structure as trot.yaml (see there why these parameters): frequency schedules tuned slice by slice
# (`tune_gait bound --frequency F`), joined by `assemble_mapping`.
# Bounds around the bound of sim_gaits. Its gains' amplitude schedules become frequency schedules here: the
# conditions include amplitude 1.2, where the old values pitched over.
study: bound
gait: bound
profile: aibo_ers7
base_mapping: sim_gaits
output_mapping: bound_tuned
parameters:
  - {name: front_j1_centre, paths: [gaits.bound.legs.LF.j1.centre_deg, gaits.bound.legs.RF.j1.centre_deg],
     low: -30.0, high: 0.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: front_j1_gain, paths: [gaits.bound.legs.LF.j1.gain_deg, gaits.bound.legs.RF.j1.gain_deg],
     low: 15.0, high: 35.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: hind_j1_centre, paths: [gaits.bound.legs.RH.j1.centre_deg, gaits.bound.legs.LH.j1.centre_deg],
     low: -45.0, high: -15.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: hind_j1_gain, paths: [gaits.bound.legs.RH.j1.gain_deg, gaits.bound.legs.LH.j1.gain_deg],
     low: 8.0, high: 30.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: front_knee_centre, paths: [gaits.bound.legs.LF.j3.centre_deg, gaits.bound.legs.RF.j3.centre_deg],
     low: 35.0, high: 70.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: front_knee_gain, paths: [gaits.bound.legs.LF.j3.gain_deg, gaits.bound.legs.RF.j3.gain_deg],
     low: 20.0, high: 45.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: front_knee_lead, paths: [gaits.bound.legs.LF.j3.lead_cycles, gaits.bound.legs.RF.j3.lead_cycles],
     low: 0.25, high: 0.6, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: hind_knee_centre, paths: [gaits.bound.legs.RH.j3.centre_deg, gaits.bound.legs.LH.j3.centre_deg],
     low: 40.0, high: 75.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: hind_knee_gain, paths: [gaits.bound.legs.RH.j3.gain_deg, gaits.bound.legs.LH.j3.gain_deg],
     low: 10.0, high: 35.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: hind_knee_lead, paths: [gaits.bound.legs.RH.j3.lead_cycles, gaits.bound.legs.LH.j3.lead_cycles],
     low: -0.3, high: 0.1, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: j2_centre, path: gaits.bound.joints.j2.centre_deg, low: 0.0, high: 25.0,
     knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: j2_gain, path: gaits.bound.joints.j2.gain_deg, low: 0.0, high: 20.0,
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
