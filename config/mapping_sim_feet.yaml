# Mapping profile 'sim_feet': a foot-path mapping (cpg_core.foot_path) for the simulated ERS-7.
# Each leg's J1 oscillator phase drives its foot along a locus under the hip (a straight stance line, a
# cycloid swing with a flat-topped arch), and inverse kinematics (config/aibo_ers7_geometry.yaml, named by the
# robot profile) gives the 12 joint targets. The network, gait tables and transitions are the same as with the
# sinusoidal mappings; only the output mapping differs. Lengths in metres in the trunk frame relative to each
# hip (x forward, lateral outward); phases in cycles.
# How the values were found (2026-12-24; README "The foot-path mapping sim_feet"):
# - defaults: feet under the sim_gaits stance pose (front 38 mm ahead of the hip, hind 44 mm behind it), 0.10 m
#   below the hips so a 5 cm stride stays inside the leg's 0.136 m reach (each gait below overrides them).
# - trot: `tune_gait trot_feet` over all frequencies (97 trials; trial 42: worst lag error 0.104 cycle, roll/pitch
#   RMS <= 3.2 deg over the 12 corner conditions), then its 1.5 Hz slice (`--frequency 1.5`, 199 trials,
#   trial 46, joined by `assemble_mapping trot_feet --base sim_feet`), then the hind touchdown trim
#   (`sim_touchdown_trim --gait trot`, 5 iterations at gain 0.45 and 6 at gain 0.25, 8 s cells: 25/27 cells on
#   the pattern); turn_sweep 1.0: a turn differential also sweeps the feet along the rotation it asks for
#   (sim_speed_map: yaw gain 1.0-2.1 rad/s per unit differential, 0.12-0.82 with the stride differential alone).
#   Its 2.5 Hz knot since 2026-12-25: trial 212 of `tune_gait <copy> --frequency 2.5`, the copy being trot_feet.yaml
#   with study trot_feet_fast and objective.max_lag_error_cycles 0.12 (288 trials, 12 min;
#   worst lag error 0.037 cycle, roll/pitch RMS 3.4 deg, 0.22-0.31 m/s over its 6 conditions): duty 0.53 and
#   5.9 cm strides instead of 0.64 and 4.8 cm; the 30 s grid's best cell 0.223 -> 0.304 m/s, all nine 2.5 Hz
#   cells on the pattern. The hind touchdown trim is the one measured for the earlier knot.
#   Its 3 and 3.5 Hz knots (2026-12-25, for cmd_vel up to 0.45 m/s): slices of copies of trot_feet.yaml with knots
#   at 1.5-3.5 Hz and step_length up to 0.09 m, conditions amplitude x friction 0.6 / 1.2, 7 s runs: 3 Hz trial 171
#   of trot_feet_3hz_top_f3 (amplitude 1.0 / 1.25, lag bound 0.08; 216 trials, 15 min, started from trial 115 of a
#   0.8-1.2 slice; worst lag error 0.020 cycle, 0.34-0.40 m/s) and 3.5 Hz trial 307 of trot_feet_35r_f3.5
#   (amplitude 0.9 / 1.1, lag bound 0.05; 400 trials, 14 min; 0.038 cycle, 0.35-0.39 m/s; a slice at amplitude 1.0
#   alone found 0.43 m/s but fell at 1.1). Before them 3 Hz ran the 2.5 Hz values: 0.10 m/s worst, 0.165 cycle off.
# - walk: `tune_gait walk_feet --study walk_feet_sway` (147 trials, 12 min; trial 139: worst lag error 0.092 cycle,
#   roll/pitch RMS <= 4.8 deg over the 12 corner conditions), then sway_m 0.0125 by a scan (0 / 0.005 / 0.01 /
#   0.0115 / 0.0125 / 0.0135 / 0.015 / 0.02 over the 8 s grid): the trunk leans away from each swinging foot, so it no
#   longer tips onto it (14 -> 17 of 27 cells on the pattern, tilt 5.1 -> 4.0 deg). The hind touchdown trim did not
#   help the walk (sim_touchdown_trim --gait walk: 8-10 of 27 cells, the error moves with friction, not the trim).
#   Those are the 2.5 Hz knot. The 1.5 and 2 Hz knots are slices of walk_feet.yaml over amplitude 0.8 / 1.0 /
#   1.2 x friction 0.6 / 1.2 (the corners alone left the walk off its pattern at amplitude 1.0):
#   `tune_gait walk_feet --study walk_feet_a3 --frequency 2.0` (496 trials, 12 min; trial 388: worst lag error
#   0.030 cycle, roll/pitch RMS <= 3.4 deg; the study's fastest feasible trial 460 missed the pattern in 2 cells
#   at friction 0.9 of the 8 s grid) and `--study walk_feet_a3_f1.5 --frequency 1.5` (446 trials, 12 min,
#   starting from trial 422 of a 4-condition slice; trial 286: 0.033 cycle, 3.5 deg), both feasible, written
#   into the schedules by `assemble_mapping`. With them the walk keeps its pattern in all 27 cells of the 30 s
#   grid (16 before) and chose almost no sway (2-3 mm) below 2.5 Hz.
#   Its 3 and 3.5 Hz knots (2026-12-25, for cmd_vel up to 0.3 m/s; before them the walk topped out at 0.20 m/s):
#   `--frequency F --midpoints` slices (each knot also scored halfway to the one below) of a copy of
#   walk_feet.yaml with duty_factor down to 0.4, step_length up to 0.09 m, amplitude 1.0 x friction 0.6 / 1.2,
#   max_lag_error_cycles 0.08, max_roll_pitch_rms_deg 4.5, 7 s runs: 3 Hz trial 269 of walk_feet_3hz_f3_mid (529
#   trials, 15 min; 0.21-0.26 m/s, worst lag error 0.075 cycle at 2.75 Hz, roll/pitch RMS 5.0 deg; none of the
#   study reached 0.27 m/s at 3 Hz within the bounds), then on top of it 3.5 Hz trial 227 of
#   walk_feet_35_f3.5_mid (422 trials, 12 min; 0.27-0.30 m/s at 3.25 and 3.5 Hz, worst lag error 0.024 cycle,
#   roll/pitch RMS 4.2 deg). The locus's stance is 0.53-0.58 of the cycle; the feet touch the floor for 0.35-0.39.
# - pace: `tune_gait pace_feet --study pace_feet_sway` (281 trials, 10 min, sway_m in 15-45 mm, duty 0.5-0.7;
#   trial 156: worst lag error 0.131 cycle, roll/pitch RMS <= 4.6 deg over the 12 corner conditions, forward in
#   every one). Without sway every pace candidate went backwards.
#   Those are its 2 and 2.5 Hz knots. Its 1.5 Hz knot: `tune_gait pace_feet --frequency 1.5` (pace_feet.yaml
#   with frequency knots and amplitude 0.8 / 1.0 / 1.2 x friction 0.6 / 1.2; 352 trials, 10 min, none feasible),
#   trial 275 (worst lag error 0.020 cycle, roll RMS 4.6 deg), joined by `assemble_mapping pace_feet --base
#   sim_feet --trial pace_feet_f1.5=275`: the 30 s grid's 1.5 Hz cells all on the pattern (1 of 9 before).
#   Its 2 Hz knot: `tune_gait pace_feet --frequency 2.0` (309 trials, 9 min, none feasible), trial 11 (worst lag
#   error 0.055 cycle, roll 4.7 deg; `--trial pace_feet_f2=11`): 25 of 27 cells of the 30 s grid on the pattern.
#   The 2.5 Hz knot keeps trial 156.
# - bound: `tune_gait bound_feet --study bound_feet_sway` (163 trials, 10 min, sway_m in 10-45 mm, duty 0.5-0.8;
#   trial 18: forward in all 12 corner conditions, worst lag error 0.149 cycle, pitch RMS <= 7.8 deg). The
#   untuned bound went backwards everywhere. Since 2026-12-24 its knots are slices of bound_feet.yaml
#   (frequency knots, amplitude 0.8 / 1.0 / 1.2 x friction 0.6 / 1.2, 12 min each, none feasible):
#   1.5 Hz trial 268 of bound_feet_f1.5 (292 trials; worst lag error 0.029 cycle, pitch RMS 4.3 deg, worst
#   speed 0.038 m/s) and 2.5 Hz trial 228 of bound_feet_f2.5 (363 trials; 0.076 cycle, 4.3 deg, 0.020 m/s;
#   the "closest" trial 59 went backwards at 0.116 m/s), joined by `assemble_mapping bound_feet --base sim_feet
#   --trial ...`. The 2 Hz knot: trial 180 of a study on 14 s runs (a copy of bound_feet.yaml with
#   conditions.duration_s 14 and study bound_feet_long, `--frequency 2.0`, 202 trials, 13 min; 0.051 cycle,
#   5.3 deg, 0.021 m/s): on the 30 s grid's 2 Hz cells 7 of 9 on the pattern, against 3 of 9 for the 7 s
#   study's trial 50 (0.062 cycle, 4.4 deg), whose lags drifted off at amplitude 1.0 after 7 s.
name: sim_feet
description: Foot-path mapping (task-space loci + inverse kinematics) for the simulated ERS-7
profile: aibo_ers7
frequency_hz: 2.0
foot_path:
  duty_factor: 0.5
  step_length_m: 0.05
  step_height_m: 0.03
  ground_press_m: 0.005
  lift_exponent: 3.0
  touchdown_phase_cycles: 0.0
  turn_sweep: 0.0
  lateral_m: 0.0275
  front: {neutral_x_m: 0.038, stance_height_m: 0.1}
  hind: {neutral_x_m: -0.044, stance_height_m: 0.1}
