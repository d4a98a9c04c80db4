"""Look at the robot in RViz (a ROS 2 Jazzy install: robot_state_publisher and rviz2 come from apt, not PyPI).

    ros2 launch cpg_bringup bringup.launch.py bridge:=sim      # terminal 1: the CPG and the simulator
    ros2 launch cpg_bringup view.launch.py                     # terminal 2: RViz
    ros2 launch cpg_bringup view.launch.py rviz:=false         # only the TF and markers (e.g. for a remote RViz)

robot_state_publisher publishes the legs' TF from joint_states with the installed URDF
(share/sim_bridge/urdf/<profile>.urdf, generated from the profile by sim_bridge.urdf_gen); sim_bridge's viz_node
publishes odom -> base_link -> trunk on /tf from odom and the foot contacts as markers; RViz opens
share/cpg_bringup/rviz/aibo_ers7.rviz (robot model, TF, odometry trail, foot contacts, fixed frame odom).
With bridge:=aibo there is no odom or foot_contacts: set RViz's fixed frame to trunk to see the legs move.
"""
from pathlib import Path

from ament_index_python.packages import get_package_share_directory
from launch.actions import DeclareLaunchArgument
from launch.conditions import IfCondition
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution
from launch_ros.actions import Node
from launch_ros.parameter_descriptions import ParameterValue
from launch_ros.substitutions import FindPackageShare

from cpg_core.config import load_node_parameters
from launch import LaunchDescription


def generate_launch_description() -> LaunchDescription:
    profile = load_node_parameters("viz_node.yaml", "viz_node")["profile"]
    urdf = Path(get_package_share_directory("sim_bridge")) / "urdf" / f"{profile}.urdf"
    use_sim_time = ParameterValue(LaunchConfiguration("use_sim_time"), value_type=bool)
    rviz_config = PathJoinSubstitution([FindPackageShare("cpg_bringup"), "rviz", "aibo_ers7.rviz"])

    return LaunchDescription([
        DeclareLaunchArgument("rviz", default_value="true", choices=["true", "false"], description="open RViz"),
        DeclareLaunchArgument("use_sim_time", default_value="false",
                              description="true with bringup's sim_time:=true (the simulator's /clock)"),
        DeclareLaunchArgument("namespace", default_value="", description="namespace of the robot's nodes"),
        Node(package="robot_state_publisher", executable="robot_state_publisher", name="robot_state_publisher",
             namespace=LaunchConfiguration("namespace"), output="screen",
             parameters=[{"robot_description": urdf.read_text(), "use_sim_time": use_sim_time}]),
        Node(package="sim_bridge", executable="viz_node", name="viz_node", output="screen",
             namespace=LaunchConfiguration("namespace"), parameters=[{"use_sim_time": use_sim_time}]),
        Node(package="rviz2", executable="rviz2", name="rviz2", arguments=["-d", rviz_config],
             condition=IfCondition(LaunchConfiguration("rviz")), parameters=[{"use_sim_time": use_sim_time}]),
    ])
