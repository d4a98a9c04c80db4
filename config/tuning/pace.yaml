# Search space and evaluation conditions of `tune_gait pace` (sim_bridge.tuning; schema in
# src/sim_bridge/sim_bridge/tuning/space.py). Starts from the pace of mapping_sim_gaits.yaml (trial 0).
# Same structure as trot.yaml (see there why these parameters): frequency schedules tuned slice by slice
# (`tune_gait pace --frequency F`), joined by `assemble_mapping`.
# Bounds around the 2 Hz pace of sim_gaits (front knee about half a cycle ahead of its J1, hind knee in phase).
study: pace
gait: pace
profile: aibo_ers7
base_mapping: sim_gaits
output_mapping: pace_tuned
parameters:
  - {name: front_j1_centre, paths: [gaits.pace.legs.LF.j1.centre_deg, gaits.pace.legs.RF.j1.centre_deg],
     low: -15.0, high: 15.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: front_j1_gain, paths: [gaits.pace.legs.LF.j1.gain_deg, gaits.pace.legs.RF.j1.gain_deg],
     low: 20.0, high: 40.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: hind_j1_centre, paths: [gaits.pace.legs.RH.j1.centre_deg, gaits.pace.legs.LH.j1.centre_deg],
     low: -25.0, high: 5.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: hind_j1_gain, paths: [gaits.pace.legs.RH.j1.gain_deg, gaits.pace.legs.LH.j1.gain_deg],
     low: 12.0, high: 35.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: front_knee_centre, paths: [gaits.pace.legs.LF.j3.centre_deg, gaits.pace.legs.RF.j3.centre_deg],
     low: 30.0, high: 65.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: front_knee_gain, paths: [gaits.pace.legs.LF.j3.gain_deg, gaits.pace.legs.RF.j3.gain_deg],
     low: 25.0, high: 55.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: front_knee_lead, paths: [gaits.pace.legs.LF.j3.lead_cycles, gaits.pace.legs.RF.j3.lead_cycles],
     low: 0.3, high: 0.6, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: hind_knee_centre, paths: [gaits.pace.legs.RH.j3.centre_deg, gaits.pace.legs.LH.j3.centre_deg],
     low: 60.0, high: 90.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: hind_knee_gain, paths: [gaits.pace.legs.RH.j3.gain_deg, gaits.pace.legs.LH.j3.gain_deg],
     low: 15.0, high: 50.0, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: hind_knee_lead, paths: [gaits.pace.legs.RH.j3.lead_cycles, gaits.pace.legs.LH.j3.lead_cycles],
     low: -0.2, high: 0.15, knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: j2_centre, path: gaits.pace.joints.j2.centre_deg, low: 0.0, high: 30.0,
     knots: {frequency_hz: [1.5, 2.0, 2.5]}}
  - {name: j2_gain, path: gaits.pace.joints.j2.gain_deg, low: 0.0, high: 20.0,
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
