# Oscillator network parameters (paper eqs. 1-3). One source of truth for the defaults of cpg_core.
#
# eq. (1)  dtheta_i/dt = w_i + sum_j lambda_ij sin(theta_j - theta_i - dphi_ij)
# eq. (2)  d2r_i/dt2   = mu_i^2 (R_i - r_i) - damping * mu_i * dr_i/dt      (paper damping 1.5; 2.0 = critical)
# eq. (3)  x_i         = r_i (1 + sin theta_i)
# The frequency w comes from the mapping profile (paper: 2.0 Hz = 12.6 rad/s) or the frequency command; the
# phase pattern (dphi) from the gait table and the mapping's intra-leg leads (lead_cycles).

integration:
  method: rk4             # rk4 | midpoint | euler (Butcher tableaux in cpg_core.integrators)
  max_step_s: 0.01        # LocomotionController.step(dt) sub-steps so that no step exceeds this
  max_dt_s: 1.0           # larger dt passed to step() is rejected as a bad input

# The paper's body network (Sec. II, Figs. 3-6): four body oscillators, all-to-all. Used by the figures and tests.
body_network:
  omega: 10.0             # rad/s
  amplitude: 2.0          # R
  coupling: 4.0           # lambda, every ordered pair
  mu: 10.0                # 1/s; r settles within 1 % after about 6.6/mu
  damping: 1.5

# The 12-oscillator AIBO network (Sec. III.B, Fig. 9): J1 oscillators carry the gait (all-to-all), each chained
# to J2 and J3 of its leg (J1 - J2 - J3).
aibo_network:
  amplitude_ref: 2.0      # R_ref: nominal amplitude; amplitude command a sets R = a * R_ref
  mu: 10.0                # 1/s
  damping: 1.5
  body_coupling: 4.0      # lambda between J1 oscillators
  leg_coupling: 8.0       # lambda along each leg's chain
  leg_coupling_direction: two_way   # two_way (paper) | one_way (J1 drives J2 drives J3)

# Gait switches move the target phase pattern from the current one to the new gait (see cpg_core.transitions).
transition:
  duration_s: 0.3         # the set point's travel time (the switch completes when it arrives)
  profile: smoothstep     # linear | smoothstep | cosine
  tolerance_rad: 0.05     # complete when the worst pairwise J1 phase error is below this
  tie_tolerance_rad: 0.1  # half-cycle moves within this of pi all go forward (symmetry breaking)
  feed_forward: true      # offset each frequency by its set point's rate, so the network tracks it exactly

# Online commands. The ranges are the one source of the allowed commands: LocomotionController's defaults, and
# cpg_node's read-only frequency_range_hz / amplitude_range parameters unless given in its params file or by -p.
commands:
  frequency_rate_hz_per_s: 4.0   # the oscillator frequency slews to a new command at this rate
  amplitude_rate_per_s: 2.0      # the amplitude that mapping schedules see slews at this rate (1/s)
  frequency_range_hz: [0.1, 5.0]   # allowed gait cycle frequency commands, Hz, inclusive
  amplitude_range: [0.1, 1.5]      # allowed amplitude commands, inclusive; zero is not an amplitude: stop instead
