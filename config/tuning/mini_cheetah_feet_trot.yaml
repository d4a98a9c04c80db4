# Search space and conditions of `tune_gait mini_cheetah_feet_trot`: the MIT Mini Cheetah's trot on the foot path
# (config/mapping_mini_cheetah_feet.yaml, cpg_core.foot_path with the abduction-first kinematics of mini_cheetah_geometry.yaml).
# Every field is a schedule over frequency with knots at the floors' frequencies (issue 14: 2.0 / 2.5 / 3.0 Hz),
# so one frequency can be tuned alone (`tune_gait mini_cheetah_feet_trot --frequency 3.0`) and
# `assemble_mapping mini_cheetah_feet_trot --base mini_cheetah_feet` joins the slices.
# Bounds: strides up to 0.36 m at 0.23-0.31 m under the hips stay inside the leg's 0.389 m reach; the foot floor
# keeps both pairs carrying the trunk (a trot on its hind pair alone is fast and not a trot).
study: mini_cheetah_feet_trot
gait: trot
profile: mini_cheetah
base_mapping: mini_cheetah_feet
output_mapping: mini_cheetah_feet_trot
parameters:
  - {name: duty_factor, path: gaits.trot.foot_path.duty_factor, low: 0.4, high: 0.7,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: step_length, path: gaits.trot.foot_path.step_length_m, low: 0.08, high: 0.36,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: ground_press, path: gaits.trot.foot_path.ground_press_m, low: 0.0, high: 0.02,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: lift_exponent, path: gaits.trot.foot_path.lift_exponent, low: 2.0, high: 8.0,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: front_step_height, path: gaits.trot.foot_path.front.step_height_m, low: 0.02, high: 0.10,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: hind_step_height, path: gaits.trot.foot_path.hind.step_height_m, low: 0.02, high: 0.10,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: front_stance_height, path: gaits.trot.foot_path.front.stance_height_m, low: 0.23, high: 0.31,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: hind_stance_height, path: gaits.trot.foot_path.hind.stance_height_m, low: 0.23, high: 0.31,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: front_neutral_x, path: gaits.trot.foot_path.front.neutral_x_m, low: -0.05, high: 0.05,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: hind_neutral_x, path: gaits.trot.foot_path.hind.neutral_x_m, low: -0.05, high: 0.05,
     knots: {frequency_hz: [2.0, 2.5, 3.0]}}
  - {name: hind_touchdown_phase, path: gaits.trot.foot_path.hind.touchdown_phase_cycles, low: -0.15, high: 0.15,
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
  min_foot_duty_factor: 0.1
prune:
  screen_s: 5.0
  max_lag_error_cycles: 0.2
