# Robot profile: MIT Mini Cheetah (about 9 kg, thigh 0.209 m, shank 0.18 m), simulated from pybullet_data's
# mini_cheetah/mini_cheetah.urdf.
#
# Joint names and order exactly as in that URDF (legs fr, fl, hr, hl; per leg abduction, hip, knee). The stack's
# leg names (LF, RF, RH, LH: the gait table's) map onto the URDF's legs through `leg` and `leg_layout`.
# Roles: j1 = the thigh's fore-aft swing (`abduct_*_to_thigh_*_j`, axis -y), j2 = abduction
# (`torso_to_abduct_*_j`, axis +x), j3 = the knee (`thigh_*_to_knee_*_j`, axis -y).
#
# Angles are the URDF's own (what joint_states and joint_targets carry, REP 103): positive hip swings the leg
# FORWARD on every leg (rotation about -y), the knee is bent at positive angles and all four knees point backward.
# Positive abduction moves a LEFT foot outward and a RIGHT foot inward. The mapping (config/mapping_mini_cheetah.yaml)
# is written in these angles.
#
# The URDF's joints are `continuous` (no limits): lower/upper here are chosen for the simulator (abduction
# +-0.8 rad, hip +-1.6 rad, knee 0.3..2.6 rad: the knee never straightens through or folds onto the thigh).
# max_effort / max_velocity: Katz, Di Carlo and Kim, "Mini Cheetah: a platform for pushing the limits of dynamic
# quadruped control" (ICRA 2019): 17 N m peak torque and 40 rad/s at the actuator output; the knee has a further
# 1.55:1 reduction, so 26.35 N m and 25.8 rad/s there.
name: mini_cheetah
legs: [LF, RF, RH, LH]
# No hardware bridge drives a Mini Cheetah here: this is the simulator's mapping.
hardware_mapping: mini_cheetah
# Link lengths and offsets of the legs, as in the URDF (cpg_core.kinematics): what a foot-path mapping
# solves its inverse kinematics with.
leg_geometry: mini_cheetah_geometry.yaml
leg_layout:
  LF: {end: front, side: left}
  RF: {end: front, side: right}
  RH: {end: hind, side: right}
  LH: {end: hind, side: left}
joints:
  - {name: torso_to_abduct_fr_j, leg: RF, role: j2, lower: -0.8, upper: 0.8, max_velocity: 40.0, max_effort: 17.0}
  - {name: abduct_fr_to_thigh_fr_j, leg: RF, role: j1, lower: -1.6, upper: 1.6, max_velocity: 40.0, max_effort: 17.0}
  - {name: thigh_fr_to_knee_fr_j, leg: RF, role: j3, lower: 0.3, upper: 2.6, max_velocity: 25.8, max_effort: 26.35}
  - {name: torso_to_abduct_fl_j, leg: LF, role: j2, lower: -0.8, upper: 0.8, max_velocity: 40.0, max_effort: 17.0}
  - {name: abduct_fl_to_thigh_fl_j, leg: LF, role: j1, lower: -1.6, upper: 1.6, max_velocity: 40.0, max_effort: 17.0}
  - {name: thigh_fl_to_knee_fl_j, leg: LF, role: j3, lower: 0.3, upper: 2.6, max_velocity: 25.8, max_effort: 26.35}
  - {name: torso_to_abduct_hr_j, leg: RH, role: j2, lower: -0.8, upper: 0.8, max_velocity: 40.0, max_effort: 17.0}
  - {name: abduct_hr_to_thigh_hr_j, leg: RH, role: j1, lower: -1.6, upper: 1.6, max_velocity: 40.0, max_effort: 17.0}
  - {name: thigh_hr_to_knee_hr_j, leg: RH, role: j3, lower: 0.3, upper: 2.6, max_velocity: 25.8, max_effort: 26.35}
  - {name: torso_to_abduct_hl_j, leg: LH, role: j2, lower: -0.8, upper: 0.8, max_velocity: 40.0, max_effort: 17.0}
  - {name: abduct_hl_to_thigh_hl_j, leg: LH, role: j1, lower: -1.6, upper: 1.6, max_velocity: 40.0, max_effort: 17.0}
  - {name: thigh_hl_to_knee_hl_j, leg: LH, role: j3, lower: 0.3, upper: 2.6, max_velocity: 25.8, max_effort: 26.35}

simulation:
  urdf: {pybullet_data: mini_cheetah/mini_cheetah.urdf}
  foot_links: {LF: toe_fl, RF: toe_fr, RH: toe_hr, LH: toe_hl}
  leg_length_m: 0.389       # hip to toe (thigh 0.209 + shank 0.18 m): Froude number v^2 / (g * leg_length_m)
  physics:
    servo:
      # A softer velocity loop than the ERS-7's 60/s: with 17-34 N m behind it a 60/s loop makes the stiff legs
      # bounce the 9-12 kg trunk off the floor at every touchdown (duty factors 0.2-0.3 in a 2 Hz trot, falls).
      bandwidth_per_s: 15.0
    reset:
      # Thigh 45 deg back, knee bent 90 deg: toes under the hips, trunk at about 0.27 m.
      stand_pose_deg:
        front: {j1: -45.0, j2: 0.0, j3: 90.0}
        hind: {j1: -45.0, j2: 0.0, j3: 90.0}
    runner:
      mapping: mini_cheetah
