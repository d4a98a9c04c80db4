"""Mutation testing of the core and the URBI boundary with cosmic-ray: `make mutation [MUTATION_ARGS=...]`.

For each target of config/mutation.yaml: cosmic-ray mutates the source files in place (one mutant at a time,
restored after each), runs the target's unit tests against the SOURCE tree (src/ first on PYTHONPATH, so the
installed copy is not what is tested), and records killed and surviving mutants. Writes
reports/mutation/<target>.md (counts and every survivor: file, line, operator) and summary.json.

  python scripts/mutation.py                       # every target
  python scripts/mutation.py --only urbi_parser    # one target
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ("cpg_core", "cpg_node_kit", "cpg_ros", "sim_bridge", "aibo_bridge")


def run(cmd: list[str], env: dict[str, str]) -> subprocess.CompletedProcess:
    return subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True)


def cosmic_config(name: str, target: dict, session_dir: Path) -> Path:
    tests = " ".join(target["tests"])
    modules = ", ".join(f'"{m}"' for m in target["modules"])
    path = session_dir / f"{name}.toml"
    path.write_text(f"""[cosmic-ray]
module-path = [{modules}]
timeout = {float(target.get("timeout_s", 60))}
excluded-modules = []
test-command = "{sys.executable} -m pytest -x -q -p no:cacheprovider {tests}"

[cosmic-ray.distributor]
name = "local"
""")
    return path


def survivors(dump: str) -> tuple[int, int, list[dict]]:
    """(mutants, killed, surviving) from `cosmic-ray dump` (one JSON pair per line)."""
    total, killed, alive = 0, 0, []
    for line in dump.splitlines():
        if not line.strip():
            continue
        job, result = json.loads(line)
        if not result:
            continue
        total += 1
        if result.get("test_outcome") == "survived":
            m = job["mutations"][0]
            alive.append({"file": m["module_path"], "line": m["start_pos"][0], "operator": m["operator_name"],
                          "occurrence": m["occurrence"]})
        else:
            killed += 1
    return total, killed, alive


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--only", default=None, help="comma-separated target names of config/mutation.yaml")
    parser.add_argument("--out", type=Path, default=ROOT / "reports" / "mutation")
    args = parser.parse_args(argv)
    targets = yaml.safe_load((ROOT / "config" / "mutation.yaml").read_text())["targets"]
    names = args.only.split(",") if args.only else list(targets)
    unknown = [n for n in names if n not in targets]
    if unknown:
        print(f"mutation: unknown target {unknown[0]!r}: expected one of {sorted(targets)}", file=sys.stderr)
        return 2
    args.out.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT / "src" / p) for p in PACKAGES] + [env.get("PYTHONPATH", "")])
    summary = {}
    for name in names:
        cfg = cosmic_config(name, targets[name], args.out)
        session = args.out / f"{name}.sqlite"
        session.unlink(missing_ok=True)
        for step in (["init", str(cfg), str(session)], ["baseline", str(cfg)], ["exec", str(cfg), str(session)]):
            proc = run([sys.executable, "-m", "cosmic_ray.cli", *step], env)
            if proc.returncode != 0:
                print(f"mutation: {name}: cosmic-ray {step[0]} failed:\n{proc.stdout}{proc.stderr}", file=sys.stderr)
                return 1
        total, killed, alive = survivors(run([sys.executable, "-m", "cosmic_ray.cli", "dump", str(session)],
                                             env).stdout)
        summary[name] = {"mutants": total, "killed": killed, "survived": len(alive), "survivors": alive}
        lines = [f"# Mutation testing: {name}", "",
                 f"Modules: {', '.join(targets[name]['modules'])}; tests: {', '.join(targets[name]['tests'])}.", "",
                 f"{total} mutants, {killed} killed, {len(alive)} survived"
                 f" ({100.0 * killed / total if total else 0:.0f} % killed).", "",
                 "| file | line | operator | occurrence |", "|---|---|---|---|"]
        lines += [f"| {a['file']} | {a['line']} | {a['operator']} | {a['occurrence']} |" for a in alive]
        (args.out / f"{name}.md").write_text("\n".join(lines) + "\n")
        print(f"{name}: {total} mutants, {killed} killed, {len(alive)} survived -> {args.out / (name + '.md')}",
              flush=True)
    (args.out / "summary.json").write_text(json.dumps(summary, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
