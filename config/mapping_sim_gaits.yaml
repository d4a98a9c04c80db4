name: sim_gaits
description: Tuned on the simulated ERS-7 for walk, trot, pace and bound (work in progress)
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
        j1: {centre_deg: -18.409, gain_deg: 24.186}
        j3: {centre_deg: 50.174, gain_deg: 35.551, lead_cycles: 0.394}
      RF:
        j1: {centre_deg: -18.409, gain_deg: 24.186}
        j3: {centre_deg: 50.174, gain_deg: 35.551, lead_cycles: 0.394}
      RH:
        j1: {centre_deg: -32.062, gain_deg: 16.637}
        j3: {centre_deg: 56.149, gain_deg: 20.594, lead_cycles: -0.153}
      LH:
        j1: {centre_deg: -32.062, gain_deg: 16.637}
        j3: {centre_deg: 56.149, gain_deg: 20.594, lead_cycles: -0.153}

