# Search space and conditions of `tune_gait mini_cheetah_trot` (sim_bridge.tuning; schema in
# src/sim_bridge/sim_bridge/tuning/space.py): the MIT Mini Cheetah's trot (profile mini_cheetah, angles in its
# URDF's convention: hip positive = forward, knee bent at positive angles; config/mini_cheetah.yaml).
# Starts from mapping_mini_cheetah.yaml (trial 0). Its URDF is not mirror-symmetric left/right (the abduction
# and thigh links' centres of mass sit at +y on both sides: the centre of mass is about 13 mm left of the middle),
# so the abduction centre is searched (positive = every foot to the left, the trunk to the right over its feet);
# front and hind knee leads apart (at 3 Hz the hind knees lead less, as on the A1). Schedules with knots at
# 2.0/2.5/3.0 Hz, run slice by slice (`tune_gait mini_cheetah_trot --frequency 3.0`).
study: mini_cheetah_trot
gait: trot
profile: mini_cheetah
base_mapping: mini_cheetah
output_mapping: mini_cheetah_trot
parameters:
  - {name: j1_gain, path: gaits.trot.joints.j1.gain_deg, low: 8.0, high: 22.0,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: knee_gain, path: gaits.trot.joints.j3.gain_deg, low: 4.0, high: 12.0,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: j2_centre, path: gaits.trot.joints.j2.centre_deg, low: 3.0, high: 9.0,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: front_knee_lead, paths: [gaits.trot.legs.LF.j3.lead_cycles, gaits.trot.legs.RF.j3.lead_cycles],
     low: 0.1, high: 0.45,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: hind_knee_lead, paths: [gaits.trot.legs.RH.j3.lead_cycles, gaits.trot.legs.LH.j3.lead_cycles],
     low: 0.0, high: 0.45,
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
