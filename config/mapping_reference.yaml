# Mapping profile 'reference': derived automatically from the reference gait 'parabola_walk' (reference_gait.yaml).
# GENERATED FILE, do not edit by hand. Regenerate with:
#   scripts/in_workspace.sh python -m cpg_tools.reference --out config/mapping_reference.yaml
#
# frequency 2.000 Hz; gains: first_harmonic; J1 oscillators on each leg's J1, reference leg LF
# leg joint    centre     gain    lead  pol         range (deg)  fit err  h2/h1
# LF  j1      -20.533   21.557   0.000    1     -40.58 .. 16.38    6.99%  0.205
# LF  j2        7.885   11.841   0.310    1       0.35 .. 24.83   15.81%  0.452
# LF  j3       69.415   20.555   0.427    1      23.30 .. 91.66   12.12%  0.485
# RF  j1      -20.533   21.557   0.000    1     -40.58 .. 16.38    6.99%  0.205
# RF  j2        7.885   11.841   0.310    1       0.35 .. 24.83   15.81%  0.452
# RF  j3       69.415   20.555   0.427    1      23.30 .. 91.66   12.12%  0.485
# RH  j1      -23.616   20.791   0.000   -1      -43.08 .. 9.10    6.75%  0.196
# RH  j2        8.200   12.331   0.189    1       0.36 .. 25.91   15.83%  0.454
# RH  j3       80.632   18.480   0.078    1     44.33 .. 101.17   12.46%  0.475
# LH  j1      -23.616   20.791   0.000   -1      -43.08 .. 9.10    6.75%  0.196
# LH  j2        8.200   12.331   0.189    1       0.36 .. 25.91   15.83%  0.454
# LH  j3       80.632   18.480   0.078    1     44.33 .. 101.17   12.46%  0.475
# J1 timing error vs the gait table (cycles): LF +0.0000, RF +0.0000, RH +0.1011, LH +0.1011
# vs paper eq. (4), reference leg (derived / paper / difference):
#   j1: centre -20.53 / -12.14 / -8.40; gain 21.56 / 28.26 / -6.71; lead_cycles 0.00 / 0.00 / +0.00; range_min -40.58 / -40.40 / -0.19; range_max 16.38 / 16.13 / +0.26
#   j2: centre 7.89 / 12.08 / -4.19; gain 11.84 / 13.93 / -2.09; lead_cycles 0.31 / 0.25 / +0.06; range_min 0.35 / -1.85 / +2.20; range_max 24.83 / 26.00 / -1.17
#   j3: centre 69.41 / 57.47 / +11.95; gain 20.56 / 33.52 / -12.97; lead_cycles 0.43 / 0.25 / +0.18; range_min 23.30 / 23.94 / -0.64; range_max 91.66 / 90.99 / +0.67
name: reference
profile: aibo_ers7
description: Derived from the reference gait (mean and first Fourier term; leg LF)
frequency_hz: 2.0
joints:
  j1: {centre_deg: -20.5332, gain_deg: 21.5568, lead_cycles: 0.0, polarity: 1}
  j2: {centre_deg: 7.8852, gain_deg: 11.8413, lead_cycles: 0.3104, polarity: 1}
  j3: {centre_deg: 69.4149, gain_deg: 20.5553, lead_cycles: 0.4274, polarity: 1}
legs:
  RH:
    j1: {centre_deg: -23.6156, gain_deg: 20.7913, polarity: -1}
    j2: {centre_deg: 8.1997, gain_deg: 12.3306, lead_cycles: 0.1889}
    j3: {centre_deg: 80.6317, gain_deg: 18.4801, lead_cycles: 0.0778}
  LH:
    j1: {centre_deg: -23.6156, gain_deg: 20.7913, polarity: -1}
    j2: {centre_deg: 8.1997, gain_deg: 12.3306, lead_cycles: 0.1889}
    j3: {centre_deg: 80.6317, gain_deg: 18.4801, lead_cycles: 0.0778}
