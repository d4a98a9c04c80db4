# Foot-path mapping (cpg_core.foot_path) for the MIT Mini Cheetah in PyBullet: each leg's J1 oscillator drives its
# toe along a locus under its hip, and the abduction-first inverse kinematics of config/mini_cheetah_geometry.yaml
# gives the joints in the URDF's angles (cpg_core.abduction_chain). The abduction stays at 0 (lateral_m = the
# thigh's offset). A trot mapping: the Mini Cheetah's default stays the joint-space `mini_cheetah`, whose walk
# keeps its pattern at 2-3 Hz where this file's untuned walk does so at 3 Hz only.
#
# The trot (2026-12-25), slices of config/tuning/mini_cheetah_feet_trot.yaml (friction 0.9, amplitude 1.0; lags
# within 0.05 cycle, roll/pitch RMS <= 4 deg, every foot down >= 10 %, speed rising with frequency):
# - 2 Hz: `tune_gait mini_cheetah_feet_trot --frequency 2.0 --workers 1 --timeout 720` (10 s runs): trial 237 of 295,
#   +0.738 m/s in 10 s, +0.549 m/s over 30 s;
# - 2.5 Hz and 3 Hz: the 10 s slices' best (2.5 Hz trial 171, 3 Hz trial 120) left the pattern or fell over 30 s,
#   so a copy of the tuning file with `duration_s: 30` and their assembled mapping as its base (study
#   mini_cheetah_feet_trot_long, 12 minutes per slice) gave 2.5 Hz trial 80 of 123 (+0.807 m/s, lag err 0.038)
#   and 3 Hz trial 26 of 120 (+1.395 m/s, lag err 0.040); 3 Hz's values are kept at full precision (rounded to
#   1e-4 the run fell at 1.5 s: this trot is sensitive to its start-up).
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
        values: [0.6793, 0.6254, 0.45925355059830225]
      step_length_m:
        frequency_hz: [2.0, 2.5, 3.0]
        values: [0.2957, 0.2551, 0.29095467194478086]
      step_height_m: 0.04
      ground_press_m:
        frequency_hz: [2.0, 2.5, 3.0]
        values: [0.0159, 0.0084, 0.0054622385244985396]
      lift_exponent:
        frequency_hz: [2.0, 2.5, 3.0]
        values: [2.4174, 7.2416, 5.5173007493922785]
      front:
        step_height_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [0.0368, 0.0919, 0.06613596101653345]
        stance_height_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [0.2713, 0.2818, 0.2959114957840877]
        neutral_x_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [0.0213, 0.0407, -0.04881440384625371]
      hind:
        step_height_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [0.0417, 0.0339, 0.03773952872701416]
        stance_height_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [0.2822, 0.279, 0.2963286248322298]
        neutral_x_m:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [-0.0231, -0.0002, 0.04563907303906896]
        touchdown_phase_cycles:
          frequency_hz: [2.0, 2.5, 3.0]
          values: [-0.0174, -0.0247, -0.10767869239127803]
