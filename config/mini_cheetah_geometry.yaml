# Leg geometry of the MIT Mini Cheetah for foot-path mappings (cpg_core.kinematics, cpg_core.abduction_chain), as
# in pybullet_data's mini_cheetah/mini_cheetah.urdf: joint origins of torso_to_abduct_fr_j (abduction),
# abduct_fr_to_thigh_fr_j (thigh) and thigh_fr_to_knee_fr_j (knee), and toe_fr_joint (the toe sphere's centre).
# Lengths in metres. Frame: x forward, y left, z up, origin at the trunk link's origin. Limits: mini_cheetah.yaml.
name: mini_cheetah
chain: abduction_first          # trunk -abduction (x)-> abduct -thigh (-y)-> thigh -knee (-y)-> shank -fixed-> toe
hip_offset: {x: 0.19, y: 0.049}    # abduction axes at (+-x, +-y, 0)
abduction_offset_m: 0.062       # abduction axis to thigh axis, outward
thigh: {length: 0.209}          # thigh axis to knee axis, straight down at zero angles
shank: {length: 0.18}           # knee axis to toe centre
joint_sense: {j1: -1, j2: 1, j3: -1}   # thigh and knee turn about -y: positive swings forward, bends at +
knee_points: backward           # knees behind the hip-to-toe line
