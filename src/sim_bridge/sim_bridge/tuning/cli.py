"""Command ``tune_gait``: tune a gait's mapping with Optuna on the simulated robot (see the README, "Tuning a gait").

    tune_gait trot --trials 200 --workers 2                 # config/tuning/trot.yaml, study in reports/tuning/trot
    tune_gait my_space.yaml --storage postgresql://tuner@db:5432/optuna --workers 4   # join a shared study

Ctrl-C stops every worker (their running trials are marked failed) and writes the report of what is done;
rerunning the same command continues the study up to --trials finished trials.
"""
from __future__ import annotations

import argparse
import multiprocessing as mp
import os
import signal
import sys
import time
from multiprocessing.process import BaseProcess
from pathlib import Path
from typing import Any, Sequence

from cpg_core.errors import CpgConfigError

from .space import find_tuning_file
from .study import (
    FINISHED,
    create_or_load,
    fail_orphans,
    finished_count,
    hold_journal,
    load_spec,
    storage_location,
    worker_process,
)

EXIT_INTERRUPTED = 130
POLL_S = 0.5
WORKER_STOP_S = 30.0       # after Ctrl-C, a worker gets this long to record its failed trial and exit


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="tune_gait", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("tuning_file", help="a tuning YAML (path, or NAME for config/tuning/NAME.yaml)")
    p.add_argument("--trials", type=int, help="finished trials (complete + pruned) the study should reach")
    p.add_argument("--timeout", type=float, help="stop starting trials after this many seconds")
    p.add_argument("--workers", type=int, default=1, help="worker processes sharing the study (default 1)")
    p.add_argument("--storage", help="SQLAlchemy database URL (e.g. postgresql://user@host:5432/db); "
                                     "default: a journal file in the report folder")
    p.add_argument("--frequency", type=float,
                   help="tune only the slice at this commanded frequency (one of the conditions' frequencies): its "
                        "conditions, and each frequency schedule's knot there; study name <study>_f<F> (the name "
                        "assemble_mapping looks for), or --study's as given")
    p.add_argument("--midpoints", action="store_true",
                   help="with --frequency: keep the other knots at the base mapping's values and also run the "
                        "conditions halfway to each neighbouring knot, so the knot is scored where it is "
                        "interpolated too; study name <study>_f<F>_mid; the mapping written is the whole schedule")
    p.add_argument("--study", help="study name (default: the tuning file's `study`)")
    p.add_argument("--report", help="report folder (default reports/tuning/<study>)")
    p.add_argument("--output", help="mapping YAML to write (default config/mapping_<output_mapping>.yaml)")
    p.add_argument("--seed", type=int, default=0, help="sampler seed of worker 0 (worker k uses seed + k)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar (a line per finished trial only)")
    p.add_argument("--no-gait-plot", action="store_true", help="skip re-running the best trial for its gait diagram")
    p.add_argument("--no-plots", action="store_true", help="no PNGs at all (summary.md and the mapping only)")
    return p


def _trial_line(t: Any) -> str:   # an optuna FrozenTrial (optuna is imported lazily)
    a = t.user_attrs
    if t.state.name == "COMPLETE":
        ok = all(c <= 0 for c in a.get("constraints", [1]))
        return (f"trial {t.number}: v_worst {t.value:+.3f} m/s, lag err {a['lag_error_worst']:.3f}, "
                f"rms {a['roll_pitch_rms_worst_deg']:.1f} deg, CoT {a['cost_of_transport_mean']:.2f}"
                f"{'' if ok else ' (infeasible)'}")
    if t.state.name == "PRUNED":
        return f"trial {t.number}: pruned: {a.get('pruned', '')}"
    return f"trial {t.number}: {t.state.name.lower()}"


def _watch(study: Any, workers: Sequence[BaseProcess], total: int | None, show_bar: bool) -> None:
    """Progress bar and one line per finished trial until every worker has exited."""
    from tqdm import tqdm
    seen: set[int] = set()
    start = finished_count(study)
    postfix = ""
    with tqdm(total=total, initial=start, unit="trial", disable=not show_bar, dynamic_ncols=True,
              mininterval=1.0, file=sys.stderr) as bar:
        while True:
            alive = any(w.is_alive() for w in workers)
            trials = study.get_trials(deepcopy=False)
            for t in trials:
                if t.number not in seen and t.state.is_finished():
                    seen.add(t.number)
                    if t.state in FINISHED and t.datetime_complete and t.number >= 0:
                        bar.write(_trial_line(t), file=sys.stdout)
            n = sum(1 for t in trials if t.state in FINISHED)
            best = [t.value for t in trials if t.state.name == "COMPLETE" and
                    all(c <= 0 for c in t.user_attrs.get("constraints", [1]))]
            text = f"best feasible v_worst {max(best):+.3f} m/s" if best else "no feasible trial yet"
            if n != bar.n or text != postfix:
                postfix = text
                bar.set_postfix_str(text, refresh=False)
                bar.update(n - bar.n)
            if not alive:
                return
            time.sleep(POLL_S)


