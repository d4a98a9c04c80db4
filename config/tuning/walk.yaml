# Search space and evaluation conditions of `tune_gait walk` (sim_bridge.tuning; schema in
# src/sim_bridge/sim_bridge/tuning/space.py). Starts from the walk of mapping_sim_gaits.yaml (trial 0).
# The knees decide when a foot lifts and lands (see mapping_sim_tuned.yaml): their leads are schedules over the
# commanded frequency, because the servo's lag behind a faster swing moves the realised timing with frequency.
study: walk
gait: walk
profile: aibo_ers7
base_mapping: sim_gaits
output_mapping: walk_tuned
parameters:
  - name: hind_knee_lead
    paths: [gaits.walk.legs.RH.j3.lead_cycles, gaits.walk.legs.LH.j3.lead_cycles]
    low: -0.05
    high: 0.25
    knots: {frequency_hz: [1.5, 2.0, 2.5]}
  - name: front_knee_lead
    paths: [gaits.walk.legs.LF.j3.lead_cycles, gaits.walk.legs.RF.j3.lead_cycles]
    low: 0.1
    high: 0.4
    knots: {frequency_hz: [1.5, 2.0, 2.5]}
  - name: hind_knee_centre
    paths: [gaits.walk.legs.RH.j3.centre_deg, gaits.walk.legs.LH.j3.centre_deg]
    low: 65.0
    high: 85.0
conditions:
  frequency_hz: [1.5, 2.0, 2.5]
  amplitude: [1.0]
  friction: [0.9]
  mass_scale: [1.0]
  seeds: [0]
  duration_s: 8.0
  warmup_s: 2.5
objective:
  max_lag_error_cycles: 0.05
  max_roll_pitch_rms_deg: 4.0
  speed_rising_with_frequency: true
prune:
  screen_s: 4.0
  max_lag_error_cycles: 0.2
