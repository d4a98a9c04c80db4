# Output mapping of the paper (its eq. 4), as published: joint angle = centre + polarity * gain * s, where
# s = r sin(theta) / R_ref is the normalised oscillator output (sin(theta) at the nominal amplitude). At the
# nominal amplitude the LF joints span the paper's measured ranges: J1 (-40.3987, 16.1272),
# J2 (-1.8532, 26.0041), J3 (23.9449, 90.9948) degrees (centre +- gain, to the paper's 4 decimals).
#
# Schema (read by cpg_core.mapping; any config/mapping_<name>.yaml in it is accepted):
#   frequency_hz: default gait frequency with this mapping
#   joints: {j1|j2|j3: {centre_deg, gain_deg, lead_cycles, polarity}}   per joint role, every leg
#   legs:   {LF|RF|RH|LH: {j1|j2|j3: {...any of those fields}}}          per-leg overrides
#   gaits:  {<gait>: {frequency_hz, joints, legs}}                         per-gait overrides (blended on a switch)
# Later layers win field by field: joints < legs < gaits.<g>.joints < gaits.<g>.legs.
# lead_cycles: phase lead of the joint's oscillator over its leg's J1 oscillator (0 for J1 itself).
# Any field but polarity may be a schedule over the command, linear between knots, clamped beyond the ends:
#   gain_deg: {frequency_hz: [1.5, 2.0, 2.5], values: [30, 28, 25]}
#   centre_deg: {frequency_hz: [1.5, 2.5], amplitude: [0.8, 1.2], values: [[60, 62], [64, 66]]}  (row per amplitude)
# Degrees here (paper comparison units); cpg_core works in radians.
name: paper
profile: aibo_ers7                # angles for this robot profile: loading it for another robot is refused
description: Paper eq. (4) mapping, as published; 2.0 Hz (w = 12.6 rad/s); hind J1 mirrored (paper Fig. 11).
frequency_hz: 2.0
joints:
  j1: {centre_deg: -12.1358, gain_deg: 28.2629, lead_cycles: 0.0, polarity: 1}
  j2: {centre_deg: 12.0754, gain_deg: 13.9287, lead_cycles: 0.25, polarity: 1}
  j3: {centre_deg: 57.4698, gain_deg: 33.5249, lead_cycles: 0.25, polarity: 1}
legs:
  RH: {j1: {polarity: -1}}
  LH: {j1: {polarity: -1}}
