# Search space and evaluation conditions of `tune_gait bound` (sim_bridge.tuning; schema in
# src/sim_bridge/sim_bridge/tuning/space.py). Starts from the bound of mapping_sim_gaits.yaml (trial 0).
# The knees decide when a foot lifts and lands (see mapping_sim_tuned.yaml): their leads are schedules over the
# commanded frequency, because the servo's lag behind a faster swing moves the realised timing with frequency.
study: bound
gait: bound
profile: aibo_ers7
base_mapping: sim_gaits
output_mapping: bound_tuned
parameters:
  - name: hind_knee_lead
    paths: [gaits.bound.legs.RH.j3.lead_cycles, gaits.bound.legs.LH.j3.lead_cycles]
    low: -0.3
    high: 0.1
    knots: {frequency_hz: [1.5, 2.0, 2.5]}
  - name: front_knee_lead
    paths: [gaits.bound.legs.LF.j3.lead_cycles, gaits.bound.legs.RF.j3.lead_cycles]
    low: 0.25
    high: 0.6
    knots: {frequency_hz: [1.5, 2.0, 2.5]}
  - name: hind_knee_centre
    paths: [gaits.bound.legs.RH.j3.centre_deg, gaits.bound.legs.LH.j3.centre_deg]
    low: 45.0
    high: 70.0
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
