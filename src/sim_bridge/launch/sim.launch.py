"""Simulated AIBO: sim_node (PyBullet) and, by default, cpg_node driving it.

    ros2 launch sim_bridge sim.launch.py                          # real time, headless, CPG on
    ros2 launch sim_bridge sim.launch.py gui:=true gait:=trot
    ros2 launch sim_bridge sim.launch.py sim_time:=true real_time_factor:=3.0   # faster than real time
    ros2 launch sim_bridge sim.launch.py with_cpg:=false          # only the simulator (drive joint_targets)
    ros2 launch sim_bridge sim.launch.py profile:=a1 mapping:=a1_feet  # another robot, with its own mapping

Defaults come from the config files, not from here: sim_node's from config/sim_node.yaml, the gait from
config/cpg_node.yaml and the mapping from the simulator's walking default (config/sim_physics.yaml, runner.mapping).
With sim_time:=true the simulator publishes /clock and cpg_node runs with use_sim_time.
"""
from launch.actions import DeclareLaunchArgument
from launch.conditions import IfCondition
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution
from launch_ros.actions import Node
from launch_ros.parameter_descriptions import ParameterValue
from launch_ros.substitutions import FindPackageShare

from cpg_core.config import load_yaml
from launch import LaunchDescription


def generate_launch_description() -> LaunchDescription:
    sim_defaults = load_yaml("sim_node.yaml")["/**"]["ros__parameters"]
    cpg_defaults = load_yaml("cpg_node.yaml")["/**"]["ros__parameters"]
    walking_mapping = load_yaml("sim_physics.yaml")["runner"]["mapping"]

    gui = LaunchConfiguration("gui")
    sim_time = LaunchConfiguration("sim_time")
    real_time_factor = LaunchConfiguration("real_time_factor")
    gait = LaunchConfiguration("gait")
    mapping = LaunchConfiguration("mapping")
    profile = LaunchConfiguration("profile")
    sim_params = PathJoinSubstitution([FindPackageShare("cpg_core"), "config", "sim_node.yaml"])

    return LaunchDescription([
        DeclareLaunchArgument("gui", default_value=str(sim_defaults["gui"]).lower(),
                              description="open the PyBullet window"),
        DeclareLaunchArgument("sim_time", default_value=str(sim_defaults["sim_time"]).lower(),
                              description="simulated time on /clock (cpg_node then uses it)"),
        DeclareLaunchArgument("real_time_factor", default_value=str(sim_defaults["real_time_factor"]),
                              description="sim seconds per wall second with sim_time (0 = as fast as possible)"),
        DeclareLaunchArgument("with_cpg", default_value="true", description="also start cpg_node"),
        DeclareLaunchArgument("profile", default_value=str(sim_defaults["profile"]),
                              description="robot profile of both nodes (config/<name>.yaml: aibo_ers7, a1, "
                                          "mini_cheetah); give its mapping too (mapping:=a1_feet)"),
        DeclareLaunchArgument("gait", default_value=str(cpg_defaults["gait"]), description="cpg_node's gait"),
        DeclareLaunchArgument("mapping", default_value=str(walking_mapping),
                              description="cpg_node's output mapping (config/mapping_<name>.yaml)"),
        Node(package="sim_bridge", executable="sim_node", name="sim_node", output="screen",
             parameters=[sim_params, {
                 "gui": ParameterValue(gui, value_type=bool),
                 "sim_time": ParameterValue(sim_time, value_type=bool),
                 "real_time_factor": ParameterValue(real_time_factor, value_type=float), "profile": profile}]),
        Node(package="cpg_ros", executable="cpg_node", name="cpg_node", output="screen",
             condition=IfCondition(LaunchConfiguration("with_cpg")),
             parameters=[{"use_sim_time": ParameterValue(sim_time, value_type=bool),
                          "gait": gait, "mapping": mapping, "profile": profile}]),
    ])
