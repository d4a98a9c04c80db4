"""cpg_core.config.load_node_parameters: the one reader of the nodes' params-file defaults."""
from __future__ import annotations

import pytest

from cpg_core import CpgConfigError
from cpg_core.config import load_node_parameters


def _write(tmp_path, text: str):
    path = tmp_path / "params.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def test_wildcard_section_and_node_section_preferred(tmp_path):
    path = _write(tmp_path, "/**:\n  ros__parameters:\n    a: 1\nnode:\n  ros__parameters:\n    a: 2\n")
    assert load_node_parameters(path, "node") == {"a": 2}
    assert load_node_parameters(path, "other") == {"a": 1}


def test_returns_a_copy(tmp_path):
    path = _write(tmp_path, "/**:\n  ros__parameters:\n    a: 1\n")
    load_node_parameters(path, "n")["a"] = 5
    assert load_node_parameters(path, "n") == {"a": 1}


@pytest.mark.parametrize("text", ["x: 1\n", "/**:\n  other: 1\n", "/**:\n  ros__parameters: [1, 2]\n"])
def test_missing_or_malformed_section_is_named(tmp_path, text):
    with pytest.raises(CpgConfigError, match="ros__parameters"):
        load_node_parameters(_write(tmp_path, text), "n")


@pytest.mark.parametrize("name, node", [("cpg_node.yaml", "cpg_node"), ("sim_node.yaml", "sim_node"),
                                        ("aibo_node.yaml", "aibo_node")])
def test_the_workspace_params_files_read(name, node):
    assert load_node_parameters(name, node)