gaits:
  walk:
    frequency_hz: 2.0
    foot_path:
      duty_factor:
        frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
        values: [0.6996, 0.6555, 0.7307, 0.5265, 0.5802]
      step_length_m:
        frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
        values: [0.0521, 0.0782, 0.0534, 0.0453, 0.0527]
      ground_press_m:
        frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
        values: [0.0057, 0.0081, 0.0076, 0.0037, 0.0064]
      lift_exponent:
        frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
        values: [6.9813, 7.2341, 6.4796, 2.1117, 2.5249]
      lateral_m:
        frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
        values: [0.0355, 0.0395, 0.0431, 0.01, 0.0298]
      sway_m:
        frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
        values: [0.0188, 0.0032, 0.0125, 0.0033, 0.0033]
      turn_sweep: 1.0
      front:
        step_height_m:
          frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
          values: [0.0333, 0.0252, 0.0425, 0.0256, 0.0262]
        stance_height_m:
          frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
          values: [0.1022, 0.1087, 0.1023, 0.1028, 0.1096]
        neutral_x_m:
          frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
          values: [0.0213, 0.0038, 0.0041, 0.0017, 0.0113]
      hind:
        step_height_m:
          frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
          values: [0.0375, 0.0415, 0.0426, 0.0209, 0.0445]
        stance_height_m:
          frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
          values: [0.0969, 0.1056, 0.0934, 0.0918, 0.0897]
        neutral_x_m:
          frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
          values: [-0.0347, -0.0569, -0.056, -0.048, -0.0513]
        touchdown_phase_cycles:
          frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
          values: [0.0528, 0.0704, 0.0944, 0.0331, 0.0965]
  trot:
    frequency_hz: 2.0
    foot_path:
      turn_sweep: 1.0
      duty_factor:
        frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
        values: [0.6488, 0.6355, 0.5335, 0.4581, 0.457]
      step_length_m:
        frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
        values: [0.0582, 0.0477, 0.059, 0.0576, 0.0524]
      ground_press_m:
        frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
        values: [0.0068, 0.0059, 0.0004, 0.0038, 0.0033]
      lift_exponent:
        frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
        values: [2.1051, 3.0216, 7.1652, 4.4556, 7.5942]
      lateral_m:
        frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
        values: [0.0441, 0.0326, 0.0251, 0.016, 0.0165]
      front:
        step_height_m:
          frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
          values: [0.0325, 0.0197, 0.0205, 0.0343, 0.0189]
        stance_height_m:
          frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
          values: [0.1048, 0.1066, 0.11, 0.1103, 0.1116]
        neutral_x_m:
          frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
          values: [0.0375, 0.0323, 0.023, 0.0009, 0.0131]
      hind:
        step_height_m:
          frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
          values: [0.0154, 0.0316, 0.039, 0.0442, 0.022]
        stance_height_m:
          frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
          values: [0.1032, 0.1109, 0.1034, 0.1028, 0.106]
        neutral_x_m:
          frequency_hz: [1.5, 2.0, 2.5, 3.0, 3.5]
          values: [-0.0324, -0.0313, -0.0511, -0.0199, -0.0165]
        touchdown_phase_cycles:
          frequency_hz: [1.5, 2.0, 2.5]
          amplitude: [0.8, 1.0, 1.2]
          values:
          - [0.1026, 0.0406, 0.045]
          - [0.0804, 0.0412, 0.0052]
          - [0.0389, 0.0186, 0.0058]
  pace:
    frequency_hz: 2.0
    foot_path:
      duty_factor:
        frequency_hz: [1.5, 2.0, 2.5]
        values: [0.6865, 0.6945, 0.6868]
      step_length_m:
        frequency_hz: [1.5, 2.0, 2.5]
        values: [0.0756, 0.0621, 0.0763]
      ground_press_m:
        frequency_hz: [1.5, 2.0, 2.5]
        values: [0.0021, 0.0065, 0.0066]
      lift_exponent:
        frequency_hz: [1.5, 2.0, 2.5]
        values: [3.0988, 4.6062, 3.5321]
      lateral_m:
        frequency_hz: [1.5, 2.0, 2.5]
        values: [0.0439, 0.0435, 0.044]
      sway_m:
        frequency_hz: [1.5, 2.0, 2.5]
        values: [0.0177, 0.0286, 0.0216]
      front:
        step_height_m:
          frequency_hz: [1.5, 2.0, 2.5]
          values: [0.0183, 0.0246, 0.0171]
        stance_height_m:
          frequency_hz: [1.5, 2.0, 2.5]
          values: [0.0899, 0.1028, 0.1037]
        neutral_x_m:
          frequency_hz: [1.5, 2.0, 2.5]
          values: [0.0388, 0.0352, 0.0322]
      hind:
        step_height_m:
          frequency_hz: [1.5, 2.0, 2.5]
          values: [0.0521, 0.0309, 0.0172]
        stance_height_m:
          frequency_hz: [1.5, 2.0, 2.5]
          values: [0.0887, 0.107, 0.1105]
        neutral_x_m:
          frequency_hz: [1.5, 2.0, 2.5]
          values: [-0.0528, -0.0262, -0.0181]
        touchdown_phase_cycles:
          frequency_hz: [1.5, 2.0, 2.5]
          values: [0.0147, 0.0175, 0.087]
  bound:
    frequency_hz: 2.0
    foot_path:
      duty_factor:
        frequency_hz: [1.5, 2.0, 2.5]
        values: [0.7918, 0.7834, 0.736]
      step_length_m:
        frequency_hz: [1.5, 2.0, 2.5]
        values: [0.035, 0.0311, 0.0416]
      ground_press_m:
        frequency_hz: [1.5, 2.0, 2.5]
        values: [0.0003, 0.0013, 0.0029]
      lift_exponent:
        frequency_hz: [1.5, 2.0, 2.5]
        values: [2.2047, 7.1704, 4.1617]
      lateral_m:
        frequency_hz: [1.5, 2.0, 2.5]
        values: [0.029, 0.031, 0.0224]
      sway_m:
        frequency_hz: [1.5, 2.0, 2.5]
        values: [0.0238, 0.0234, 0.0422]
      front:
        step_height_m:
          frequency_hz: [1.5, 2.0, 2.5]
          values: [0.055, 0.0419, 0.0191]
        stance_height_m:
          frequency_hz: [1.5, 2.0, 2.5]
          values: [0.1039, 0.1008, 0.1046]
        neutral_x_m:
          frequency_hz: [1.5, 2.0, 2.5]
          values: [0.0457, 0.0427, 0.0306]
      hind:
        step_height_m:
          frequency_hz: [1.5, 2.0, 2.5]
          values: [0.0244, 0.0455, 0.0548]
        stance_height_m:
          frequency_hz: [1.5, 2.0, 2.5]
          values: [0.1022, 0.0934, 0.1102]
        neutral_x_m:
          frequency_hz: [1.5, 2.0, 2.5]
          values: [-0.0103, -0.0089, -0.0333]
        touchdown_phase_cycles:
          frequency_hz: [1.5, 2.0, 2.5]
          values: [-0.0877, -0.0788, 0.0395]
