"""Shared checks of the acceptance tests of `scripts/demo.py` (issue 6): run it short, check what a user sees."""
from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

from cpg_core import load_yaml

REPO = Path(__file__).resolve().parents[2]
PNG = b"\x89PNG\r\n\x1a\n"
TIME_SCALE = "0.15"        # the ~60 s plan in ~9 s: every command still sent, in order


def run_demo(bridge: str, out: Path) -> str:
    env = dict(os.environ, MPLBACKEND="Agg", ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    proc = subprocess.run([sys.executable, str(REPO / "scripts" / "demo.py"), "--bridge", bridge,
                           "--time-scale", TIME_SCALE, "--out", str(out)],
                          capture_output=True, text=True, timeout=240, env=env)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert "Traceback" not in proc.stderr, proc.stderr[-3000:]
    return proc.stdout


def plan_commands() -> list[str]:
    return [s["command"] for s in load_yaml("demo_plan.yaml")["steps"]]


CPG_NODE_LINE = "  ros2 run cpg_ros cpg_node"   # the same CPG node whatever the bridge...
SIM_CLOCK = " --ros-args -p use_sim_time:=true"   # ...on the simulator's clock with the simulator


def check_drives_like_a_user(stdout: str, clock: str = "") -> list[str]:
    """The CPG node started as `ros2 run` does, every plan command printed as progress, in order."""
    assert f"{CPG_NODE_LINE}{clock}\n" in stdout, stdout[:600]
    progress = re.findall(r"^\[\s*[\d.]+ s\] (.*?)(?:    .*)?$", stdout, flags=re.M)
    sent = [p for p in progress if p != "done"]
    assert sent == plan_commands(), sent
    joined = " ".join(sent)
    for gait in ("walk", "trot", "pace", "bound"):
        assert f"{{data: {gait}}}" in joined
    assert "/cpg/frequency" in joined and "/cpg/amplitude" in joined and "ros2 service call" in joined
    return sent


def table_rows(stdout: str) -> list[list[str]]:
    lines = [l for l in stdout.splitlines() if l.startswith("| ") and not l.startswith("| segment")]
    return [[c.strip() for c in l.strip("|").split("|")] for l in lines]


def check_report(out: Path, plots: tuple[str, ...], exit_codes: tuple[str, ...]) -> None:
    summary = (out / "summary.md").read_text()
    for name in plots:
        data = (out / name).read_bytes()
        assert data[:8] == PNG and len(data) > 10_000, name
        assert f"]({name})" in summary, f"summary.md does not link {name}"
    for node in exit_codes:
        assert f"'{node}': 0" in summary, summary[-500:]
