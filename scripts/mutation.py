"""Mutation testing of the core and the URBI boundary with cosmic-ray: `make mutation [MUTATION_ARGS=...]`.

For each target of config/mutation.yaml: cosmic-ray mutates the source files in place (one mutant at a time,
restored after each), runs the target's unit tests against the SOURCE tree (src/ first on PYTHONPATH, so the
installed copy is not what is tested), and records killed and surviving mutants. Writes
reports/mutation/<target>.md (counts and every survivor: file, line, operator) and summary.json.

  python scripts/mutation.py                       # every target
  python scripts/mutation.py --only urbi_parser    # one target
  python scripts/mutation.py --jobs 2              # two mutants at a time, each job in a copy of the tree
  python scripts/mutation.py --only X --recheck    # only the last run's survivors, against today's tests

--jobs N: cosmic-ray mutates files in place, so N jobs need N trees. Each job copies src/, tests/, config/ and
scripts/ into reports/mutation/<target>.job<k>/ and a copy of one session (made and baselined once), takes every
N-th of its mutants (the others are marked skipped there, as cosmic-ray's own filters mark them) and runs them;
the report merges the N sessions.
"""
from __future__ import annotations

import argparse
import ast
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ("cpg_core", "cpg_tools", "cpg_node_kit", "cpg_ros", "sim_bridge", "aibo_bridge")


TREE = ("src", "tests", "config", "scripts", "pytest.ini")   # what a target's tests need of the repository


def run(cmd: list[str], env: dict[str, str], cwd: Path = ROOT) -> subprocess.CompletedProcess:
    return subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)


def source_env(tree: Path) -> dict[str, str]:
    """The environment a mutant's tests run in: `tree`'s packages first on PYTHONPATH (not the installed copy)."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(tree / "src" / p) for p in PACKAGES] + [env.get("PYTHONPATH", "")])
    env["PYTEST_DISABLE_PLUGIN_AUTOLOAD"] = "1"   # the unit tests need no plugin; loading them costs ~4 s a mutant
    return env


def copy_tree(dest: Path) -> Path:
    """A copy of the files a target's tests need, for a job that mutates its own sources."""
    shutil.rmtree(dest, ignore_errors=True)
    dest.mkdir(parents=True)
    for name in TREE:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, dest / name, ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
        else:
            shutil.copy2(src, dest / name)
    return dest


def annotation_spans(path: Path) -> list[tuple[tuple[int, int], tuple[int, int]]]:
    """(start, end) (line, column) of every annotation in a module that postpones them (`from __future__ import
    annotations`): such code is never evaluated, so a mutant inside it (`int | None` -> `int - None`) is
    equivalent by construction and not worth a test run."""
    tree = ast.parse(path.read_text())
    if not any(isinstance(n, ast.ImportFrom) and n.module == "__future__" and any(a.name == "annotations" for a in
                                                                                   n.names) for n in tree.body):
        return []
    spans = []
    for node in ast.walk(tree):
        notes = []
        if isinstance(node, (ast.arg, ast.AnnAssign)):
            notes.append(node.annotation)
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            notes.append(node.returns)
        spans += [((n.lineno, n.col_offset), (n.end_lineno, n.end_col_offset)) for n in notes if n is not None]
    return spans


def skip_mutants(session: Path, tree: Path, job: int, jobs: int,
                 only: set[tuple[str, str, int]] | None = None) -> int:
    """Mark as skipped (as cosmic-ray's own filters do) the mutants inside annotations, those not in `only`
    ((file, operator, occurrence); None: all) and those of other jobs; returns how many were in annotations."""
    from cosmic_ray.work_db import WorkDB, use_db
    from cosmic_ray.work_item import WorkerOutcome, WorkResult
    spans: dict[Path, list] = {}
    in_annotations = wanted = 0
    with use_db(str(session), WorkDB.Mode.open) as db:
        # a fixed order, the same in every job's copy of the session
        pending = sorted(db.pending_work_items, key=lambda w: (str(w.mutations[0].module_path),
                                                               w.mutations[0].operator_name,
                                                               w.mutations[0].occurrence))
        for item in pending:
            m = item.mutations[0]
            path = Path(m.module_path)
            if path not in spans:
                spans[path] = annotation_spans(tree / path)
            annotation = any(a <= tuple(m.start_pos) < b for a, b in spans[path])
            in_annotations += annotation
            if not annotation and (only is None or (str(path), m.operator_name, m.occurrence) in only):
                wanted += 1
                if (wanted - 1) % jobs == job:
                    continue
            db.set_result(item.job_id, WorkResult(worker_outcome=WorkerOutcome.SKIPPED))
    return in_annotations


