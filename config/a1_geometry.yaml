# Leg geometry of the Unitree A1 for foot-path mappings (cpg_core.kinematics, cpg_core.abduction_chain), as in
# pybullet_data's a1/a1.urdf: joint origins of FR_hip_joint (abduction), FR_upper_joint (thigh) and
# FR_lower_joint (knee), and FR_toe_fixed (the toe sphere's centre). Lengths in metres.
# Frame: x forward, y left, z up, origin at the trunk link's origin. Limits come from the robot profile (a1.yaml).
name: a1
chain: abduction_first          # trunk -abduction (x)-> hip -thigh (y)-> thigh -knee (y)-> calf -fixed-> toe
hip_offset: {x: 0.183, y: 0.047}   # abduction axes at (+-x, +-y, 0)
abduction_offset_m: 0.08505     # abduction axis to thigh axis, outward
thigh: {length: 0.2}            # thigh axis to knee axis, straight down at zero angles
shank: {length: 0.2}            # knee axis to toe centre
joint_sense: {j1: 1, j2: 1, j3: 1}   # the URDF's axes are +x / +y / +y: its angles are the standard ones
knee_points: backward           # knees behind the hip-to-toe line (bent at negative angles)
