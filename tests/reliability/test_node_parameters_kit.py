"""The parameter rules every node shares (cpg_node_kit.parameters), through the real parameter services:
an undeclared name is answered with a reason naming it, an integer is accepted for a double on the command line,
and `ros2 param describe` shows the description written in the node's YAML file."""
from __future__ import annotations

import pytest

from cpg_node_kit.parameters import load_defaults
from support.cpg_streams import ParamClient
from support.processes import NodeProcess

pytestmark = pytest.mark.ros


@pytest.mark.parametrize("package, node, args, ready, param, file_name", [
    ("cpg_ros", "cpg_node", ["-p", "state_rate_hz:=20"], "publishing 12 joint targets", "state_rate_hz",
     "cpg_node.yaml"),
    ("sim_bridge", "sim_node", ["-p", "watchdog_timeout_s:=1"], "sim_node ready", "watchdog_timeout_s",
     "sim_node.yaml"),
    ("aibo_bridge", "aibo_node", ["-p", "port:=1", "-p", "ping_period_s:=2"], None, "ping_period_s",
     "aibo_node.yaml"),
])
def test_every_node_names_undeclared_parameters_takes_integers_for_doubles_and_describes_from_yaml(
        probe, package, node, args, ready, param, file_name):
    params = ParamClient(probe, f"/{node}")
    with NodeProcess(package, node, ["--ros-args", *args]) as proc:
        if ready:
            proc.wait_for_line(ready, 30)
        probe.spin_until(lambda: params.get_client.service_is_ready(), 20, f"{node}'s parameter services")
        assert isinstance(params.get(param), float)             # `:=20` declared as the double 20.0
        result = params.set("no_such_parameter", 1.0)
        assert not result.successful and "'no_such_parameter'" in result.reason, result.reason
        assert "is not declared by this node" in result.reason
        description = params.describe(param).description
        assert load_defaults(file_name, node)[1][param] in description
        assert proc.interrupt() == 0
