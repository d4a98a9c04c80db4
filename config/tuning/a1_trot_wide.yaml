# A wider search of the A1's trot than config/tuning/a1_trot.yaml (`tune_gait a1_trot_wide --frequency 3.0`):
# thigh swing up to 30 deg, knee leads 0.05-0.5, and every condition's mean duty factor at least 0.35 (so that a
# trot carried by the hind pair alone, front toes hovering, is not feasible). 2026-12-15, 300 s, 2 workers: about
# 190 trials; fastest feasible 0.22 m/s; the fastest trial 1.09 m/s with its feet 0.10 cycle off the pattern.
study: a1_trot_wide
gait: trot
profile: a1
base_mapping: a1
output_mapping: a1_trot_wide
parameters:
  - {name: front_j1_centre, paths: [gaits.trot.legs.LF.j1.centre_deg, gaits.trot.legs.RF.j1.centre_deg],
     low: 30.0, high: 60.0,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: hind_j1_centre, paths: [gaits.trot.legs.RH.j1.centre_deg, gaits.trot.legs.LH.j1.centre_deg],
     low: 30.0, high: 60.0,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: j1_gain, path: gaits.trot.joints.j1.gain_deg, low: 10.0, high: 30.0,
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
     low: 0.05, high: 0.5,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: hind_knee_lead, paths: [gaits.trot.legs.RH.j3.lead_cycles, gaits.trot.legs.LH.j3.lead_cycles],
     low: 0.05, high: 0.5,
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
  min_mean_duty_factor: 0.35
prune:
  screen_s: 4.0
  max_lag_error_cycles: 0.2
