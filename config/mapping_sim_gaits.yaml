# Output mapping of the simulated ERS-7 (sim_bridge, PyBullet) for all four gaits: the simulator's default
# (config/sim_physics.yaml runner.mapping, config/cpg_node.yaml mapping). Schema: see mapping_paper.yaml.
#
# Per gait (front = LF, RF; hind = RH, LH; everything not listed is the paper's eq. (4)):
# - walk, trot: the hind knees of mapping_sim_tuned.yaml (lead, centre, gain; see that file for why the hind
#   knees must be re-phased: the mirrored hind legs otherwise land about 0.2 cycle early).
# - pace: with the paper's quarter-cycle knee lead (and with trot's hind knees) the lateral pairs lift together,
#   the trunk rolls onto the lifted side and the feet land out of order (measured with trot's hind knees, 7 s at
#   2 Hz, mu 0.9: lags RF/RH/LH 0.50/0.97/0.71 instead of 0.50/0.50/0.00, pace error 0.47 cycle). Found by an
#   Optuna TPE study over front/hind J1 and J3 centre, gain and knee lead (J2 kept; study 'pace_2.0', 45 trials of
#   7 s at 2.0 Hz, amplitude 1.0, mu 0.9, score = speed minus penalties for lag error > 0.03 cycle and roll/pitch
#   RMS > 2.9 deg; best trial 33: v +0.169 m/s, lag error 0.016, roll/pitch RMS 3.0/3.4 deg): the front J1 swings
#   about the vertical with a larger swing, the front knee leads its J1 by about half a cycle (it straightens while
#   the leg swings forward and bends as it pushes back), the hind J1 swings less and the hind knee moves in phase
#   with its J1. Tuned at 2 Hz only: at 1.5 Hz the same values put the hind feet 0.3 cycle late (14 further trials
#   at 1.5 Hz and a hind-knee-lead scan found no on-pattern pace there).
# - bound: NOT on its pattern. Its J1 and knee gains are scheduled over the amplitude command (x 1.05/1.2 at
#   amplitude 1.2, linear from 1.0): at amplitude 1.2 it pitched over within 0.6 s in 8 of 9 grid cells, at 1.05
#   in none (4 s runs at 1.5/2.0/2.5 Hz, mu 0.9); the swing still grows with the command.
# - bound (search): Best forward trial of three Optuna studies (about 90 trials of 7 s at 2 Hz, mu 0.9;
#   'bound_d' trial 2: v +0.141 m/s, but the hind feet land 0.2 cycle early, lag error 0.20, pitch RMS 7.2 deg).
#   Every bound trial that landed on its pattern went backwards (best: lag error 0.035 at v -0.091 m/s), and no
#   trial had a pitch RMS below 4.3 deg: with the front feet ~0.1 m ahead of the centre of mass and the hind feet
#   ~0.12 m behind it, the pair in stance cannot hold the trunk level while the other pair swings.
# Over the command grid (sim_gait_grid --grid main --duration 8, 2026-12-15; README "Simulated gaits"): lags within
# 0.05 cycle in walk 4/27, trot 10/27, pace 4/27, bound 0/27 cells; falls only in the bound (4/27); no gait meets
# all of issue 9's floors. Values below are for the commanded frequency (no frequency schedules yet: the
# studies above ran at 2 Hz only); config/tuning/<gait>.yaml hold the knee-lead schedules a longer study would tune.
# tune_gait (sim_bridge.tuning, config/tuning/<gait>.yaml: knee-lead schedules over 1.5/2.0/2.5 Hz) started from
# these values for pace and bound (5 trials each, 3 x 8 s per trial): its trial 0 was pruned at 1.5 Hz (lag error
# 0.28 / 0.29 > 0.2 in the screening run) and no trial was feasible, so its output was not shipped.
name: sim_gaits
description: 'Tuned on the PyBullet ERS-7: walk and trot as sim_tuned, pace re-tuned at 2 Hz, bound best found (not on its pattern)'
frequency_hz: 2.0
joints:
  j1: {centre_deg: -12.1358, gain_deg: 28.2629, lead_cycles: 0.0, polarity: 1}
  j2: {centre_deg: 12.0754, gain_deg: 13.9287, lead_cycles: 0.25, polarity: 1}
  j3: {centre_deg: 57.4698, gain_deg: 33.5249, lead_cycles: 0.25, polarity: 1}
legs:
  RH:
    j1: {polarity: -1}
  LH:
    j1: {polarity: -1}
gaits:
  walk:
    legs:
      RH:
        j3: {centre_deg: 76.0, gain_deg: 45.0, lead_cycles: 0.09}
      LH:
        j3: {centre_deg: 76.0, gain_deg: 45.0, lead_cycles: 0.09}
  trot:
    legs:
      RH:
        j3: {centre_deg: 70.0, gain_deg: 55.0, lead_cycles: 0.05}
      LH:
        j3: {centre_deg: 70.0, gain_deg: 55.0, lead_cycles: 0.05}
  pace:
    legs:
      LF:
        j1: {centre_deg: 2.44, gain_deg: 34.223}
        j3: {centre_deg: 40.797, gain_deg: 47.55, lead_cycles: 0.476}
      RF:
        j1: {centre_deg: 2.44, gain_deg: 34.223}
        j3: {centre_deg: 40.797, gain_deg: 47.55, lead_cycles: 0.476}
      RH:
        j1: {centre_deg: -7.992, gain_deg: 21.672}
        j3: {centre_deg: 77.878, gain_deg: 30.863, lead_cycles: -0.043}
      LH:
        j1: {centre_deg: -7.992, gain_deg: 21.672}
        j3: {centre_deg: 77.878, gain_deg: 30.863, lead_cycles: -0.043}
  bound:
    legs:
      LF:
        j1: {centre_deg: -18.409, gain_deg: {frequency_hz: [2.0], amplitude: [1.0, 1.2], values: [[24.186], [21.163]]}}
        j3: {centre_deg: 50.174, gain_deg: {frequency_hz: [2.0], amplitude: [1.0, 1.2], values: [[35.551], [31.107]]}, lead_cycles: 0.394}
      RF:
        j1: {centre_deg: -18.409, gain_deg: {frequency_hz: [2.0], amplitude: [1.0, 1.2], values: [[24.186], [21.163]]}}
        j3: {centre_deg: 50.174, gain_deg: {frequency_hz: [2.0], amplitude: [1.0, 1.2], values: [[35.551], [31.107]]}, lead_cycles: 0.394}
      RH:
        j1: {centre_deg: -32.062, gain_deg: {frequency_hz: [2.0], amplitude: [1.0, 1.2], values: [[16.637], [14.557]]}}
        j3: {centre_deg: 56.149, gain_deg: {frequency_hz: [2.0], amplitude: [1.0, 1.2], values: [[20.594], [18.02]]}, lead_cycles: -0.153}
      LH:
        j1: {centre_deg: -32.062, gain_deg: {frequency_hz: [2.0], amplitude: [1.0, 1.2], values: [[16.637], [14.557]]}}
        j3: {centre_deg: 56.149, gain_deg: {frequency_hz: [2.0], amplitude: [1.0, 1.2], values: [[20.594], [18.02]]}, lead_cycles: -0.153}

