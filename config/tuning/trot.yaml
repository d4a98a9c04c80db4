# Search space and evaluation conditions of `tune_gait trot` (sim_bridge.tuning; schema in
# src/sim_bridge/sim_bridge/tuning/space.py and the README's "Tuning a gait"). Robot-agnostic: the parameters
# are YAML paths into the mapping file, the conditions are runner options; another robot needs another profile,
# base mapping and paths, no code.
study: trot
gait: trot
profile: aibo_ers7
base_mapping: sim_tuned          # start from this mapping; trial 0 evaluates its own values
output_mapping: trot_tuned       # written as config/mapping_trot_tuned.yaml (loadable by name: mapping:=trot_tuned)
parameters:
  # The hind knees decide the trot's footfall timing (see mapping_sim_tuned.yaml): lead, centre and swing,
  # tied left/right, each a schedule over the commanded frequency (one parameter per knot).
  - name: hind_knee_lead
    paths: [gaits.trot.legs.RH.j3.lead_cycles, gaits.trot.legs.LH.j3.lead_cycles]
    low: -0.1
    high: 0.3
    knots: {frequency_hz: [1.5, 2.0, 2.5]}
  - name: hind_knee_centre
    paths: [gaits.trot.legs.RH.j3.centre_deg, gaits.trot.legs.LH.j3.centre_deg]
    low: 50.0
    high: 90.0
    knots: {frequency_hz: [1.5, 2.0, 2.5]}
  - name: hind_knee_gain
    paths: [gaits.trot.legs.RH.j3.gain_deg, gaits.trot.legs.LH.j3.gain_deg]
    low: 20.0
    high: 60.0
    knots: {frequency_hz: [1.5, 2.0, 2.5]}
  - name: front_knee_lead
    paths: [gaits.trot.legs.LF.j3.lead_cycles, gaits.trot.legs.RF.j3.lead_cycles]
    low: 0.0
    high: 0.4
  - name: j1_gain
    path: gaits.trot.joints.j1.gain_deg
    low: 15.0
    high: 35.0
conditions:
  frequency_hz: [1.5, 2.0, 2.5]
  amplitude: [1.0]
  friction: [0.6, 0.9]
  mass_scale: [0.9, 1.1]
  seeds: [0]
  duration_s: 10.0
  warmup_s: 2.0
objective:
  max_lag_error_cycles: 0.05
  max_roll_pitch_rms_deg: 4.0
  speed_rising_with_frequency: true
prune:
  screen_s: 4.0
  max_lag_error_cycles: 0.2
