# Output mapping tuned for the PyBullet ERS-7 (sim_bridge): the paper's eq. (4) mapping plus the smallest per-gait
# change that makes the simulated robot realise the commanded footfall pattern. Schema: see mapping_paper.yaml.
#
# Why a change is needed. The hind legs are the fore-aft mirror image of the front legs (front elbows point back,
# hind knees forward) and their J1 runs mirrored (polarity -1, paper Fig. 11), so with the paper's mapping a hind
# leg performs the front leg's motion played backwards in time: its foot rises early in the forward swing and
# comes down early, about 0.2 cycle before the gait table says (measured with the paper mapping, 20 s, mu 0.9:
# walk RH/LH lags 0.07/0.57 instead of 0.25/0.75, trot 0.71/0.23 instead of 0/0.5; the trot also wanders off in
# heading). Forward kinematics of the leg geometry shows the hind foot's height over the cycle matches the
# front foot's when the hind knee leads its J1 by about 0.1 cycle (not 0.25) and swings more (centre about 70,
# gain about 55 deg) -- the knee has to undo the J1 contribution that the mirroring reverses.
#
# What changed (only the hind knees, only in walk and trot; J1, J2, the front legs, the frequency 2.0 Hz, pace and
# bound are the paper's). Values from a small grid search around that kinematic estimate
# (scripts/tune_sim_mapping.py, 10 s runs at foot friction 0.6, 0.9 and 1.2, ranked by the worst footfall-lag
# error over the three; the commanded knee swing is faster than the 5.28 rad/s servo limit, so the servo realises
# a smaller, lagging triangle wave -- which is what the search measured):
#   trot: hind j3 lead 0.25 -> 0.05 cycles, centre 57.47 -> 70 deg, gain 33.52 -> 55 deg
#   walk: hind j3 lead 0.25 -> 0.09 cycles, centre 57.47 -> 76 deg, gain 33.52 -> 45 deg
# Re-tuned after the faster sim model (fixed parts merged into their links, collision only on trunk and feet),
# whose slightly different numerics moved the walk: its previous centre 74 deg put LH 0.06 cycle late at mu 0.9
# over 15 s. Centre 76 deg (lead and gain kept) gives worst lag errors 0.045 (15 s) and 0.049 (60 s) over
# mu 0.6 / 0.9 / 1.2, all walking forward; lead 0.11 was as good at 15 s but turned round (yaw +219 deg) in 60 s
# at mu 0.9. The walk's lag margin is thin either way. The trot is unchanged.
name: sim_tuned
profile: aibo_ers7                # angles for this robot profile: loading it for another robot is refused
description: Paper eq. (4) mapping with the hind knees re-phased for walk and trot (PyBullet ERS-7).
frequency_hz: 2.0
joints:
  j1: {centre_deg: -12.1358, gain_deg: 28.2629, lead_cycles: 0.0, polarity: 1}
  j2: {centre_deg: 12.0754, gain_deg: 13.9287, lead_cycles: 0.25, polarity: 1}
  j3: {centre_deg: 57.4698, gain_deg: 33.5249, lead_cycles: 0.25, polarity: 1}
legs:
  RH: {j1: {polarity: -1}}
  LH: {j1: {polarity: -1}}
gaits:
  walk:
    legs:
      RH: {j3: {lead_cycles: 0.09, centre_deg: 76.0, gain_deg: 45.0}}
      LH: {j3: {lead_cycles: 0.09, centre_deg: 76.0, gain_deg: 45.0}}
  trot:
    legs:
      RH: {j3: {lead_cycles: 0.05, centre_deg: 70.0, gain_deg: 55.0}}
      LH: {j3: {lead_cycles: 0.05, centre_deg: 70.0, gain_deg: 55.0}}
