"""The benchmarks' JSON output (bench_results/<name>.json, or the --json path scripts/bench.py gives)."""
from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any, Optional


def write_json(path: Optional[str | Path], result: dict[str, Any]) -> None:
    """Write `result` to `path` (folders created); nothing without a path."""
    if path:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        Path(path).write_text(json.dumps(result, indent=2) + "\n")


def bench_arguments(doc: str, argv: list[str] | None) -> argparse.Namespace:
    """The options every benchmark takes: --json PATH and --quick (shorter runs, a smoke check)."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("--json", metavar="PATH")
    parser.add_argument("--quick", action="store_true", help="shorter runs (a smoke check)")
    return parser.parse_args(argv)
