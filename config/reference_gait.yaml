# Trajectory-based reference gait (paper Sec. III.A): the foot locus each leg follows, from which
# cpg_core.reference derives joint trajectories (inverse kinematics), their Fourier terms (paper Fig. 10) and the
# CPG mapping config/mapping_reference.yaml (regenerate: scripts/in_workspace.sh python -m cpg_core.reference
# --out config/mapping_reference.yaml).
#
# Locus, per leg pair, in metres relative to the leg's hip (J1/J2 axes), x forward, y outward, z up:
# stance = the straight ground line z = -stance_height from touch-down (neutral_x + step_length/2) back to lift-off
# (neutral_x - step_length/2); swing = the parabola (Lagrange interpolation) through lift-off, the apex
# (neutral_x, lateral + swing_outward, -stance_height + step_height) and touch-down.
# Leg cycle phase 0 = touch-down; the stance lasts duty_factor of the cycle. Geometry: aibo_ers7_geometry.yaml.
#
# Choice of values: step length, height and duty factor were fixed to a plausible walk (60 mm stride, 35 mm
# lift, 60 % stance), then stance height, neutral_x, lateral and swing_outward of the front legs were searched
# (Nelder-Mead, rounded) to bring the derived LF centres and first-harmonic gains near the paper's eq. (4). The
# hind legs stand at the same height with their feet 40 mm behind the hips. How close it lands is printed by the
# command above (and recorded in the header of mapping_reference.yaml). On this geometry a flat-stance locus
# cannot give the paper's J1 gain (28.3 deg) and knee range together: the bigger the stride, the straighter the
# knee at the stroke ends; loci that came closer to eq. (4) were high-stepping shuffles (30 mm stride, 55 mm lift)
# whose J1 follows the swing rather than the stride.
name: parabola_walk
gait: walk                 # the gait (config/gaits.yaml) this reference stands for
frequency_hz: 2.0          # paper: w = 12.6 rad/s
duty_factor: 0.6           # stance fraction of the cycle
samples_per_cycle: 512     # IK samples per cycle (uniform in phase; the FFT uses them directly)
front:
  step_length_m: 0.060
  step_height_m: 0.035
  stance_height_m: 0.116
  neutral_x_m: 0.035
  lateral_m: 0.021
  swing_outward_m: 0.017
hind:
  step_length_m: 0.060
  step_height_m: 0.035
  stance_height_m: 0.116
  neutral_x_m: -0.040
  lateral_m: 0.021
  swing_outward_m: 0.017
