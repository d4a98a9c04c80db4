"""Drive an AIBO ERS-7 (or the mock URBI server) with the CPG: cpg_node -> aibo_node -> URBI over TCP.

  ros2 launch aibo_bridge aibo.launch.py host:=192.168.0.7        # a real robot
  ros2 launch aibo_bridge aibo.launch.py mock:=true               # rehearse against mock_urbi_server
Parameters come from share/cpg_core/config/aibo_node.yaml (the workspace's config folder); `host` and `port`
override it.
"""
import os

from ament_index_python.packages import get_package_share_directory
from launch.actions import DeclareLaunchArgument, ExecuteProcess
from launch.conditions import IfCondition
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

from cpg_core.config import load_node_parameters
from cpg_core.profile import load_robot_profile
from launch import LaunchDescription


def generate_launch_description():
    share = get_package_share_directory("aibo_bridge")
    params = os.path.join(get_package_share_directory("cpg_core"), "config", "aibo_node.yaml")
    mock_exe = os.path.join(os.path.dirname(os.path.dirname(share)), "lib", "aibo_bridge", "mock_urbi_server")
    return LaunchDescription([
        DeclareLaunchArgument("host", default_value="127.0.0.1", description="robot address"),
        DeclareLaunchArgument("port", default_value="54000", description="URBI TCP port"),
        DeclareLaunchArgument("mock", default_value="false", description="also start mock_urbi_server"),
        ExecuteProcess(cmd=[mock_exe, "--port", LaunchConfiguration("port")], output="screen",
                       condition=IfCondition(LaunchConfiguration("mock"))),
        Node(package="aibo_bridge", executable="aibo_node", name="aibo_node", output="screen",
             parameters=[params, {"host": LaunchConfiguration("host"), "port": LaunchConfiguration("port")}]),
        # the real robot gets its profile's hardware mapping, not the one tuned on the simulator
        Node(package="cpg_ros", executable="cpg_node", name="cpg_node", output="screen",
             parameters=[{"mapping": load_robot_profile(
                 load_node_parameters("aibo_node.yaml", "aibo_node")["profile"]).hardware_mapping}]),
    ])
