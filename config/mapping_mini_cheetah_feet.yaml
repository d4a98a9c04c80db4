# Foot-path mapping (cpg_core.foot_path) for the MIT Mini Cheetah in PyBullet: each leg's J1 oscillator drives its
# toe along a locus under its hip, and the abduction-first inverse kinematics of config/mini_cheetah_geometry.yaml
# gives the joints in the URDF's angles (cpg_core.abduction_chain). The abduction stays at 0 (lateral_m = the
# thigh's offset). A trot mapping: the Mini Cheetah's default stays the joint-space `mini_cheetah`, whose walk
# keeps its pattern at 2-3 Hz where this file's untuned walk does so at 3 Hz only.
#
# The trot (2026-12-25), slices of config/tuning/mini_cheetah_feet_trot.yaml (friction 0.9, amplitude 1.0; lags
# within 0.05 cycle, roll/pitch RMS <= 4 deg, every foot down >= 10 %, speed rising with frequency):
# - first 10 s slices (`tune_gait mini_cheetah_feet_trot --frequency F --workers 1 --timeout 720`; 2 Hz trial 237,
#   2.5 Hz 171, 3 Hz 120), which left the pattern, slowed or fell over 30 s;
# - then copies of the tuning file with `duration_s: 30`, the mapping so far as their base, 12-14 minutes per slice:
#   3 Hz trial 26 of 120 (study mini_cheetah_feet_trot_long: +1.395 m/s, lag err 0.040); 2 Hz trial 82 of 278 and
#   2.5 Hz trial 207 of 264 (study mini_cheetah_feet_trot_long2, strides up to 0.36 m: +0.761 and +0.932 m/s,
#   lag err 0.044 and 0.036). The values are kept at full precision (the 3 Hz trot rounded to 1e-4 fell at 1.5 s:
#   it is sensitive to its start-up).
# Pace: the A1's hand-found values (sway 5 cm, hind loci 0.1 cycle ahead): no fall. Walk and bound: not tuned.
name: mini_cheetah_feet
description: MIT Mini Cheetah (PyBullet, pybullet_data mini_cheetah.urdf), foot-path mapping (loci + inverse kinematics)
profile: mini_cheetah
frequency_hz: 2.0
foot_path:
  duty_factor: 0.5
  step_length_m: 0.15
  step_height_m: 0.05
  ground_press_m: 0.0
  lift_exponent: 2.0
  touchdown_phase_cycles: 0.0
  turn_sweep: 0.0
  lateral_m: 0.062
  front: {neutral_x_m: 0.0, stance_height_m: 0.27}
  hind: {neutral_x_m: 0.0, stance_height_m: 0.27}
gaits:
  pace:
    foot_path:
      duty_factor: 0.6
      sway_m: 0.05
      hind: {touchdown_phase_cycles: 0.1}
  walk:
    frequency_hz: 2.0
    foot_path: {duty_factor: 0.75, step_length_m: 0.15, step_height_m: 0.05, sway_m: 0.02}
  trot:
    frequency_hz: 3.0
    foot_path:
      duty_factor:
        frequency_hz: [2.0, 2.5, 3.0]
        values: [0.698969445959749, 0.5921677921901285, 0.45925355059830225]
      step_length_m:
        frequency_hz: [2.0, 2.5, 3.0]
        values: [0.34679709054128105, 0.33704090726305325, 0.29095467194478086]
      step_height_m: 0.04
      ground_press_m:
        frequency_hz: [2.0, 2.5, 3.0]
        values: [0.0184112016267864, 0.0170231480173699, 0.0054622385244985396]
      lift_exponent:
        frequency_hz: [2.0, 2.5, 3.0]
        values: [3.411066318507097, 6.058840039554135, 5.5173007493922785]
      front:
        step_height_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [0.04379773353306837, 0.07783514245161373, 0.06613596101653345]
        stance_height_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [0.27110960081198704, 0.2745624696073335, 0.2959114957840877]
        neutral_x_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [0.016966756621087667, 0.03248007803330366, -0.04881440384625371]
      hind:
        step_height_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [0.0348278015880986, 0.020271475660094896, 0.03773952872701416]
        stance_height_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [0.27672454203627805, 0.2795756531670576, 0.2963286248322298]
        neutral_x_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [-0.01596135527910953, -0.02206096137402645, 0.04563907303906896]
        touchdown_phase_cycles:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [-0.042537727098222775, -0.07130271221137736, -0.10767869239127803]
