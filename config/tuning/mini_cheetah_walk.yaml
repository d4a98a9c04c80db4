# Search space and conditions of `tune_gait mini_cheetah_walk` (schema in src/sim_bridge/sim_bridge/tuning/space.py):
# the MIT Mini Cheetah's lateral-sequence walk (profile mini_cheetah, angles in its URDF's convention; see
# config/mapping_mini_cheetah.yaml). A hand scan at 2 Hz (knee swing 10-14 deg, lead 0.15-0.32) found the feet
# on the pattern only near knee 12 deg / lead 0.25 (lag error 0.051); 14 deg fell.
study: mini_cheetah_walk
gait: walk
profile: mini_cheetah
base_mapping: mini_cheetah
output_mapping: mini_cheetah_walk
parameters:
  - {name: j1_centre, path: gaits.walk.joints.j1.centre_deg, low: -55.0, high: -35.0,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: j1_gain, path: gaits.walk.joints.j1.gain_deg, low: 6.0, high: 16.0,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: j2_centre, path: gaits.walk.joints.j2.centre_deg, low: 0.0, high: 10.0,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: knee_centre, path: gaits.walk.joints.j3.centre_deg, low: 75.0, high: 105.0,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: knee_gain, path: gaits.walk.joints.j3.gain_deg, low: 6.0, high: 14.0,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: knee_lead, path: gaits.walk.joints.j3.lead_cycles, low: 0.15, high: 0.35,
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
  max_roll_pitch_rms_deg: 8.0      # the floors judge the walk's lags, not its tilt
prune:
  screen_s: 4.0
  max_lag_error_cycles: 0.2
