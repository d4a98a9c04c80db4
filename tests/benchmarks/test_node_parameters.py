"""The benchmarks name node parameters only through benchmarks/node_parameters.py, which reads them with the
nodes' own loaders: a name the node does not declare is an error at once (ROS would ignore the override)."""
from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
from node_parameters import node_defaults, ros_args  # noqa: E402


@pytest.mark.parametrize("node", ["cpg_node", "sim_node", "aibo_node"])
def test_defaults_come_from_the_nodes_loader(node):
    assert node_defaults(node)["profile"] == "aibo_ers7"


def test_ros_args_format_values_as_ros_parameters():
    assert ros_args("sim_node", sim_time=True, real_time_factor=2.0) == [
        "--ros-args", "-p", "sim_time:=true", "-p", "real_time_factor:=2.0"]
    assert ros_args("cpg_node", use_sim_time=True)[-1] == "use_sim_time:=true"


def test_a_parameter_the_node_does_not_declare_is_refused_naming_it_and_the_declared_ones():
    with pytest.raises(KeyError) as err:
        ros_args("aibo_node", robot_profile="aibo_ers7")
    assert "robot_profile" in str(err.value) and "profile" in str(err.value) and "frame_period_s" in str(err.value)


def test_an_unknown_node_is_refused():
    with pytest.raises(KeyError, match="nosuch_node"):
        node_defaults("nosuch_node")
