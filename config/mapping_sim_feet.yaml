# Mapping profile 'sim_feet': a foot-path mapping (cpg_core.foot_path) for the simulated ERS-7.
# Each leg's J1 oscillator phase drives its foot along a locus under the hip (a straight stance line, a
# cycloid swing with a flat-topped arch), and inverse kinematics (config/aibo_ers7_geometry.yaml, named by the
# robot profile) gives the 12 joint targets. The network, gait tables and transitions are the same as with the
# sinusoidal mappings; only the output mapping differs.
# Lengths in metres in the trunk frame relative to each hip (x forward, lateral outward); phases in cycles.
# Starting values (2026-12-24): feet under the sim_gaits stance pose (front 38 mm ahead of the hip, hind 44 mm
# behind it, 27.5 mm outward), 0.10 m below the hips so a 5 cm stride stays inside the leg's 0.136 m reach.
name: sim_feet
profile: aibo_ers7
description: Foot-path mapping (task-space loci + inverse kinematics) for the simulated ERS-7
frequency_hz: 2.0
foot_path:
  duty_factor: 0.5
  step_length_m: 0.05
  step_height_m: 0.03
  ground_press_m: 0.005
  lift_exponent: 3.0
  touchdown_phase_cycles: 0.0
  lateral_m: 0.0275
  front: {neutral_x_m: 0.038, stance_height_m: 0.10}
  hind: {neutral_x_m: -0.044, stance_height_m: 0.10}
gaits:
  walk: {frequency_hz: 2.0, foot_path: {duty_factor: 0.6}}
  trot: {frequency_hz: 2.0}
  pace: {frequency_hz: 2.0}
  bound: {frequency_hz: 2.0}
