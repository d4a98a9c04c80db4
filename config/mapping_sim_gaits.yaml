# Output mapping of the simulated ERS-7 (sim_bridge, PyBullet) for all four gaits: the simulator's default
# (config/sim_physics.yaml runner.mapping, config/cpg_node.yaml mapping). Schema: see mapping_paper.yaml.
#
# Per gait (front = LF, RF; hind = RH, LH; everything not listed is the paper's eq. (4)):
# - walk: the hind knees of mapping_sim_tuned.yaml (lead, centre, gain; see that file for why the hind knees must
#   be re-phased: the mirrored hind legs otherwise land about 0.2 cycle early). Unchanged by the 2026-12-15
#   studies (below): none of their trials was better at the grid's conditions and kept the walk's pattern at
#   2 Hz, amplitude 1, mu 0.9.
# - trot: every field tune_gait searches (config/tuning/trot.yaml: front/hind J1 centre and gain, front/hind knee
#   centre, gain and lead, J2 centre and gain) is a schedule over the commanded frequency with knots 1.5/2.0/2.5
#   Hz, interpolated linearly. 2.0 and 2.5 Hz keep sim_tuned's values (the base: no trial of the studies beat
#   them); 1.5 Hz is trial 21 of the 1.5 Hz study: front J1 further back (centre -21 deg), front knee leading by
#   0.35 cycle with less swing, J2 swinging 5 deg instead of 14 (lags within 0.085 cycle at its four conditions
#   instead of 0.21+, roll/pitch RMS up to 6.8 deg instead of 8-12, but only 0.05-0.07 m/s at amplitude 0.8).
#   A knot at 1.75 Hz repeats the 2 Hz values (added by hand after assembling): halfway between the 1.5 and 2 Hz
#   values the feet landed 0.12-0.25 cycle off at 1.75 Hz (sim_gait_grid --grid unseen --gaits trot --duration
#   10: 0 of 4 cells at 1.75 Hz on the pattern), so the 1.5 Hz values act only below 1.75 Hz. The unseen grid's
#   1.75 Hz cells are therefore no longer unseen for the trot.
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
#
# Studies of 2026-12-15 (tune_gait --frequency F, TPE with constraints, 2 workers, nice 10, on a machine at load
# 4-9 from other jobs, so about 3-6 trials a minute; each trial = a 4 s screening run + 4 runs of 7 s, warm-up
# 2.5 s, at amplitude 0.8/1.2 x friction 0.6/1.2 at that frequency; constraints: no fall, lags within 0.05 cycle,
# roll/pitch RMS <= 4 deg, walk also mean duty >= 0.55; objective: worst speed):
#   trot 2.5 Hz: 64 trials over a wide box (J1 centres -30..10, gains 15..40, knee centres 35..90; 37 pruned) and
#     26 over the box of config/tuning/trot.yaml: the base stayed the closest to feasible (worst lag error 0.057,
#     v 0.21-0.43 m/s, roll/pitch <= 3.2 deg); trial 20 of the wide box reached 0.46 m/s at amplitude 1.2, mu 1.2.
#   trot 2.0 Hz: 45 trials; best trial 11 (violation 2.25) vs the base (2.40): within noise, slower, kept base.
#   trot 1.5 Hz: 50 trials (base pruned: lag error 0.21 in the screening run); trial 21 shipped.
#   walk 2.0 Hz: 34 trials (9 pruned), none with every lag within 0.08 cycle; the ones with roll/pitch RMS <= 4.2
#     deg (trials 17, 23, 31; e.g. 17: J2 centre 24 deg with 4 deg of swing, a wide stance, mean duty >= 0.55)
#     were off the walk's pattern (lag error 0.28-0.39; trial 17 at 2 Hz/A 1/mu 0.9: hind feet 0.2 cycle early)
#     or went backwards: the lag constraint binds.
#   walk 1.5 Hz: 16 trials (10 pruned, the base among them); best trial 12 lags <= 0.14 but v 0.02-0.09 m/s: kept base.
#   pace 2.5 Hz: 15 trials (12 pruned) of config/tuning/pace.yaml; best trial 2 lags 0.04-0.21: kept the pace.
# What binds: the footfall-lag constraint in every slice (no trial of any slice was feasible); for the trot's
# 0.5 m/s the J1 servo speed: 4.87 rad/s x ~0.117 m hip-to-foot = at most ~0.57 m/s foot speed relative to the
# trunk from J1, and at 2.5 Hz J1's commanded 28 deg swing needs 7.7 rad/s, so the realised swing is set by the
# servo, not by the gain.
# Over the command grid: README "Simulated gaits" (sim_gait_grid --grid main --duration 8).
# assemble_mapping trot --trial trot_f2=0 --trial trot_f2.5=0 --trial trot_f1.5=21:
#   trot at 1.5 Hz: trot_f1.5: trial 21 of 50 (INFEASIBLE), worst v +0.049 m/s, lag err 0.085, roll/pitch RMS 6.8 deg
#   trot at 2 Hz: trot_f2: trial 0 of 45 (INFEASIBLE), worst v +0.146 m/s, lag err 0.160, roll/pitch RMS 4.8 deg
#   trot at 2.5 Hz: trot_f2.5: trial 0 of 26 (INFEASIBLE), worst v +0.209 m/s, lag err 0.057, roll/pitch RMS 3.2 deg
# Schema: see mapping_paper.yaml (schedules: values at frequency knots, linear, clamped at the ends).
name: sim_gaits
profile: aibo_ers7                # angles for this robot profile: loading it for another robot is refused
description: 'Tuned on the PyBullet ERS-7: walk as sim_tuned, trot scheduled over frequency (re-tuned at 1.5 Hz), pace
  re-tuned at 2 Hz, bound best found (not on its pattern)'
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
        j3:
          centre_deg:
            frequency_hz: [1.5, 1.75, 2.0, 2.5]
            values: [67.2061, 70.0, 70.0, 70.0]
          gain_deg:
            frequency_hz: [1.5, 1.75, 2.0, 2.5]
            values: [55.457, 55.0, 55.0, 55.0]
          lead_cycles:
            frequency_hz: [1.5, 1.75, 2.0, 2.5]
            values: [0.0891, 0.05, 0.05, 0.05]
        j1:
          centre_deg:
            frequency_hz: [1.5, 1.75, 2.0, 2.5]
            values: [-7.635, -12.1358, -12.1358, -12.1358]
          gain_deg:
            frequency_hz: [1.5, 1.75, 2.0, 2.5]
            values: [30.5515, 28.2629, 28.2629, 28.2629]
      LH:
        j3:
          centre_deg:
            frequency_hz: [1.5, 1.75, 2.0, 2.5]
            values: [67.2061, 70.0, 70.0, 70.0]
          gain_deg:
            frequency_hz: [1.5, 1.75, 2.0, 2.5]
            values: [55.457, 55.0, 55.0, 55.0]
          lead_cycles:
            frequency_hz: [1.5, 1.75, 2.0, 2.5]
            values: [0.0891, 0.05, 0.05, 0.05]
        j1:
          centre_deg:
            frequency_hz: [1.5, 1.75, 2.0, 2.5]
            values: [-7.635, -12.1358, -12.1358, -12.1358]
          gain_deg:
            frequency_hz: [1.5, 1.75, 2.0, 2.5]
            values: [30.5515, 28.2629, 28.2629, 28.2629]
      LF:
        j1:
          centre_deg:
            frequency_hz: [1.5, 1.75, 2.0, 2.5]
            values: [-21.2196, -12.1358, -12.1358, -12.1358]
          gain_deg:
            frequency_hz: [1.5, 1.75, 2.0, 2.5]
            values: [27.3923, 28.2629, 28.2629, 28.2629]
        j3:
          centre_deg:
            frequency_hz: [1.5, 1.75, 2.0, 2.5]
            values: [55.1985, 57.4698, 57.4698, 57.4698]
          gain_deg:
            frequency_hz: [1.5, 1.75, 2.0, 2.5]
            values: [25.1846, 33.5249, 33.5249, 33.5249]
          lead_cycles:
            frequency_hz: [1.5, 1.75, 2.0, 2.5]
            values: [0.3482, 0.25, 0.25, 0.25]
      RF:
        j1:
          centre_deg:
            frequency_hz: [1.5, 1.75, 2.0, 2.5]
            values: [-21.2196, -12.1358, -12.1358, -12.1358]
          gain_deg:
            frequency_hz: [1.5, 1.75, 2.0, 2.5]
            values: [27.3923, 28.2629, 28.2629, 28.2629]
        j3:
          centre_deg:
            frequency_hz: [1.5, 1.75, 2.0, 2.5]
            values: [55.1985, 57.4698, 57.4698, 57.4698]
          gain_deg:
            frequency_hz: [1.5, 1.75, 2.0, 2.5]
            values: [25.1846, 33.5249, 33.5249, 33.5249]
          lead_cycles:
            frequency_hz: [1.5, 1.75, 2.0, 2.5]
            values: [0.3482, 0.25, 0.25, 0.25]
    joints:
      j2:
        centre_deg:
          frequency_hz: [1.5, 1.75, 2.0, 2.5]
          values: [13.6438, 12.0754, 12.0754, 12.0754]
        gain_deg:
          frequency_hz: [1.5, 1.75, 2.0, 2.5]
          values: [5.1476, 13.9287, 13.9287, 13.9287]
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
        j1:
          centre_deg: -18.409
          gain_deg:
            frequency_hz: [2.0]
            amplitude: [1.0, 1.2]
            values:
            - [24.186]
            - [21.163]
        j3:
          centre_deg: 50.174
          gain_deg:
            frequency_hz: [2.0]
            amplitude: [1.0, 1.2]
            values:
            - [35.551]
            - [31.107]
          lead_cycles: 0.394
      RF:
        j1:
          centre_deg: -18.409
          gain_deg:
            frequency_hz: [2.0]
            amplitude: [1.0, 1.2]
            values:
            - [24.186]
            - [21.163]
        j3:
          centre_deg: 50.174
          gain_deg:
            frequency_hz: [2.0]
            amplitude: [1.0, 1.2]
            values:
            - [35.551]
            - [31.107]
          lead_cycles: 0.394
      RH:
        j1:
          centre_deg: -32.062
          gain_deg:
            frequency_hz: [2.0]
            amplitude: [1.0, 1.2]
            values:
            - [16.637]
            - [14.557]
        j3:
          centre_deg: 56.149
          gain_deg:
            frequency_hz: [2.0]
            amplitude: [1.0, 1.2]
            values:
            - [20.594]
            - [18.02]
          lead_cycles: -0.153
      LH:
        j1:
          centre_deg: -32.062
          gain_deg:
            frequency_hz: [2.0]
            amplitude: [1.0, 1.2]
            values:
            - [16.637]
            - [14.557]
        j3:
          centre_deg: 56.149
          gain_deg:
            frequency_hz: [2.0]
            amplitude: [1.0, 1.2]
            values:
            - [20.594]
            - [18.02]
          lead_cycles: -0.153
