"""cpg_node with its params file.

    ros2 launch cpg_ros cpg.launch.py
    ros2 launch cpg_ros cpg.launch.py gait:=trot namespace:=robot1 use_sim_time:=true
    ros2 launch cpg_ros cpg.launch.py params_file:=/path/to/my_cpg_node.yaml
    ros2 launch cpg_ros cpg.launch.py mapping:=paper        # e.g. in front of a real robot

Every default lives in config/cpg_node.yaml (installed as share/cpg_core/config/cpg_node.yaml, with every config
file); the `gait` and
`mapping` arguments' defaults are read from that file, so this launch file adds no defaults of its own.
"""
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution
from launch_ros.actions import Node
from launch_ros.parameter_descriptions import ParameterValue
from launch_ros.substitutions import FindPackageShare

from cpg_core.config import load_node_parameters
from launch import LaunchDescription


def generate_launch_description() -> LaunchDescription:
    defaults = load_node_parameters("cpg_node.yaml", "cpg_node")
    params_file = LaunchConfiguration("params_file")
    return LaunchDescription([
        DeclareLaunchArgument(
            "params_file",
            default_value=PathJoinSubstitution([FindPackageShare("cpg_core"), "config", "cpg_node.yaml"]),
            description="cpg_node's parameters (ROS params-file format)"),
        DeclareLaunchArgument("namespace", default_value="", description="namespace of the node and its topics"),
        DeclareLaunchArgument("gait", default_value=str(defaults["gait"]), description="initial gait"),
        DeclareLaunchArgument("mapping", default_value=str(defaults["mapping"]),
                              description="output mapping config/mapping_<name>.yaml"),
        DeclareLaunchArgument("use_sim_time", default_value="false", description="follow a simulator's /clock"),
        Node(package="cpg_ros", executable="cpg_node", name="cpg_node", output="screen",
             namespace=LaunchConfiguration("namespace"),
             parameters=[params_file, {
                 "gait": LaunchConfiguration("gait"), "mapping": LaunchConfiguration("mapping"),
                 "use_sim_time": ParameterValue(LaunchConfiguration("use_sim_time"), value_type=bool)}]),
    ])
