"""Fixtures shared by the aibo_bridge tests."""
import pytest

from cpg_core.config import load_yaml

from aibo_bridge.mock_server import ServerThread


@pytest.fixture
def server():
    """The mock URBI server (rate-limited servos, default config) in a thread on a free loopback port."""
    with ServerThread(load_yaml("mock_urbi_server.yaml"), port=0) as srv:
        yield srv
