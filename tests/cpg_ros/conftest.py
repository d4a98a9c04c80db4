"""Fixtures for the cpg_node tests: ONE real cpg_node process per module, driven over real DDS."""
import pytest

from support.cpg_rig import CpgRig, start_cpg_node
from support.rosgraph import Probe


@pytest.fixture(scope="module")
def rig():
    """One cpg_node at 200 Hz for the whole module (default params file), stopped with Ctrl-C at the end."""
    proc = start_cpg_node()
    probe = Probe(name="cpg_ros_test_probe")
    try:
        yield CpgRig(proc, probe)
    finally:
        probe.close()
        code = proc.interrupt()
        assert code == 0, f"cpg_node exited with {code} on Ctrl-C:\n{proc.output[-3000:]}"
