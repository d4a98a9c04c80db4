# Gait table: the phase lag of each leg's cycle behind LF, as a fraction of the cycle.
#
# Legs use the paper's numbering: 1 = LF, 2 = RF, 3 = RH, 4 = LH (so its walking order "1-3-2-4" is the
# lateral-sequence walk LF, RH, RF, LH). The phase-difference matrix of paper eq. (1) is derived from the lags:
# dphi_ij = 2*pi*(lag_i - lag_j), so that at lock theta_i = theta_LF - 2*pi*lag_i.
#
# Adding a gait is an edit here: a name, four lags in [0, 1), optionally a duty factor for documentation and
# gait-quality checks.
gaits:
  walk:
    description: lateral-sequence walk, footfall order LF, RH, RF, LH
    lags: {LF: 0.0, RF: 0.5, RH: 0.25, LH: 0.75}
    duty_factor: 0.75
  trot:
    description: diagonal pairs (LF+RH, RF+LH) in phase
    lags: {LF: 0.0, RF: 0.5, RH: 0.0, LH: 0.5}
    duty_factor: 0.5
  pace:
    description: lateral pairs (LF+LH, RF+RH) in phase
    lags: {LF: 0.0, RF: 0.5, RH: 0.5, LH: 0.0}
    duty_factor: 0.5
  bound:
    description: front pair and hind pair in phase, half a cycle apart
    lags: {LF: 0.0, RF: 0.0, RH: 0.5, LH: 0.5}
    duty_factor: 0.4
