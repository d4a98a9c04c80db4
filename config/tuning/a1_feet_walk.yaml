# Search space and conditions of `tune_gait a1_feet_walk`: the Unitree A1's walk on the foot path
# (config/mapping_a1_feet.yaml, cpg_core.foot_path with the abduction-first kinematics of a1_geometry.yaml).
# Every field is a schedule over frequency with knots at the floors' frequencies (issue 14: 2.0 / 2.5 / 3.0 Hz),
# so one frequency can be tuned alone (`tune_gait a1_feet_walk --frequency 3.0`) and
# `assemble_mapping a1_feet_walk --base a1_feet` joins the slices.
# Bounds: strides up to 0.30 m at 0.24-0.32 m under the hips stay inside the leg's 0.40 m reach; the foot floor
# keeps it a walk (two or three feet down, as the ERS-7's), and the trunk leans away from the swinging foot (sway).
study: a1_feet_walk
gait: walk
profile: a1
base_mapping: a1_feet
output_mapping: a1_feet_walk
parameters:
  - {name: duty_factor, path: gaits.walk.foot_path.duty_factor, low: 0.55, high: 0.85,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: step_length, path: gaits.walk.foot_path.step_length_m, low: 0.08, high: 0.30,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: ground_press, path: gaits.walk.foot_path.ground_press_m, low: 0.0, high: 0.02,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: lift_exponent, path: gaits.walk.foot_path.lift_exponent, low: 2.0, high: 8.0,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: front_step_height, path: gaits.walk.foot_path.front.step_height_m, low: 0.02, high: 0.10,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: hind_step_height, path: gaits.walk.foot_path.hind.step_height_m, low: 0.02, high: 0.10,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: front_stance_height, path: gaits.walk.foot_path.front.stance_height_m, low: 0.24, high: 0.32,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: hind_stance_height, path: gaits.walk.foot_path.hind.stance_height_m, low: 0.24, high: 0.32,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: front_neutral_x, path: gaits.walk.foot_path.front.neutral_x_m, low: -0.05, high: 0.05,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: hind_neutral_x, path: gaits.walk.foot_path.hind.neutral_x_m, low: -0.05, high: 0.05,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: sway, path: gaits.walk.foot_path.sway_m, low: 0.0, high: 0.05,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: hind_touchdown_phase, path: gaits.walk.foot_path.hind.touchdown_phase_cycles, low: -0.15, high: 0.15,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
conditions:                     # the floors' conditions (friction 0.9, amplitude 1.0), runs long enough that
  frequency_hz: [2.0, 2.5, 3.0]   # the lags have settled
  amplitude: [1.0]
  friction: [0.9]
  mass_scale: [1.0]
  seeds: [0]
  duration_s: 10.0
  warmup_s: 3.0
objective:
  max_lag_error_cycles: 0.05
  max_roll_pitch_rms_deg: 4.0
  speed_rising_with_frequency: true
  min_mean_duty_factor: 0.55    # a walk: three feet down most of the time
  min_foot_duty_factor: 0.3
prune:
  screen_s: 5.0
  max_lag_error_cycles: 0.2
