# Foot-path mapping (cpg_core.foot_path) for the Unitree A1 in PyBullet: each leg's J1 oscillator drives its toe
# along a locus under its hip, and the abduction-first inverse kinematics of config/a1_geometry.yaml gives the
# joints in the URDF's angles (cpg_core.abduction_chain). The abduction stays at 0 (lateral_m = the thigh's offset).
#
# The trot (2026-12-25), one 12-minute slice per knot of config/tuning/a1_feet_trot.yaml (10 s runs at friction 0.9,
# amplitude 1.0; lags within 0.05 cycle, roll/pitch RMS <= 4 deg, every foot down >= 10 % of the time, speed rising
# with frequency), joined by assemble_mapping:
# - 3 Hz: `tune_gait a1_feet_trot --frequency 3.0 --workers 1 --timeout 900`: trial 251 of 599, +1.461 m/s, lag err 0.019
# - 2.5 Hz: `tune_gait a1_feet_trot --frequency 2.5 --workers 1 --timeout 720`: trial 423 of 497, +1.013 m/s, lag err 0.025
# - 2 Hz: `tune_gait a1_feet_trot --frequency 2.0 --workers 1 --timeout 900` (trial 528 of 577, +0.913 m/s, 0.015 in
#   its 10 s runs, 0.052 cycle off over 30 s), then a copy of the tuning file with `duration_s: 30` and this
#   mapping as its base (study a1_feet_trot_long, 154 trials): trial 56, +0.891 m/s, lag err 0.029 over 30 s.
# Over the floors' 30 s cells (README "More robots"): Froude 0.20 / 0.26 / 0.54 at 2 / 2.5 / 3 Hz.
# The walk, likewise from config/tuning/a1_feet_walk.yaml (the same floors, plus a mean duty factor >= 0.55 and
# every foot down >= 30 %; `tune_gait a1_feet_walk --frequency F --workers 1 --timeout 720`, 10 s runs):
# - 2.5 Hz: trial 222 of 374, feasible: +0.451 m/s, lag err 0.041, duty 0.50-0.61;
# - 2 Hz and 3 Hz: no trial reached the duty floors (the A1's legs bounce at touchdown); the ones kept are on the
#   pattern with every other floor met: 2 Hz trial 129 of 380 (+0.508 m/s, lag err 0.009, mean duty 0.43),
#   3 Hz trial 129 of 168 (+0.502 m/s, lag err 0.015, mean duty 0.30);
#   `assemble_mapping a1_feet_walk --base a1_feet --trial a1_feet_walk_f2=129 --trial a1_feet_walk_f3=129`.
# Pace: a hand scan at 2.5 Hz (20 s): the trunk leans over the side that carries it (sway 5 cm; without it the pace
# falls at 2.5 and 3 Hz) and the hind pair's loci run 0.1 cycle ahead. Bound: the top-level values. Neither is
# tuned (reported in the README).
name: a1_feet
description: Unitree A1 (PyBullet, pybullet_data a1.urdf), foot-path mapping (loci + inverse kinematics)
profile: a1
frequency_hz: 2.0
foot_path:
  duty_factor: 0.5
  step_length_m: 0.15
  step_height_m: 0.06
  ground_press_m: 0.0
  lift_exponent: 2.0
  touchdown_phase_cycles: 0.0
  turn_sweep: 0.0
  lateral_m: 0.08505
  front: {neutral_x_m: 0.0, stance_height_m: 0.28}
  hind: {neutral_x_m: 0.0, stance_height_m: 0.28}
gaits:
  pace:
    foot_path:
      duty_factor: 0.6
      sway_m: 0.05
      hind: {touchdown_phase_cycles: 0.1}
  walk:
    frequency_hz: 2.0
    foot_path:
      duty_factor:
        frequency_hz: [2.0, 2.5, 3.0]
        values: [0.8439, 0.8294, 0.6805]
      step_length_m:
        frequency_hz: [2.0, 2.5, 3.0]
        values: [0.2153, 0.1752, 0.1725]
      step_height_m: 0.05
      sway_m:
        frequency_hz: [2.0, 2.5, 3.0]
        values: [0.0021, 0.0059, 0.0295]
      ground_press_m:
        frequency_hz: [2.0, 2.5, 3.0]
        values: [0.0044, 0.003, 0.006]
      lift_exponent:
        frequency_hz: [2.0, 2.5, 3.0]
        values: [5.9274, 6.4284, 3.7728]
      front:
        step_height_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [0.0992, 0.0779, 0.0637]
        stance_height_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [0.3126, 0.2613, 0.2975]
        neutral_x_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [0.0218, -0.0024, -0.0377]
      hind:
        step_height_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [0.0299, 0.0413, 0.0484]
        stance_height_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [0.2796, 0.2529, 0.3054]
        neutral_x_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [-0.0495, -0.0178, -0.0459]
        touchdown_phase_cycles:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [0.1126, 0.1114, -0.0178]
  trot:
    frequency_hz: 3.0
    foot_path:
      duty_factor:
        frequency_hz: [2.0, 2.5, 3.0]
        values: [0.6081, 0.5931, 0.4954]
      step_length_m:
        frequency_hz: [2.0, 2.5, 3.0]
        values: [0.2855, 0.2914, 0.2975]
      step_height_m: 0.04
      ground_press_m:
        frequency_hz: [2.0, 2.5, 3.0]
        values: [0.0056, 0.003, 0.0019]
      lift_exponent:
        frequency_hz: [2.0, 2.5, 3.0]
        values: [3.667, 3.1288, 2.3444]
      front:
        step_height_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [0.0546, 0.0686, 0.0763]
        stance_height_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [0.2799, 0.2754, 0.2654]
        neutral_x_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [0.0132, -0.0253, -0.0191]
      hind:
        step_height_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [0.0796, 0.0244, 0.029]
        stance_height_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [0.2813, 0.2779, 0.2487]
        neutral_x_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [-0.0473, 0.0117, -0.04]
        touchdown_phase_cycles:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [-0.0756, -0.0835, -0.0587]
