# Output mapping of the simulated MIT Mini Cheetah (profile mini_cheetah, pybullet_data's mini_cheetah.urdf), in
# the URDF's own angles: hip (j1) positive = forward, knee (j3) bent at positive angles (both polarity +1),
# abduction (j2) held, at +6 deg (every foot 6 deg to the left of the hip's vertical).
#
# Why the abduction centre: the URDF is not mirror-symmetric (the abduction and thigh links' centres of mass sit
# at +y on both sides), so the centre of mass is about 13 mm left of the middle and, with the abduction at 0, the
# right feet land 0.1-0.14 cycle late in the trot (8 s at 2 Hz: lags RF/RH/LH 0.61/0.13/0.55). Shifting the feet
# left (the trunk right over them) puts them back: +3 deg lag error 0.079, +6 deg 0.032, +7 deg 0.013 (roll RMS
# 2.9 / 4.0 / 4.3 deg). Changing the right knees' lead instead (0.22-0.4) left RF 0.14-0.08 late.
# Trot knee lead 0.35 cycle up to 2.5 Hz, 0.3 at 3 Hz (at 3 Hz 0.35 put the hind feet 0.095 cycle off, 0.3: 0.029).
# Hand scans at 2 Hz, 8 s, friction 0.9, servo bandwidth 15/s; the tuner's study: config/tuning/mini_cheetah_trot.yaml.
name: mini_cheetah
profile: mini_cheetah
description: MIT Mini Cheetah (PyBullet, pybullet_data mini_cheetah.urdf), joint-space CPG mapping in the URDF's angles
frequency_hz: 2.0
joints:
  j1: {centre_deg: -45.0, gain_deg: 10.0, lead_cycles: 0.0, polarity: 1}
  j2: {centre_deg: 6.0, gain_deg: 0.0, lead_cycles: 0.0, polarity: 1}
  j3: {centre_deg: 90.0, gain_deg: 6.0, lead_cycles: {frequency_hz: [2.5, 3.0], values: [0.35, 0.3]}, polarity: 1}
gaits:
  # trot at 3 Hz: the A1's fast trot (thigh 15 deg, knee 10 deg, hind knees leading 0.13 cycle, front 0.2) ran
  # at 0.63 m/s with lag error 0.053 in an 8 s hand scan but 0.225 in the tuner's 10 s run; tune_gait
  # mini_cheetah_trot --frequency 3.0 (14 trials, 400 s, none feasible; best trial 1: 0.38 m/s, lag error 0.022,
  # roll RMS 4.2 deg > 4) found no trot faster than these joints' values that stays on the floors, so the trot
  # keeps them (0.26 m/s at 3 Hz, lag error 0.029, roll RMS 3.9 deg).
  # walk: tune_gait mini_cheetah_walk (config/tuning/mini_cheetah_walk.yaml) by frequency slice, joined with
  # assemble_mapping (2026-12-15, --workers 1, --timeout 300-420 s, 10 s runs at friction 0.9; the base, knee
  # 12 deg / lead 0.25 from a hand scan, was feasible at 2.5 and 3 Hz but not at 2 Hz):
  #   2 Hz: trial 14 of 31 (feasible): worst v +0.323 m/s, lag err 0.035, roll/pitch RMS 6.8 deg
  #   2.5 Hz: trial 9 of 18 (feasible): worst v +0.377 m/s, lag err 0.029, roll/pitch RMS 4.2 deg
  #   3 Hz: trial 9 of 19 (feasible, the same values as 2.5 Hz's): worst v +0.437 m/s, lag err 0.029, 4.0 deg
  walk:
    joints:
      j1:
        centre_deg: {frequency_hz: [2.0, 2.5], values: [-47.9473, -48.6914]}
        gain_deg: {frequency_hz: [2.0, 2.5], values: [10.8774, 9.6371]}
      j2:
        centre_deg: {frequency_hz: [2.0, 2.5], values: [8.7229, 5.702]}
      j3:
        centre_deg: {frequency_hz: [2.0, 2.5], values: [102.3849, 88.158]}
        gain_deg: {frequency_hz: [2.0, 2.5], values: [12.0007, 13.907]}
        lead_cycles: {frequency_hz: [2.0, 2.5], values: [0.1791, 0.1704]}
