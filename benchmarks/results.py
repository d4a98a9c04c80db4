"""The benchmarks' shared command line (--json PATH, --quick) and JSON output (bench_results/<name>.json, or the
--json path scripts/bench.py gives)."""
from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any, Optional


def write_json(path: Optional[str | Path], result: dict[str, Any]) -> None:
    """Write `result` to `path` (folders created; values JSON cannot hold as their str); nothing without a path."""
    if path:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        Path(path).write_text(json.dumps(result, indent=2, default=str) + "\n")


def bench_parser(doc: str, quick_help: str = "shorter runs (a smoke check)",
                 json_default: Optional[str | Path] = None) -> argparse.ArgumentParser:
    """The parser every benchmark starts from: --json PATH and --quick; a benchmark adds its own options."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("--json", metavar="PATH", default=json_default, help="write the results here as JSON")
    parser.add_argument("--quick", action="store_true", help=quick_help)
    return parser


def bench_arguments(doc: str, argv: list[str] | None) -> argparse.Namespace:
    """The options of a benchmark that has no others."""
    return bench_parser(doc).parse_args(argv)
