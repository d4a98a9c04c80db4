# Mapping profile 'reference': derived automatically from the reference gait 'parabola_walk' (reference_gait.yaml).
# GENERATED FILE, do not edit by hand. Regenerate with:
#   scripts/in_workspace.sh python -m cpg_core.reference --out config/mapping_reference.yaml
#
# frequency 2.000 Hz; J1 oscillators on each leg's J1, reference leg LF
# leg joint    centre     gain    lead  pol         range (deg)  fit err  h2/h1
# LF  j1      -18.917   20.387   0.000    1     -41.23 .. 15.18   10.00%  0.356
# LF  j2       14.718   10.344   0.344    1       7.19 .. 34.38   19.08%  0.654
# LF  j3       69.818   23.581   0.423    1     25.33 .. 102.96   14.91%  0.627
# RF  j1      -18.917   20.387   0.000    1     -41.23 .. 15.18   10.00%  0.356
# RF  j2       14.718   10.344   0.344    1       7.19 .. 34.38   19.08%  0.654
# RF  j3       69.818   23.581   0.423    1     25.33 .. 102.96   14.91%  0.627
# RH  j1      -17.298   20.741   0.000   -1     -39.53 .. 17.98    9.69%  0.343
# RH  j2       14.695   10.354   0.157    1       7.03 .. 34.35   18.91%  0.650
# RH  j3       77.400   23.937   0.072    1     30.30 .. 109.93   14.40%  0.607
# LH  j1      -17.298   20.741   0.000   -1     -39.53 .. 17.98    9.69%  0.343
# LH  j2       14.695   10.354   0.157    1       7.03 .. 34.35   18.91%  0.650
# LH  j3       77.400   23.937   0.072    1     30.30 .. 109.93   14.40%  0.607
# J1 timing error vs the gait table (cycles): LF +0.0000, RF +0.0000, RH +0.1306, LH +0.1306
# vs paper eq. (4), reference leg (derived / paper / difference):
#   j1: centre_deg -18.917 / -12.136 / -6.781; gain_deg 20.387 / 28.263 / -7.876; lead_cycles 0.000 / 0.000 / +0.000
#   j2: centre_deg 14.718 / 12.075 / +2.642; gain_deg 10.344 / 13.929 / -3.585; lead_cycles 0.344 / 0.250 / +0.094
#   j3: centre_deg 69.818 / 57.470 / +12.349; gain_deg 23.581 / 33.525 / -9.944; lead_cycles 0.423 / 0.250 / +0.173
name: reference
description: Derived from the reference gait's first Fourier terms (leg LF)
frequency_hz: 2.0
joints:
  j1: {centre_deg: -18.9169, gain_deg: 20.3867, lead_cycles: 0.0, polarity: 1}
  j2: {centre_deg: 14.7176, gain_deg: 10.3441, lead_cycles: 0.344, polarity: 1}
  j3: {centre_deg: 69.8184, gain_deg: 23.5812, lead_cycles: 0.4227, polarity: 1}
legs:
  RH:
    j1: {centre_deg: -17.2979, gain_deg: 20.7409, polarity: -1}
    j2: {centre_deg: 14.6948, gain_deg: 10.3544, lead_cycles: 0.1572}
    j3: {centre_deg: 77.4004, gain_deg: 23.9365, lead_cycles: 0.0719}
  LH:
    j1: {centre_deg: -17.2979, gain_deg: 20.7409, polarity: -1}
    j2: {centre_deg: 14.6948, gain_deg: 10.3544, lead_cycles: 0.1572}
    j3: {centre_deg: 77.4004, gain_deg: 23.9365, lead_cycles: 0.0719}
