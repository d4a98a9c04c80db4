"""Combine per-gait mapping files (e.g. tune_gait outputs) into one mapping that carries every gait's section.

    scripts/in_workspace.sh python scripts/combine_gait_mappings.py --name sim_gaits \
        --out config/mapping_sim_gaits.yaml walk=walk_tuned trot=trot_tuned pace=pace_tuned bound=bound_tuned

The base (frequency_hz, joints, legs) comes from --base (default: the paper mapping); each GAIT=MAPPING takes the
``gaits.<GAIT>`` section of config/mapping_<MAPPING>.yaml, and that file's comment header (tune_gait's provenance)
is kept in the combined header under the gait's name. The result is validated by loading it.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import yaml

from cpg_core.config import find_config, load_yaml
from cpg_core.mapping import mapping_from_dict
from cpg_core.profile import load_robot_profile


def _header(path: Path) -> list[str]:
    lines = []
    for line in path.read_text(encoding="utf-8").splitlines():
        if not line.startswith("#"):
            break
        lines.append(line[1:].strip())
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sources", nargs="+", metavar="GAIT=MAPPING")
    parser.add_argument("--name", required=True)
    parser.add_argument("--description", default="")
    parser.add_argument("--base", default="paper")
    parser.add_argument("--intro", default="", help="text file whose lines open the header")
    parser.add_argument("--out", required=True)
    args = parser.parse_args(argv)
    base = load_yaml(f"mapping_{args.base}.yaml")
    data = {"name": args.name, "description": args.description or f"Per-gait mappings combined from {args.sources}",
            "frequency_hz": base["frequency_hz"], "joints": base["joints"], "legs": base.get("legs", {}), "gaits": {}}
    header = Path(args.intro).read_text(encoding="utf-8").splitlines() if args.intro else []
    header += [f"Combined by scripts/combine_gait_mappings.py from base mapping '{args.base}' and: "
               + " ".join(args.sources), ""]
    for item in args.sources:
        gait, sep, mapping = item.partition("=")
        if not sep or not gait or not mapping:
            print(f"combine_gait_mappings: {item!r}: expected GAIT=MAPPING, e.g. walk=walk_tuned", file=sys.stderr)
            return 2
        path = find_config(f"mapping_{mapping}.yaml")
        section = (load_yaml(path).get("gaits") or {}).get(gait)
        if section is None:
            print(f"combine_gait_mappings: {path} has no gaits.{gait} section", file=sys.stderr)
            return 2
        data["gaits"][gait] = section
        header += [f"--- {gait}: from mapping_{mapping}.yaml ---", *_header(Path(path)), ""]
    mapping_from_dict(data, load_robot_profile("aibo_ers7"), source=args.name)   # what is written must load
    text = "".join(f"# {line}\n".replace("# \n", "#\n") for line in header)
    text += yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=110)
    Path(args.out).write_text(text, encoding="utf-8")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
