# Trajectory-based reference gait (paper Sec. III.A): the foot locus each leg follows, from which
# cpg_tools.reference derives joint trajectories (inverse kinematics), their Fourier terms (paper Fig. 10) and the
# CPG mapping config/mapping_reference.yaml (regenerate: scripts/in_workspace.sh python -m cpg_tools.reference
# --out config/mapping_reference.yaml).
#
# Locus, per leg pair, in metres relative to the leg's hip (J1/J2 axes), x forward, y outward, z up:
# stance = the straight ground line z = -stance_height from touch-down (neutral_x + step_length/2) back to lift-off
# (neutral_x - step_length/2); swing = the parabola (Lagrange interpolation) through lift-off, the apex
# (neutral_x, lateral + swing_outward, -stance_height + step_height) and touch-down.
# Leg cycle phase 0 = touch-down; the stance lasts duty_factor of the cycle. Geometry: aibo_ers7_geometry.yaml.
#
# Choice of values. The front locus was searched (Nelder-Mead, then rounded) so that the LF joint RANGES match
# the ranges the paper measured on its trajectory-based gait (Sec. III.B: J1 -40.40..16.13, J2 -1.85..26.00,
# J3 23.94..90.99 deg), which is how the paper obtained eq. (4) (centre +- gain). Ranges do not depend on timing;
# the duty factor 0.5 is the one whose joints the CPG's single sinusoid fits best (a sine spends equal time
# going forward and back). The hind legs stand at the same height, feet 30 mm behind the hips. The printout of
# the command above (also in the header of mapping_reference.yaml) compares the result with eq. (4).
name: parabola_walk
gait: walk                 # the gait (config/gaits.yaml) this reference stands for
frequency_hz: 2.0          # paper: w = 12.6 rad/s
duty_factor: 0.5           # stance fraction of the cycle
samples_per_cycle: 512     # IK samples per cycle (uniform in phase; the FFT uses them directly)
front:
  step_length_m: 0.070
  step_height_m: 0.023
  stance_height_m: 0.1175
  neutral_x_m: 0.031
  lateral_m: 0.0055
  swing_outward_m: 0.030
hind:
  step_length_m: 0.070
  step_height_m: 0.023
  stance_height_m: 0.1175
  neutral_x_m: -0.030
  lateral_m: 0.0055
  swing_outward_m: 0.030
