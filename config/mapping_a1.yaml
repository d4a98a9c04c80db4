# Output mapping of the simulated Unitree A1 (profile a1, pybullet_data's a1.urdf), in the URDF's own angles:
# thigh (j1) positive = backward, so polarity -1 makes the CPG's positive output swing a leg forward; knee (j3)
# bent at negative angles, polarity -1 bends it further as the oscillator rises; abduction (j2) held at 0.
# The same values for all four legs: the A1's legs are alike (all knees point backward).
#
# Found by hand scans (sim_bridge.runner, 8 s runs, friction 0.9, servo bandwidth 15/s) and checked with the
# tuner (config/tuning/a1_trot.yaml, 2026-12-15, --workers 1, 420 s per slice, 10 s runs at friction 0.9):
#   tune_gait a1_trot --frequency 2.5: 64 trials (32 pruned); trial 0 (these values) feasible at 0.301 m/s, lag
#     error 0.020; the best, trial 28, 0.313 m/s with 8 values changed: within noise, these kept.
#   tune_gait a1_trot --frequency 3.0: 29 trials; best feasible trial 10 at 0.261 m/s, slower than these values
#     (0.39 m/s over 30 s); the faster variant under `gaits.trot` (not shipped) lies outside its box.
# Over 30 s at 2.0 / 2.5 / 3.0 Hz every walk and trot cell is on its pattern (README "More robots").
# Why the joints' values (the trot's below 3 Hz; pace and bound use them untuned):
# - knee lead 0.4 cycle (0.35 at 2.5 Hz, where 0.4 put the hind feet 0.06 off): 0.3 and 0.45 put the hind feet 0.2-0.3 cycle off the trot; 0.35 is on it at 3 Hz
#   (lag error 0.024) but not at 2 Hz (0.11).
# - knee swing 6 deg: 8-12 deg make the trunk bounce (duty factors 0.25-0.35) and the feet leave the pattern.
# - thigh swing 10 deg at 2 Hz, 15 deg at 3 Hz (a schedule over frequency): 15 deg at 2 Hz put the hind feet
#   0.47 cycle off; 10 deg at 3 Hz is on the pattern but slower (0.24 vs 0.43 m/s); 18-24 deg at 4 Hz fell or
#   left the pattern (the servo's 15/s bandwidth realises about 60 % of a 4 Hz swing).
name: a1
profile: a1
description: Unitree A1 (PyBullet, pybullet_data a1.urdf), joint-space CPG mapping in the URDF's angles
frequency_hz: 2.0
joints:
  j1: {centre_deg: 45.0, gain_deg: {frequency_hz: [2.0, 2.5, 3.0], values: [10.0, 12.0, 15.0]}, lead_cycles: 0.0,
       polarity: -1}
  j2: {centre_deg: 0.0, gain_deg: 0.0, lead_cycles: 0.0, polarity: 1}
  j3: {centre_deg: -90.0, gain_deg: 6.0, lead_cycles: {frequency_hz: [2.0, 2.5, 3.0], values: [0.4, 0.35, 0.4]}, polarity: -1}
gaits:
  # trot: the joints' values. NOT shipped: a faster 3 Hz variant found by hand (knee 10 deg, hind knees leading
  # 0.13 cycle, front 0.2; 30 s: 0.94 m/s, Froude 0.23, lags within 0.013) is not a trot: its front toes touch
  # the floor 1 % of the time (5 touchdowns in 27 s), the hind pair carries the trunk (README "More robots").
  # walk (lateral sequence, lags 0.5/0.25/0.75): a larger knee swing leading less; hand scan at 2 Hz, 8 s:
  # knee 10 deg / lead 0.2 on the pattern (lag error 0.007, 0.46 m/s); leads 0.15 and 0.25 fell, 14 deg fell.
  walk:
    joints:
      j3: {gain_deg: 10.0, lead_cycles: 0.2}
