# Search space and evaluation conditions of `tune_gait trot` (sim_bridge.tuning; schema in
# src/sim_bridge/sim_bridge/tuning/space.py). Starts from the trot of mapping_sim_gaits.yaml (trial 0).
# The knees decide when a foot lifts and lands (see mapping_sim_tuned.yaml): their leads are schedules over the
# commanded frequency, because the servo's lag behind a faster swing moves the realised timing with frequency.
study: trot
gait: trot
profile: aibo_ers7
base_mapping: sim_gaits
output_mapping: trot_tuned
parameters:
  - name: hind_knee_lead
    paths: [gaits.trot.legs.RH.j3.lead_cycles, gaits.trot.legs.LH.j3.lead_cycles]
    low: -0.05
    high: 0.25
    knots: {frequency_hz: [1.5, 2.0, 2.5]}
  - name: front_knee_lead
    paths: [gaits.trot.legs.LF.j3.lead_cycles, gaits.trot.legs.RF.j3.lead_cycles]
    low: 0.1
    high: 0.4
    knots: {frequency_hz: [1.5, 2.0, 2.5]}
  - name: hind_knee_centre
    paths: [gaits.trot.legs.RH.j3.centre_deg, gaits.trot.legs.LH.j3.centre_deg]
    low: 60.0
    high: 80.0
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
