# Geometry and mass of the Sony AIBO ERS-7 for the simulation model (sim_bridge.urdf_gen -> urdf/aibo_ers7.urdf).
#
# Frame: x forward, y left, z up; origin at the trunk centre, level with the J1 axes. Lengths in metres, masses in kg.
# Sources (see /work/shared/reference/aibo_ers7.md): Tekkotsu ERS-7 kinematics (leg geometry), Webots mass estimates.
# Joint names, order, limits and speed limits are NOT here: they come from the robot profile (aibo_ers7.yaml).
#
# Leg chain: trunk -J1 (rotator, body y)-> shoulder -J2 (abductor, body x)-> thigh -J3 (knee, y)-> shank -fixed-> foot.
# Front and hind legs are mirror images in x: the front elbow points backward, the hind knee forward, so a positive
# knee angle moves a front foot forward and a hind foot backward, and a positive J1 swings a front leg forward and a
# hind leg backward (the profile's sign convention).
name: aibo_ers7
hip_offset: {x: 0.065, y: 0.0625}        # J1/J2 axes at (+-x, +-y, 0)
thigh:                                    # J2 axis to knee axis
  length: 0.0695                          # straight down
  fore_aft: 0.009                         # forward on front legs, rearward on hind legs
  outward: 0.0047
  radius: 0.012                           # rod (inertia and visual; no collision shape)
  mass: 0.073
shank:                                    # knee axis to foot-ball centre, at knee angle 0
  front: {length: 0.0654, angle_deg: -4.41}    # angle in the knee's positive (bending) sense
  hind: {length: 0.0676, angle_deg: -11.54}
  radius: 0.009                           # rod (inertia and visual; no collision shape)
  mass: 0.068
foot: {radius: 0.0117, mass: 0.005}       # ball foot (the paw switch sits in it): part of the shank link, collides
shoulder: {radius: 0.02, mass: 0.05}      # J1-J2 housing (mass only, no collision)
trunk:
  mass: 0.613
  size: [0.19, 0.105, 0.08]               # box, x y z
  centre: [0.0, 0.0, 0.012]               # the AIBO body sits slightly above its shoulder axes
fixed_parts:                              # rigid masses merged into the trunk link (head not actuated), visual only
  neck: {mass: 0.025, xyz: [0.0675, 0.0, 0.0195], shape: sphere, size: 0.015}
  head: {mass: 0.19, xyz: [0.105, 0.0, 0.09], shape: box, size: [0.09, 0.08, 0.07]}
  tail: {mass: 0.015, xyz: [-0.115, 0.0, 0.045], shape: sphere, size: 0.012}
