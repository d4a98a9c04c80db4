# Search space and conditions of `tune_gait a1_trot` (sim_bridge.tuning; schema in
# src/sim_bridge/sim_bridge/tuning/space.py): the Unitree A1's trot (profile a1, angles in the A1 URDF's own
# convention: thigh positive = backward, knee bent at negative angles; config/a1.yaml).
# Starts from mapping_a1.yaml (trial 0), found by hand: thigh 45 +- 10 deg, knee -90 +- 6 deg leading the thigh
# by 0.4 cycle, abduction held at 0 (a hand scan at 2 Hz: knee leads 0.3/0.45 put the hind feet 0.2-0.3 cycle
# off, knee swings above 8 deg and thigh swings above 15 deg make the trunk bounce: duty factors 0.25-0.35).
# Every parameter is a schedule over frequency (knots 2.0/2.5/3.0 Hz: the A1's range here), run slice by slice
# (`tune_gait a1_trot --frequency 2.5`).
# Parameters per front/hind pair (the A1's legs are alike front and hind, but its centre of mass is not midway).
study: a1_trot
gait: trot
profile: a1
base_mapping: a1
output_mapping: a1_trot
parameters:
  - {name: front_j1_centre, paths: [gaits.trot.legs.LF.j1.centre_deg, gaits.trot.legs.RF.j1.centre_deg],
     low: 30.0, high: 60.0,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: hind_j1_centre, paths: [gaits.trot.legs.RH.j1.centre_deg, gaits.trot.legs.LH.j1.centre_deg],
     low: 30.0, high: 60.0,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: j1_gain, path: gaits.trot.joints.j1.gain_deg, low: 6.0, high: 22.0,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: front_knee_centre, paths: [gaits.trot.legs.LF.j3.centre_deg, gaits.trot.legs.RF.j3.centre_deg],
     low: -110.0, high: -70.0,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: hind_knee_centre, paths: [gaits.trot.legs.RH.j3.centre_deg, gaits.trot.legs.LH.j3.centre_deg],
     low: -110.0, high: -70.0,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: knee_gain, path: gaits.trot.joints.j3.gain_deg, low: 3.0, high: 12.0,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: front_knee_lead, paths: [gaits.trot.legs.LF.j3.lead_cycles, gaits.trot.legs.RF.j3.lead_cycles],
     low: 0.25, high: 0.5,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: hind_knee_lead, paths: [gaits.trot.legs.RH.j3.lead_cycles, gaits.trot.legs.LH.j3.lead_cycles],
     low: 0.25, high: 0.5,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
conditions:
  frequency_hz: [2.0, 2.5, 3.0]
  amplitude: [1.0]
  friction: [0.9]
  mass_scale: [1.0]
  seeds: [0]
  duration_s: 10.0
  warmup_s: 2.5
objective:
  max_lag_error_cycles: 0.05
  max_roll_pitch_rms_deg: 4.0
  speed_rising_with_frequency: true
prune:
  screen_s: 4.0
  max_lag_error_cycles: 0.2
