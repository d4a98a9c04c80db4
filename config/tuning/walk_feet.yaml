# Search space and conditions of `tune_gait walk_feet`: the walk's foot path in mapping_sim_feet.yaml
# (cpg_core.foot_path; schema in src/sim_bridge/sim_bridge/tuning/space.py). Every field is a schedule over the
# commanded frequency with knots at the grid's frequencies, as in trot_feet.yaml, so one frequency can be tuned
# alone (`tune_gait walk_feet --frequency 1.5`) and `assemble_mapping walk_feet --base sim_feet` joins the slices.
# (The shipped 2 Hz walk, trial 139 of study walk_feet_sway, was searched with one value per field.)
# Bounds: the stance line 0.088-0.112 m under the hips keeps an 8 cm stride inside the 0.136 m reach; the
# touchdown trim of the hind legs takes out a steady offset of their footfalls against the front ones.
# The 3 and 3.5 Hz knots (2026-12-25, for cmd_vel up to 0.3 m/s) are `--frequency F --midpoints` slices of a
# copy of this file with duty_factor down to 0.4, step_length up to 0.09 m, conditions amplitude 1.0 x friction
# 0.6 / 1.2, max_lag_error_cycles 0.08 and max_roll_pitch_rms_deg 4.5: 3 Hz trial 269 of walk_feet_3hz_f3_mid,
# then 3.5 Hz trial 227 of walk_feet_35_f3.5_mid on top of it; see the header of mapping_sim_feet.yaml.
study: walk_feet
gait: walk
profile: aibo_ers7
base_mapping: sim_feet
output_mapping: walk_feet_tuned
parameters:
  - {name: duty_factor, path: gaits.walk.foot_path.duty_factor, low: 0.5, high: 0.75,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: step_length, path: gaits.walk.foot_path.step_length_m, low: 0.03, high: 0.08,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: ground_press, path: gaits.walk.foot_path.ground_press_m, low: 0.0, high: 0.01,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: lift_exponent, path: gaits.walk.foot_path.lift_exponent, low: 2.0, high: 8.0,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: lateral, path: gaits.walk.foot_path.lateral_m, low: 0.01, high: 0.045,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: front_step_height, path: gaits.walk.foot_path.front.step_height_m, low: 0.015, high: 0.045,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: hind_step_height, path: gaits.walk.foot_path.hind.step_height_m, low: 0.015, high: 0.045,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: front_stance_height, path: gaits.walk.foot_path.front.stance_height_m, low: 0.088, high: 0.112,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: hind_stance_height, path: gaits.walk.foot_path.hind.stance_height_m, low: 0.088, high: 0.112,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: front_neutral_x, path: gaits.walk.foot_path.front.neutral_x_m, low: 0.0, high: 0.05,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: hind_neutral_x, path: gaits.walk.foot_path.hind.neutral_x_m, low: -0.06, high: 0.0,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: hind_touchdown_phase, path: gaits.walk.foot_path.hind.touchdown_phase_cycles, low: -0.1, high: 0.1,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: sway, path: gaits.walk.foot_path.sway_m, low: 0.0, high: 0.03,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
conditions:                     # the grid's amplitudes (the corners alone left the walk off its pattern at
  frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]   # amplitude 1.0) and its corner frictions
  amplitude: [0.8, 1.0, 1.2]
  friction: [0.6, 1.2]
  mass_scale: [1.0]
  seeds: [0]
  duration_s: 7.0
  warmup_s: 2.5
objective:
  max_lag_error_cycles: 0.05
  max_roll_pitch_rms_deg: 4.0
  speed_rising_with_frequency: true
prune:
  screen_s: 4.0
  max_lag_error_cycles: 0.2
