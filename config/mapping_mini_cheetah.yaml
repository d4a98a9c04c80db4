name: mini_cheetah
profile: mini_cheetah
description: MIT Mini Cheetah (PyBullet, pybullet_data mini_cheetah.urdf), joint-space CPG mapping in the URDF's angles
frequency_hz: 2.0
joints:
  j1: {centre_deg: -45.0, gain_deg: 15.0, lead_cycles: 0.0, polarity: 1}
  j2: {centre_deg: 0.0, gain_deg: 0.0, lead_cycles: 0.0, polarity: 1}
  j3: {centre_deg: 90.0, gain_deg: 15.0, lead_cycles: 0.25, polarity: 1}
