"""Every command of the README's walkthrough, run in order against the real node graph.

The fenced bash blocks of the "Walkthrough" section are the test script: `ros2 run` lines start the executables
(as `ros2 run` finds them), the other `ros2` lines are carried out with rclpy exactly as the CLI would
(scripts/ros2_commands.py), and each must do what the README says. A line whose comment says `rejected` must be
refused with a reason that names the value. As the README tells the user to Ctrl-C the simulator before starting
the URBI bridge, a bridge started while another runs replaces it. `ros2 launch` lines (launch is not installable
here) are checked statically: the launch file is installed and declares every argument the line uses.
One change to the lines as written: mock_urbi_server gets `--port 0` (a free port) and aibo_node that port, since
the README's default URBI port 54000 may be taken, e.g. by a mock server the reader left running.
"""
from __future__ import annotations

import ast
import re
import shlex
from pathlib import Path

import pytest
from ament_index_python.packages import get_package_share_directory

from ros2_commands import Ros2Cli
from support.processes import NodeProcess

pytestmark = pytest.mark.ros

BRIDGES = {("sim_bridge", "sim_node"), ("aibo_bridge", "aibo_node"), ("aibo_bridge", "mock_urbi_server")}
MOCK_LISTENING = "mock_urbi_server listening on"     # its start-up line: "... listening on HOST:PORT"


def on_free_port(line: str, mock_port: int | None) -> str:
    """The walkthrough line with the mock server on a free port and aibo_node pointed at it."""
    args = shlex.split(line)
    if args[1:4] == ["run", "aibo_bridge", "mock_urbi_server"] and "--port" not in args:
        return f"{line} --port 0"
    if args[1:4] == ["run", "aibo_bridge", "aibo_node"] and mock_port is not None and "port:=" not in line:
        return f"{line} --ros-args -p port:={mock_port}"
    return line


def walkthrough_lines(readme: Path) -> list[tuple[str, str]]:
    """(command, comment) for every line of the fenced bash blocks in the Walkthrough section."""
    text = readme.read_text()
    section = text.split("## Walkthrough", 1)[1].split("\n## ", 1)[0]
    lines = []
    for block in re.findall(r"```bash\n(.*?)```", section, flags=re.S):
        for raw in block.splitlines():
            command, _, comment = raw.partition("#")
            if command.strip():
                lines.append((command.strip(), comment.strip()))
    return lines


def declared_launch_arguments(path: Path) -> set[str]:
    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Call) and getattr(node.func, "id", getattr(node.func, "attr", "")) == \
                "DeclareLaunchArgument" and node.args and isinstance(node.args[0], ast.Constant):
            names.add(node.args[0].value)
    return names


def check_launch_line(line: str) -> None:
    args = shlex.split(line)
    package, launch_file = args[2], args[3]
    path = Path(get_package_share_directory(package)) / "launch" / launch_file
    assert path.is_file(), f"{line}: {path} is not installed"
    declared = declared_launch_arguments(path)
    for arg in args[4:]:
        name = arg.split(":=", 1)[0]
        assert name in declared, f"{line}: launch argument {name!r} is not declared in {path} ({sorted(declared)})"


def test_readme_walkthrough(probe, repo_root):
    lines = walkthrough_lines(repo_root / "README.md")
    assert len(lines) >= 15, "the walkthrough lost its commands"
    cli = Ros2Cli(probe.node, probe.executor, timeout=30)
    running: dict[tuple[str, str], NodeProcess] = {}
    mock_port = None
    try:
        for line, comment in lines:
            print(f"$ {line}", flush=True)  # shown with -s, and in the failure report
            args = shlex.split(line)
            assert args[0] == "ros2", f"README walkthrough line is not a ros2 command: {line}"
            if args[1] == "run":
                key = (args[2], args[3])
                if key in BRIDGES and key[0] == "aibo_bridge":
                    sim = running.pop(("sim_bridge", "sim_node"), None)
                    if sim is not None:
                        assert sim.interrupt() == 0, sim.output[-2000:]
                running[key] = cli.run(on_free_port(line, mock_port))
                if key == ("aibo_bridge", "mock_urbi_server"):
                    mock_port = int(running[key].wait_for_line(MOCK_LISTENING, 20).rsplit(":", 1)[1])
                continue
            if args[1] == "launch":
                check_launch_line(line)
                continue
            result = cli.run(line)
            if "rejected" in comment:
                assert not result.ok, f"{line} should have been rejected"
                assert args[-1] in result.text, f"{line}: reason does not name the value: {result.text}"
                continue
            assert result.ok, f"{line} failed: {result.text}"
            if args[1:3] == ["topic", "pub"] and args[4] == "/cpg/gait":
                gait = args[-1].split(":")[1].strip(" }")
                probe.spin_until(lambda: cli.run("ros2 param get /cpg_node gait").value == gait, 10,
                                 f"gait parameter to show {gait}")
            if args[1:3] == ["param", "set"] and args[3] == "/cpg_node":
                value = cli.run(f"ros2 param get /cpg_node {args[4]}").value
                assert str(value) == args[5] or float(value) == float(args[5]), (line, value)
        for key, proc in running.items():
            assert proc.alive(), f"{key} died during the walkthrough:\n{proc.output[-3000:]}"
    finally:
        for proc in reversed(list(running.values())):
            proc.kill()
        cli.close()


@pytest.mark.parametrize("params_file", ["cpg_node.yaml", "sim_node.yaml", "aibo_node.yaml"])
def test_readme_documents_every_parameter(repo_root, params_file):
    """The README's reference tables name every parameter the nodes declare from their params files."""
    from cpg_core import load_yaml
    readme = (repo_root / "README.md").read_text()
    params = next(iter(load_yaml(params_file).values()))["ros__parameters"]
    missing = [name for name in params if f"`{name}`" not in readme]
    assert not missing, f"README.md does not document these {params_file} parameters: {missing}"


def test_readme_pypi_environment_block_finds_the_packages(repo_root):
    """The Install section's per-terminal block, run in a clean bash, finds every package like `ros2 run` does."""
    import subprocess
    section = (repo_root / "README.md").read_text().split("## Install", 1)[1].split("\n## ", 1)[0]
    block = re.findall(r"```bash\n(.*?)```", section, flags=re.S)[0]
    assert "source .venv/bin/activate" in block, block
    check = ("python -c 'from ament_index_python.packages import get_package_prefix as p; "
             "import os; [print(os.path.join(p(k), \"lib\", k)) for k in (\"cpg_ros\", \"sim_bridge\", \"aibo_bridge\")]'")
    env = {"PATH": "/usr/bin:/bin", "HOME": str(repo_root), "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"}
    out = subprocess.run(["bash", "-c", f"{block}\n{check}"], cwd=repo_root, env=env, capture_output=True,
                         text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    for line, exe in zip(out.stdout.split(), ("cpg_node", "sim_node", "aibo_node")):
        assert (Path(line) / exe).is_file(), f"{exe} not under {line}"