def _stop(workers: Sequence[BaseProcess]) -> None:
    for w in workers:
        if w.is_alive() and w.pid:
            os.kill(w.pid, signal.SIGINT)
    deadline = time.monotonic() + WORKER_STOP_S
    for w in workers:
        w.join(max(0.0, deadline - time.monotonic()))
        if w.is_alive():
            w.terminate()
            w.join(5.0)


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        for name, value, lo in (("--trials", args.trials, 1), ("--workers", args.workers, 1)):
            if value is not None and value < lo:
                raise CpgConfigError(name, value, f"an integer >= {lo}")
        if args.timeout is not None and not args.timeout > 0:
            raise CpgConfigError("--timeout", args.timeout, "a positive number of seconds")
        tuning_file = str(find_tuning_file(args.tuning_file))
        if args.midpoints and args.frequency is None:
            raise CpgConfigError("--midpoints", True, "--midpoints together with --frequency F")
        spec = load_spec(tuning_file, args.frequency, args.midpoints)
        study_name = args.study or spec.study
        report = Path(args.report or Path("reports") / "tuning" / study_name)
        location = storage_location(args.storage, report)
        journal_lock = hold_journal(report) if args.storage is None else None   # held until the command ends
        import optuna
        optuna.logging.set_verbosity(optuna.logging.WARNING)
        study = create_or_load(spec, location, study_name, args.seed)
    except CpgConfigError as exc:
        print(f"tune_gait: {exc}", file=sys.stderr)
        return 2
    if args.storage is None:
        orphans = fail_orphans(study)
        if orphans:
            print(f"tune_gait: {orphans} trial(s) left running by an earlier run marked failed", file=sys.stderr)
    output = Path(args.output or Path("config") / f"mapping_{spec.output_mapping}.yaml")
    done = finished_count(study)
    print(f"tune_gait: study '{study_name}' ({location}): {done} finished trial(s); "
          f"{len(spec.conditions)} conditions x {spec.duration_s:g} s per trial; {args.workers} worker(s)",
          flush=True)
    deadline = None if args.timeout is None else time.time() + args.timeout
    ctx = mp.get_context("spawn")   # fresh interpreters: no PyBullet or database handle is inherited
    ask_lock = ctx.Lock()
    workers = [ctx.Process(target=worker_process, name=f"tune_gait-{k}",
                           args=(tuning_file, location, study_name, args.trials, deadline, args.seed + k, ask_lock,
                                 args.frequency, args.midpoints))
               for k in range(args.workers)]
    interrupted = False
    try:
        for w in workers:
            w.start()
        _watch(study, workers, args.trials, show_bar=not args.no_progress)
    except KeyboardInterrupt:
        interrupted = True
        print("\ntune_gait: interrupted; stopping the workers", file=sys.stderr, flush=True)
        _stop(workers)
    for w in workers:
        w.join()
    interrupted = interrupted or any(w.exitcode == EXIT_INTERRUPTED for w in workers)
    signal.signal(signal.SIGINT, signal.SIG_IGN)   # the outputs are written whole
    from .output import write_mapping, write_report
    from .study import best_trial
    best = best_trial(study)
    mapping_path = write_mapping(spec, study, best, output, location) if best is not None else None
    write_report(spec, study, report, location, mapping_path, plots=not args.no_plots,
                 gait_plot=not (args.no_gait_plot or args.no_plots or interrupted))
    if journal_lock is not None:
        journal_lock.close()                        # the study is whole again: another command may take it
    total = finished_count(study)
    if best is None:
        print(f"tune_gait: no complete trial yet ({total} finished); report in {report}")
    else:
        print(f"tune_gait: best trial {best.number}: worst speed {best.value:+.3f} m/s "
              f"({'feasible' if all(c <= 0 for c in best.user_attrs.get('constraints', [1])) else 'INFEASIBLE'}); "
              f"mapping {mapping_path}; report {report}/summary.md; {total} finished trials")
    if interrupted:
        print("tune_gait: rerun the same command to continue the study", file=sys.stderr)
        return EXIT_INTERRUPTED
    bad = [w.exitcode for w in workers if w.exitcode not in (0, None)]
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
