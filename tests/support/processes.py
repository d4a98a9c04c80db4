"""Tests start executables with the same launcher the demo and the benchmarks use (scripts/graph_processes.py)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts"))

from graph_processes import NodeProcess, executable_path, ros_env  # noqa: E402,F401
