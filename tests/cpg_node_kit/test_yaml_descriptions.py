"""Parameter descriptions come from the params files' own comments; every node parameter has one."""
from __future__ import annotations

import pytest

from cpg_node_kit.parameters import load_defaults, typed
from cpg_node_kit.yaml_descriptions import parameter_descriptions


def test_trailing_comment_continuations_and_comment_above(tmp_path):
    f = tmp_path / "n.yaml"
    f.write_text(
        "/**:\n"
        "  ros__parameters:\n"
        "    rate_hz: 200.0     # publish rate, Hz\n"
        "                       # (settable)\n"
        "    # the mapping file\n"
        "    # by name\n"
        "    mapping: 'a#b'\n"
        "    colour: '#fff'  # hex colour\n"
        "    bare: 1\n")
    assert parameter_descriptions(f) == {"rate_hz": "publish rate, Hz (settable)", "mapping": "the mapping file by name",
                                         "colour": "hex colour", "bare": ""}


@pytest.mark.parametrize("file_name, node", [("cpg_node.yaml", "cpg_node"), ("sim_node.yaml", "sim_node"),
                                             ("aibo_node.yaml", "aibo_node"), ("viz_node.yaml", "viz_node")])
def test_every_node_parameter_is_described(file_name, node):
    defaults, descriptions = load_defaults(file_name, node)
    assert defaults and not [n for n in defaults if not descriptions.get(n)]


def test_typed_accepts_an_integer_for_a_double_and_nothing_else():
    assert typed("rate_hz", 2, 200.0) == 2.0 and isinstance(typed("rate_hz", 2, 200.0), float)
    for bad in (True, "2"):
        with pytest.raises(ValueError, match="rate_hz"):
            typed("rate_hz", bad, 200.0)
    with pytest.raises(ValueError, match="gui = 1 is not allowed: expected a bool"):
        typed("gui", 1, False)
