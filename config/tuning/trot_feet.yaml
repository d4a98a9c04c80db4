# Search space and conditions of `tune_gait trot_feet`: the trot's foot path in mapping_sim_feet.yaml
# (cpg_core.foot_path; schema in src/sim_bridge/sim_bridge/tuning/space.py). Every field is a schedule over the
# commanded frequency with knots at the grid's frequencies, so the study runs slice by slice
# (`tune_gait trot_feet --frequency 1.5`) and `assemble_mapping trot_feet --base sim_feet` joins the slices.
# The hind touchdown trim is not searched here: `sim_touchdown_trim` measures it afterwards over the whole grid.
# Bounds: the stance line 0.088-0.112 m under the hips keeps an 8 cm stride inside the 0.136 m reach. The duty
# factor reaches down to 0.36 (0.42 before 2026-12-25). The 2.5 Hz knot since then is trial 212 of a slice study
# on a copy of this file with max_lag_error_cycles 0.12 (study trot_feet_fast, `--frequency 2.5`, 288 trials):
# the looser bound let the search look at fast strides whose hind feet land late, which the touchdown trim can
# take out; trial 212 (duty 0.53, 5.9 cm strides, 0.22-0.31 m/s) is within 0.05 cycle without it.
# The 3 and 3.5 Hz knots (2026-12-25) are slices of copies of this file with step_length up to 0.09 m: 3 Hz at
# amplitude 1.0 / 1.25 with max_lag_error_cycles 0.08 (study trot_feet_3hz_top, trial 171), 3.5 Hz at amplitude
# 0.9 / 1.1 (study trot_feet_35r, trial 307); see the header of mapping_sim_feet.yaml.
study: trot_feet
gait: trot
profile: aibo_ers7
base_mapping: sim_feet
output_mapping: trot_feet_tuned
parameters:
  - {name: duty_factor, path: gaits.trot.foot_path.duty_factor, low: 0.36, high: 0.65,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: step_length, path: gaits.trot.foot_path.step_length_m, low: 0.03, high: 0.08,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: ground_press, path: gaits.trot.foot_path.ground_press_m, low: 0.0, high: 0.01,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: lift_exponent, path: gaits.trot.foot_path.lift_exponent, low: 2.0, high: 8.0,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: lateral, path: gaits.trot.foot_path.lateral_m, low: 0.01, high: 0.045,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: front_step_height, path: gaits.trot.foot_path.front.step_height_m, low: 0.015, high: 0.045,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: hind_step_height, path: gaits.trot.foot_path.hind.step_height_m, low: 0.015, high: 0.045,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: front_stance_height, path: gaits.trot.foot_path.front.stance_height_m, low: 0.088, high: 0.112,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: hind_stance_height, path: gaits.trot.foot_path.hind.stance_height_m, low: 0.088, high: 0.112,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: front_neutral_x, path: gaits.trot.foot_path.front.neutral_x_m, low: 0.0, high: 0.05,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
  - {name: hind_neutral_x, path: gaits.trot.foot_path.hind.neutral_x_m, low: -0.06, high: 0.0,
     knots: {frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]}}
conditions:                     # the grid's corners in amplitude and friction (its middle values lie in between)
  frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]   # 3 and 3.5 Hz: above the gait grid, for cmd_vel's 0.45 m/s
  amplitude: [0.8, 1.0, 1.2]   # 1.0 too: with the corners alone the 1.5 Hz knot slowed from 0.8 to 1.0 at mu 1.2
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
