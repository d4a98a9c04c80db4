# sim_bridge viz_node (`ros2 run sim_bridge viz_node`, started by `ros2 launch cpg_ros view.launch.py`): what RViz
# needs besides robot_state_publisher. Parameter defaults (the node reads this file; a valid ROS params file).
/**:
  ros__parameters:
    profile: aibo_ers7          # robot profile: its URDF (as the simulator loads it) and its legs' foot links
    publish_tf: true            # /tf odom -> base_link (from odom) and base_link -> the URDF's root link
    marker_scale: 2.5           # foot contact sphere diameter, in foot-ball radii
    contact_rgba: [0.1, 0.8, 0.2, 0.9]   # a foot on the ground
    swing_rgba: [0.6, 0.6, 0.6, 0.4]     # a foot in the air
