"""The CPG and one bridge: the PyBullet simulator or a (real or mock) AIBO over URBI.

    ros2 launch cpg_bringup bringup.launch.py                                   # bridge:=sim
    ros2 launch cpg_bringup bringup.launch.py bridge:=sim sim_time:=true gait:=trot
    ros2 launch cpg_bringup bringup.launch.py bridge:=aibo robot_host:=192.168.0.7
    ros2 launch cpg_bringup bringup.launch.py bridge:=aibo mock:=true           # mock URBI server on 127.0.0.1

cpg_node comes from cpg.launch.py (its params file); sim_node and aibo_node read their own config files
(config/sim_node.yaml, config/aibo_node.yaml). Only what this file connects is set here: the bridge choice, the
robot's address (aibo_node's `host`), cpg_node's mapping (a real robot gets the profile's
`hardware_mapping`, not the simulator's tuned one) and simulated time (sim_node's `sim_time` drives cpg_node's
`use_sim_time`). mock_urbi_server is a plain TCP server, not a ROS node, so it starts as a process.
"""
from launch.actions import DeclareLaunchArgument, ExecuteProcess, IncludeLaunchDescription
from launch.conditions import IfCondition
from launch.launch_description_sources import PythonLaunchDescriptionSource
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution, PythonExpression
from launch_ros.actions import Node
from launch_ros.parameter_descriptions import ParameterValue
from launch_ros.substitutions import FindPackagePrefix, FindPackageShare

from cpg_core.config import load_node_parameters
from cpg_core.profile import load_robot_profile
from launch import LaunchDescription


def generate_launch_description() -> LaunchDescription:
    cpg_defaults = load_node_parameters("cpg_node.yaml", "cpg_node")
    sim_defaults = load_node_parameters("sim_node.yaml", "sim_node")
    aibo_defaults = load_node_parameters("aibo_node.yaml", "aibo_node")
    hardware_mapping = load_robot_profile(aibo_defaults["profile"]).hardware_mapping

    bridge = LaunchConfiguration("bridge")
    mock = LaunchConfiguration("mock")
    sim_time = LaunchConfiguration("sim_time")
    is_sim = PythonExpression(["'", bridge, "' == 'sim'"])
    is_aibo = PythonExpression(["'", bridge, "' == 'aibo'"])
    is_mock = PythonExpression(["'", bridge, "' == 'aibo' and '", mock, "'.lower() == 'true'"])
    mapping = PythonExpression(["'", hardware_mapping, "' if '", bridge, "' == 'aibo' else '",
                                str(cpg_defaults["mapping"]), "'"])
    cpg_uses_sim_time = PythonExpression(["'", bridge, "' == 'sim' and '", sim_time, "'.lower() == 'true'"])

    return LaunchDescription([
        DeclareLaunchArgument("bridge", default_value="sim", choices=["sim", "aibo"],
                              description="sim: PyBullet sim_node; aibo: aibo_node (URBI over TCP)"),
        DeclareLaunchArgument("mock", default_value="false", choices=["true", "false"],
                              description="with bridge:=aibo, also start mock_urbi_server (no robot needed)"),
        DeclareLaunchArgument("robot_host", default_value=str(aibo_defaults["host"]),
                              description="the AIBO's address (aibo_node's host parameter)"),
        DeclareLaunchArgument("sim_time", default_value=str(sim_defaults["sim_time"]).lower(),
                              description="with bridge:=sim: simulated time on /clock, followed by cpg_node"),
        DeclareLaunchArgument("gait", default_value=str(cpg_defaults["gait"]), description="initial gait"),
        DeclareLaunchArgument("namespace", default_value="", description="namespace of every node"),

        IncludeLaunchDescription(
            PythonLaunchDescriptionSource(PathJoinSubstitution([FindPackageShare("cpg_ros"), "launch",
                                                                "cpg.launch.py"])),
            launch_arguments={"gait": LaunchConfiguration("gait"), "namespace": LaunchConfiguration("namespace"),
                              "mapping": mapping,
                              "use_sim_time": cpg_uses_sim_time}.items()),
        Node(package="sim_bridge", executable="sim_node", name="sim_node", output="screen",
             namespace=LaunchConfiguration("namespace"), condition=IfCondition(is_sim),
             parameters=[{"sim_time": ParameterValue(sim_time, value_type=bool)}]),
        Node(package="aibo_bridge", executable="aibo_node", name="aibo_node", output="screen",
             namespace=LaunchConfiguration("namespace"), condition=IfCondition(is_aibo),
             parameters=[{"host": ParameterValue(LaunchConfiguration("robot_host"), value_type=str)}]),
        ExecuteProcess(
            cmd=[PathJoinSubstitution([FindPackagePrefix("aibo_bridge"), "lib", "aibo_bridge", "mock_urbi_server"]),
                 "--host", "127.0.0.1"],
            name="mock_urbi_server", output="screen", condition=IfCondition(is_mock)),
    ])
