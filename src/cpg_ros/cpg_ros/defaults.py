"""The node's parameter defaults, read from the one params file config/cpg_node.yaml (no defaults in code)."""
from __future__ import annotations

from typing import Any

from cpg_core.config import load_node_parameters

PARAMS_FILE = "cpg_node.yaml"


def load_node_defaults(node_name: str = "cpg_node", file_name: str = PARAMS_FILE) -> dict[str, Any]:
    """The ``ros__parameters`` of ``node_name`` (or of the ``/**`` wildcard) in the params file."""
    return load_node_parameters(file_name, node_name)
