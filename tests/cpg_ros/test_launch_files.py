"""The launch files (launch/launch_ros are not installable here): installed, byte-compile, and wire the right names.

Checked statically with ast: the declared arguments, the nodes' packages and executables (which must exist
where `ros2 run` finds them), that `robot_host` reaches aibo_node's `host` parameter and that each bridge is
started only under its condition.
"""
from __future__ import annotations

import ast
import py_compile
from pathlib import Path

import pytest
import yaml
from ament_index_python.packages import get_package_share_directory

from support.processes import executable_path

# each launch file and the package that installs it (system bring-up has its own package, as CHAMP's)
PACKAGE_OF = {"cpg.launch.py": "cpg_ros", "bringup.launch.py": "cpg_bringup", "view.launch.py": "cpg_bringup"}
NAMES = tuple(PACKAGE_OF)
SRC_ROOT = Path(__file__).resolve().parents[2] / "src"


def _source(name: str) -> Path:
    return SRC_ROOT / PACKAGE_OF[name] / "launch" / name


def _calls(tree: ast.AST, func: str) -> list[ast.Call]:
    return [n for n in ast.walk(tree) if isinstance(n, ast.Call) and
            (getattr(n.func, "id", None) == func or getattr(n.func, "attr", None) == func)]


def _kw(call: ast.Call, name: str):
    return next((k.value for k in call.keywords if k.arg == name), None)


def _const(node) -> object:
    return node.value if isinstance(node, ast.Constant) else None


def _tree(name: str) -> ast.AST:
    return ast.parse(_source(name).read_text(), filename=name)


@pytest.mark.parametrize("name", NAMES)
def test_launch_file_is_installed_and_compiles(name, tmp_path):
    installed = Path(get_package_share_directory(PACKAGE_OF[name])) / "launch" / name
    assert installed.read_text() == _source(name).read_text()
    py_compile.compile(str(installed), cfile=str(tmp_path / "x.pyc"), doraise=True)
    tree = _tree(name)
    assert any(isinstance(n, ast.FunctionDef) and n.name == "generate_launch_description" for n in tree.body)


def _arguments(tree) -> set:
    return {_const(c.args[0]) for c in _calls(tree, "DeclareLaunchArgument")}


def _nodes(tree) -> dict:
    return {(_const(_kw(c, "package")), _const(_kw(c, "executable"))): c for c in _calls(tree, "Node")}


def test_cpg_launch_starts_cpg_node_with_its_params_file():
    tree = _tree("cpg.launch.py")
    assert {"params_file", "namespace", "gait", "use_sim_time"} <= _arguments(tree)
    nodes = _nodes(tree)
    assert set(nodes) == {("cpg_ros", "cpg_node")}
    executable_path("cpg_ros", "cpg_node")
    src = ast.unparse(tree)
    assert 'FindPackageShare("cpg_core"), "config", "cpg_node.yaml"' in src.replace("'", '"')
    assert (Path(get_package_share_directory("cpg_core")) / "config" / "cpg_node.yaml").is_file()


def test_bringup_launch_wires_the_bridges():
    tree = _tree("bringup.launch.py")
    assert {"bridge", "mock", "robot_host", "sim_time", "gait"} <= _arguments(tree)
    bridge_arg = next(c for c in _calls(tree, "DeclareLaunchArgument") if _const(c.args[0]) == "bridge")
    assert [_const(e) for e in _kw(bridge_arg, "choices").elts] == ["sim", "aibo"]
    nodes = _nodes(tree)
    assert set(nodes) == {("sim_bridge", "sim_node"), ("aibo_bridge", "aibo_node")}
    for pkg, exe in list(nodes) + [("aibo_bridge", "mock_urbi_server")]:
        executable_path(pkg, exe)          # what `ros2 run pkg exe` would find
    # robot_host reaches aibo_node's host parameter.
    aibo_params = ast.unparse(_kw(nodes[("aibo_bridge", "aibo_node")], "parameters"))
    assert "'host'" in aibo_params and "LaunchConfiguration('robot_host')" in aibo_params
    # Each bridge only under its condition; the mock server only with bridge:=aibo and mock:=true.
    conds = {k: ast.unparse(_kw(c, "condition")) for k, c in nodes.items()}
    assert conds[("sim_bridge", "sim_node")] == "IfCondition(is_sim)"
    assert conds[("aibo_bridge", "aibo_node")] == "IfCondition(is_aibo)"
    mock = next(c for c in _calls(tree, "ExecuteProcess"))
    assert "mock_urbi_server" in ast.unparse(_kw(mock, "cmd"))
    assert ast.unparse(_kw(mock, "condition")) == "IfCondition(is_mock)"
    src = ast.unparse(tree)
    assert "is_mock = PythonExpression([\"'\", bridge, \"' == 'aibo' and '\", mock, \"'.lower() == 'true'\"])" \
        in src
    # cpg_node comes from cpg.launch.py.
    include = ast.unparse(_calls(tree, "IncludeLaunchDescription")[0])
    assert "cpg.launch.py" in include


def test_view_launch_starts_robot_state_publisher_with_the_profiles_urdf_and_rviz_with_its_config():
    tree = _tree("view.launch.py")
    assert {"rviz", "use_sim_time", "namespace"} <= _arguments(tree)
    nodes = _nodes(tree)
    assert set(nodes) == {("robot_state_publisher", "robot_state_publisher"), ("sim_bridge", "viz_node"),
                          ("rviz2", "rviz2")}
    executable_path("sim_bridge", "viz_node")   # robot_state_publisher and rviz2 come with a ROS install
    rsp = ast.unparse(_kw(nodes[("robot_state_publisher", "robot_state_publisher")], "parameters"))
    assert "'robot_description': description" in rsp
    src = ast.unparse(tree)
    # the URDF the simulator loads for viz_node.yaml's profile (sim_bridge.robot_model), for every robot
    assert "description = robot_description(profile)" in src
    from sim_bridge.robot_model import robot_description
    urdf = Path(get_package_share_directory("sim_bridge")) / "urdf" / "aibo_ers7.urdf"
    assert urdf.is_file() and "<robot" in robot_description("aibo_ers7")
    rviz = nodes[("rviz2", "rviz2")]
    assert ast.unparse(_kw(rviz, "condition")) == "IfCondition(LaunchConfiguration('rviz'))"
    assert "'-d', rviz_config" in ast.unparse(_kw(rviz, "arguments"))
    assert 'FindPackageShare("cpg_bringup"), "rviz", "aibo_ers7.rviz"' in src.replace("'", '"')


def test_rviz_config_is_installed_and_shows_model_tf_odometry_trail_and_foot_contacts():
    path = Path(get_package_share_directory("cpg_bringup")) / "rviz" / "aibo_ers7.rviz"
    config = yaml.safe_load(path.read_text())["Visualization Manager"]
    displays = {d["Class"]: d for d in config["Displays"]}
    assert config["Global Options"]["Fixed Frame"] == "odom"
    assert displays["rviz_default_plugins/RobotModel"]["Description Topic"]["Value"] == "/robot_description"
    assert "rviz_default_plugins/TF" in displays
    odom = displays["rviz_default_plugins/Odometry"]
    assert odom["Topic"]["Value"] == "/odom" and odom["Keep"] > 1          # a trail, not only the last pose
    assert displays["rviz_default_plugins/MarkerArray"]["Topic"]["Value"] == "/foot_contact_markers"
