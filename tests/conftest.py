"""Suite-wide fixtures. Every process a test starts inherits ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST."""
import os
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "tests"))  # makes `support` importable from every test folder
sys.path.insert(0, str(REPO / "scripts"))  # the launcher and ros2-command tools shared with the demo

os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
os.environ.setdefault("ROS_DOMAIN_ID", "42")
# pytest-xdist worker gwN (make test runs two): a domain of its own, TEST_DOMAIN + 10 N, set before any test
# imports rclpy, so two workers' cpg_node / sim_node processes never discover each other.
_WORKER = os.environ.get("PYTEST_XDIST_WORKER", "gw0")
if _WORKER.startswith("gw") and _WORKER[2:].isdigit() and _WORKER != "gw0":
    os.environ["ROS_DOMAIN_ID"] = str(int(os.environ["ROS_DOMAIN_ID"]) + 10 * int(_WORKER[2:]))


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return REPO


@pytest.fixture
def probe():
    """A test-side rclpy node (see support.rosgraph.Probe), destroyed after the test."""
    from support.rosgraph import Probe
    p = Probe(name=f"probe_{os.getpid()}")
    yield p
    p.close()


def pytest_sessionfinish(session, exitstatus):
    try:
        import rclpy
        rclpy.try_shutdown()
    except Exception:
        pass
