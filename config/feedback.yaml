# Sensory feedback of the CPG controller (cpg_core.feedback): foot load -> oscillator phase, body tilt -> joint
# centres. Every gain 0 (or `enabled: false`) is exactly the open-loop controller. cpg_node reads this file
# (`sensory_feedback_file`) and can switch the feedback and scale its gains at run time; the sans-ROS runner takes
# it with `feedback=`.
#
# Sensor inputs are stamped with the controller's clock when they arrive. An input older than `timeout_s` is
# stale: its term fades out linearly over `fade_s` (and back in over `fade_s` when the input returns), so a lost
# sensor never jumps the targets and never stops the rhythm (the oscillators keep their own frequency).
enabled: true
timeout_s: 0.25                 # s without a new input -> that term is stale and fades out
fade_s: 0.5                     # s for a term to fade fully out (stale, switched off) or back in

phase:
  # Tegotae-style load feedback per leg (Owaki et al. 2013), on the leg's three oscillators (J1, J2, J3 move
  # together, so the leg keeps its own intra-leg shape):
  #     dtheta_leg/dt = (network) - sigma * L_leg * cos(theta_J1 - psi_leg)
  # L_leg = the leg's share of the weight (its normal force / the sum over the feet; with paw switches 1/k for
  # each of the k pressed feet), psi_leg = the J1 phase at which the open-loop gait lifts that foot
  # (liftoff_phase_cycles). A leg still loaded around its lift-off (|phase - psi| < 1/4 cycle) is slowed, so it
  # keeps supporting; a foot loaded in the second half of its swing (touched down early) is advanced into stance.
  sigma_rad_s: 3.0              # gain sigma, rad/s (the oscillators run at 2 pi f, 12.6 rad/s at 2 Hz); 12
                                # breaks the trot's pattern (diagonal lags 0.39/0.65 instead of 0/0.5); or a
                                # table {<gait>: gain, ..., default: gain} (see sim_feet below)
  max_rate_fraction: 0.5        # |feedback phase rate| <= this x the oscillator frequency: no phase ever stops
  # J1 oscillator phase at lift-off per gait and leg end, cycles in [0, 1): measured open loop with the shipped
  # mapping (sim_gaits) at 2 Hz on flat ground, 20 s, by `python -m sim_bridge.feedback_calibration`
  # (circular mean over all lift-offs after a 3 s warm-up). Gaits not listed use `default`.
  liftoff_phase_cycles:
    walk: {front: 0.71, hind: 0.79}      # resultant length 0.83 / 0.94
    trot: {front: 0.85, hind: 0.86}      # 0.86 / 0.75
    default: {front: 0.78, hind: 0.82}   # pace and bound not measured: between walk and trot

posture:
  # Vestibular reflex (Kimura's Tekken): trunk roll and pitch (rad, from the imu orientation or, without one,
  # from the accelerometer's gravity direction) and their rates (rad/s, from angular_velocity when provided) shift
  # the joint centres. Per joint role, rad of centre per rad of tilt (per rad/s of rate):
  #     dcentre = side_sign * (roll_gain * roll + roll_rate_gain * roll_rate)
  #             + fore_sign * (pitch_gain * pitch + pitch_rate_gain * pitch_rate)
  # side_sign +1 on left legs, -1 on right; fore_sign +1 on front legs, -1 on hind (cpg_core.profile).
  # Positive roll = left side up (REP 103): positive j3 gains bend the left knees and straighten the right ones.
  # The shipped gains: knees only (pushed over to the left, roll < 0: the left knees straighten, the right ones
  # bend), beyond a dead band that leaves the gait's own sway alone (the walk rolls +-0.2 rad every stride).
  # Chosen in a short study of lateral pushes (2 Hz, sim_gaits, 4-5 push phases per value): j3 2 / 0.2 and
  # 3 / 0.3 raised the largest push the walk survived, j2 (abduction) alone did not, j3 -1 (the other sign)
  # made it worse; without the dead band the reflex fought every stride (flat trot 0.04 m/s instead of 0.19).
  roll_gain: {j1: 0.0, j2: 0.0, j3: 3.0}
  roll_rate_gain: {j1: 0.0, j2: 0.0, j3: 0.3}
  pitch_gain: {j1: 0.0, j2: 0.0, j3: 0.0}
  pitch_rate_gain: {j1: 0.0, j2: 0.0, j3: 0.0}
  tilt_deadband_rad: 0.2        # |roll|, |pitch| up to this are no error (each input less this, sign kept)
  rate_deadband_rad_s: 1.5      # the same for the rates, rad/s
  max_correction_rad: 0.25      # |dcentre| of any joint at most this
  rate_limit_rad_s: 5.0         # the correction moves at most this fast (servo-friendly)

mappings:
  # A mapping profile's own values of any phase or posture key, where its gait differs (the rest as above).
  sim_feet:
    phase:
      # The load gain on the foot path, per gait (a number: every gait; a table: `default` and the gaits with
      # their own, switched with the gait as the lift-off phases are). Measured with bench_feedback.py on rough
      # ground, 5 seeds x 60 s (2026-12-24 23:23-23:43 UTC): the trot's worst lag on +-2 cm was 0.40 cycle at
      # sigma 3, 0.22 at 2, 0.042 at 1 and 0.037 at 0 (open loop 0.040), so the trot gets 1; the walk fell in
      # 3-4 of 5 runs on +-2 cm at every sigma 0-3 (open loop 4 of 5) and keeps 2 (at 0 it fell on the +10 and
      # -5 deg slopes; 3 of 3 x 20 s runs at 3 had put one +-2 cm walk down).
      sigma_rad_s: {trot: 1.0, default: 2.0}
      # Lift-off phases measured as above on the foot path (`python -m sim_bridge.feedback_calibration --gaits walk
      # trot pace bound --mapping sim_feet`, 2026-12-24, resultant length in the comments): a foot lifts where its
      # locus leaves the stance line.
      liftoff_phase_cycles:
        walk: {front: 0.645, hind: 0.270}    # 1.00 / 1.00 (the hind feet carry only about a quarter cycle)
        trot: {front: 0.600, hind: 0.598}    # 1.00 / 1.00
        pace: {front: 0.035, hind: 0.453}    # 0.97 / 0.51
        bound: {front: 0.738, hind: 0.877}   # 1.00 / 0.59
        default: {front: 0.600, hind: 0.598}
