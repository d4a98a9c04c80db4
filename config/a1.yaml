# Robot profile: Unitree A1 (about 12 kg, thigh and calf 0.2 m each), simulated from pybullet_data's a1/a1.urdf.
#
# Joint names and order exactly as in that URDF (legs FR, FL, RR, RL; per leg hip, upper, lower). The stack's
# leg names (LF, RF, RH, LH: the gait table's) map onto the URDF's legs through `leg` and `leg_layout`.
# Roles: j1 = the thigh's fore-aft swing (`*_upper_joint`, axis +y), j2 = hip abduction (`*_hip_joint`, axis +x),
# j3 = the knee (`*_lower_joint`, axis +y).
#
# Angles are the URDF's own (what joint_states and joint_targets carry, REP 103), NOT the ERS-7's convention:
# positive upper swings the leg BACKWARD on every leg (rotation about +y), the knee is bent at negative angles
# (-0.92 .. -2.70 rad) and all four knees point backward. Positive hip abduction moves a LEFT foot outward and a
# RIGHT foot inward. The mapping (config/mapping_a1.yaml) is written in these angles; nothing in code flips them.
#
# lower/upper: the URDF's limits. max_velocity and max_effort: Unitree's published figures for the A1's joint
# motor (peak torque 33.5 N m, top joint speed 21 rad/s), lower than the URDF's (55 N m / 28.6 rad/s on thigh and
# calf, 20 N m / 52.4 rad/s on the hip), which are not the maker's.
name: a1
legs: [LF, RF, RH, LH]
# No hardware bridge drives an A1 here: this is the simulator's mapping.
hardware_mapping: a1_feet
# Link lengths and offsets of the legs, as in the URDF (cpg_core.kinematics): what a foot-path mapping
# solves its inverse kinematics with.
leg_geometry: a1_geometry.yaml
leg_layout:
  LF: {end: front, side: left}
  RF: {end: front, side: right}
  RH: {end: hind, side: right}
  LH: {end: hind, side: left}
joints:
  - {name: FR_hip_joint, leg: RF, role: j2, lower: -0.802851, upper: 0.802851, max_velocity: 21.0, max_effort: 33.5}
  - {name: FR_upper_joint, leg: RF, role: j1, lower: -1.047198, upper: 4.188790, max_velocity: 21.0, max_effort: 33.5}
  - {name: FR_lower_joint, leg: RF, role: j3, lower: -2.696534, upper: -0.916298, max_velocity: 21.0, max_effort: 33.5}
  - {name: FL_hip_joint, leg: LF, role: j2, lower: -0.802851, upper: 0.802851, max_velocity: 21.0, max_effort: 33.5}
  - {name: FL_upper_joint, leg: LF, role: j1, lower: -1.047198, upper: 4.188790, max_velocity: 21.0, max_effort: 33.5}
  - {name: FL_lower_joint, leg: LF, role: j3, lower: -2.696534, upper: -0.916298, max_velocity: 21.0, max_effort: 33.5}
  - {name: RR_hip_joint, leg: RH, role: j2, lower: -0.802851, upper: 0.802851, max_velocity: 21.0, max_effort: 33.5}
  - {name: RR_upper_joint, leg: RH, role: j1, lower: -1.047198, upper: 4.188790, max_velocity: 21.0, max_effort: 33.5}
  - {name: RR_lower_joint, leg: RH, role: j3, lower: -2.696534, upper: -0.916298, max_velocity: 21.0, max_effort: 33.5}
  - {name: RL_hip_joint, leg: LH, role: j2, lower: -0.802851, upper: 0.802851, max_velocity: 21.0, max_effort: 33.5}
  - {name: RL_upper_joint, leg: LH, role: j1, lower: -1.047198, upper: 4.188790, max_velocity: 21.0, max_effort: 33.5}
  - {name: RL_lower_joint, leg: LH, role: j3, lower: -2.696534, upper: -0.916298, max_velocity: 21.0, max_effort: 33.5}

# The simulator's model (sim_bridge.robot_model): the URDF shipped with PyBullet, the toe spheres as feet, and the
# keys of config/sim_physics.yaml that differ for this robot.
simulation:
  urdf: {pybullet_data: a1/a1.urdf}
  foot_links: {LF: FL_toe, RF: FR_toe, RH: RR_toe, LH: RL_toe}
  leg_length_m: 0.4       # hip to toe (thigh 0.2 + calf 0.2 m): Froude number v^2 / (g * leg_length_m)
  physics:
    servo:
      # A softer velocity loop than the ERS-7's 60/s: with 17-34 N m behind it a 60/s loop makes the stiff legs
      # bounce the 9-12 kg trunk off the floor at every touchdown (duty factors 0.2-0.3 in a 2 Hz trot, falls).
      bandwidth_per_s: 15.0
    reset:
      # Thigh 45 deg back, knee bent 90 deg: toes under the hips, trunk at about 0.28 m.
      stand_pose_deg:
        front: {j1: 45.0, j2: 0.0, j3: -90.0}
        hind: {j1: 45.0, j2: 0.0, j3: -90.0}
    runner:
      mapping: a1_feet   # the foot path (config/mapping_a1_feet.yaml); `a1` is the joint-space one
