# Mapping profile 'sim_feet': a foot-path mapping (cpg_core.foot_path) for the simulated ERS-7.
# Each leg's J1 oscillator phase drives its foot along a locus under the hip (a straight stance line, a
# cycloid swing with a flat-topped arch), and inverse kinematics (config/aibo_ers7_geometry.yaml, named by the
# robot profile) gives the 12 joint targets. The network, gait tables and transitions are the same as with the
# sinusoidal mappings; only the output mapping differs.
# Lengths in metres in the trunk frame relative to each hip (x forward, lateral outward); phases in cycles.
# Starting values (2026-12-24): feet under the sim_gaits stance pose (front 38 mm ahead of the hip, hind 44 mm
# behind it, 27.5 mm outward), 0.10 m below the hips so a 5 cm stride stays inside the leg's 0.136 m reach.
# trot: trial 42 of `tune_gait trot_feet` (97 trials, 2026-12-24; none met every constraint: this one had the
# worst lag error 0.104 cycle, roll/pitch RMS <= 3.2 deg, worst speed 0.092 m/s over the 12 corner conditions).
# Touchdown trim of trot by sim_touchdown_trim on 2026-12-24 10:30 UTC: iteration 3 of 5, grid main at 8 s per cell, 18/27 cells on the pattern, 0 tilting over 4 deg, mean |hind lag error| 0.018 cycle.
# Schema: see cpg_core/foot_path.py (foot-path mappings) or mapping_paper.yaml (joint mappings); schedules: values at frequency knots, linear, clamped at the ends.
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
  lateral_m: 0.0275
  front: {neutral_x_m: 0.038, stance_height_m: 0.1}
  hind: {neutral_x_m: -0.044, stance_height_m: 0.1}
gaits:
  walk:
    frequency_hz: 2.0
    foot_path: {duty_factor: 0.6}
  trot:
    frequency_hz: 2.0
    foot_path:
      duty_factor: 0.635470010668321
      step_length_m: 0.04766064343558742
      ground_press_m: 0.005870461933083425
      lift_exponent: 3.0215654982045703
      lateral_m: 0.03259670960626432
      front: {step_height_m: 0.01972584679403559, stance_height_m: 0.10657553722653347, neutral_x_m: 0.032342623048009875}
      hind:
        step_height_m: 0.031610152066547055
        stance_height_m: 0.1109335970411745
        neutral_x_m: -0.031318580765840646
        touchdown_phase_cycles:
          frequency_hz: [1.5, 2.0, 2.5]
          amplitude: [0.8, 1.0, 1.2]
          values:
          - [0.0832, 0.0334, 0.0515]
          - [0.0477, 0.0454, 0.0052]
          - [0.0467, 0.0167, 0.0001]
  pace: {frequency_hz: 2.0}
  bound: {frequency_hz: 2.0}
