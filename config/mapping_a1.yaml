name: a1
profile: a1
description: Unitree A1 (PyBullet, pybullet_data a1.urdf), joint-space CPG mapping in the URDF's angles
frequency_hz: 2.0
joints:
  j1: {centre_deg: 45.0, gain_deg: 10.0, lead_cycles: 0.0, polarity: -1}
  j2: {centre_deg: 0.0, gain_deg: 0.0, lead_cycles: 0.0, polarity: 1}
  j3: {centre_deg: -90.0, gain_deg: 6.0, lead_cycles: 0.4, polarity: -1}