def run_target(name: str, target: dict, out: Path, jobs: int,
               only: set[tuple[str, str, int]] | None = None) -> tuple[str, int, str]:
    """Run one target's mutants (those in `only`, if given) in `jobs` trees at once; returns (dumps, mutants
    skipped in annotations, error): the sessions' dumps joined."""
    trees = [ROOT] if jobs == 1 else [copy_tree(out / f"{name}.job{k}") for k in range(jobs)]
    procs = []
    for k, tree in enumerate(trees):
        env = source_env(tree)
        cfg = cosmic_config(name, target, tree if jobs > 1 else out)
        session = (tree if jobs > 1 else out) / f"{name}.sqlite"
        session.unlink(missing_ok=True)
        if k == 0:   # one session and one unmutated test run; the other jobs take copies of the session
            for step in (["init", str(cfg), str(session)], ["baseline", str(cfg)]):
                proc = run([sys.executable, "-m", "cosmic_ray.cli", *step], env, tree)
                if proc.returncode != 0:
                    return "", 0, f"cosmic-ray {step[0]} failed:\n{proc.stdout}{proc.stderr}"
            first = out / f"{name}.initial.sqlite"
            if jobs > 1:
                shutil.copyfile(session, first)
        else:
            shutil.copyfile(first, session)
        skipped = skip_mutants(session, tree, k, jobs, only)   # the same count in every job
        procs.append((subprocess.Popen([sys.executable, "-m", "cosmic_ray.cli", "exec", str(cfg), str(session)],
                                       cwd=tree, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                       text=True), session, env, tree))
    dumps = []
    for proc, session, env, tree in procs:
        output, _ = proc.communicate()
        if proc.returncode != 0:
            return "", 0, f"cosmic-ray exec failed:\n{output}"
        dumps.append(run([sys.executable, "-m", "cosmic_ray.cli", "dump", str(session)], env, tree).stdout)
    return "\n".join(dumps), skipped, ""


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
        if not result or result.get("worker_outcome") == "skipped":   # not run, or another job's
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
    parser.add_argument("--jobs", type=int, default=1, help="mutants tested at a time, each job in its own tree")
    parser.add_argument("--recheck", action="store_true",
                        help="test only the survivors summary.json lists for each target (after adding tests)")
    args = parser.parse_args(argv)
    targets = yaml.safe_load((ROOT / "config" / "mutation.yaml").read_text())["targets"]
    names = args.only.split(",") if args.only else list(targets)
    unknown = [n for n in names if n not in targets]
    if unknown:
        print(f"mutation: unknown target {unknown[0]!r}: expected one of {sorted(targets)}", file=sys.stderr)
        return 2
    if args.jobs < 1:
        print(f"mutation: --jobs {args.jobs}: expected 1 or more", file=sys.stderr)
        return 2
    args.out.mkdir(parents=True, exist_ok=True)
    summary_path = args.out / "summary.json"
    summary = json.loads(summary_path.read_text()) if summary_path.is_file() else {}   # other targets' runs stay
    for name in names:
        only = None
        if args.recheck:
            if name not in summary:
                print(f"mutation: {name}: --recheck needs a run of it in {summary_path}", file=sys.stderr)
                return 2
            only = {(a["file"], a["operator"], a["occurrence"]) for a in summary[name]["survivors"]}
        dump, skipped, error = run_target(name, targets[name], args.out, args.jobs, only)
        if error:
            print(f"mutation: {name}: {error}", file=sys.stderr)
            return 1
        total, killed, alive = survivors(dump)
        note = ""
        if only is not None:   # the earlier run's totals, with the survivors the new tests kill
            before = summary[name]
            note = f" (after a recheck of the {len(only)} survivors of the run before: {killed} of them killed now)"
            total, killed = before["mutants"], before["killed"] + killed
        summary[name] = {"mutants": total, "killed": killed, "survived": len(alive), "skipped_in_annotations": skipped,
                         "survivors": alive}
        lines = [f"# Mutation testing: {name}", "",
                 f"Modules: {', '.join(targets[name]['modules'])}; tests: {', '.join(targets[name]['tests'])}.", "",
                 f"{total} mutants, {killed} killed, {len(alive)} survived"
                 f" ({100.0 * killed / total if total else 0:.0f} % killed){note}; {skipped} more inside postponed"
                 " annotations, skipped (never evaluated).", "",
                 "| file | line | operator | occurrence |", "|---|---|---|---|"]
        lines += [f"| {a['file']} | {a['line']} | {a['operator']} | {a['occurrence']} |" for a in alive]
        (args.out / f"{name}.md").write_text("\n".join(lines) + "\n")
        print(f"{name}: {total} mutants, {killed} killed, {len(alive)} survived, {skipped} skipped in annotations"
              f" -> {args.out / (name + '.md')}",
              flush=True)
        summary_path.write_text(json.dumps(summary, indent=2))   # after every target: a stopped run keeps them
    return 0


if __name__ == "__main__":
    sys.exit(main())
