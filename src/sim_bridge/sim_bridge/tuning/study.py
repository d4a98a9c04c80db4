"""The Optuna study of a tuning file: storage, sampler, the worker loop (ask / evaluate / tell), the best trial.

Storage: by default an Optuna journal file under the report folder (several processes on one machine append to
it under a file lock); with a database URL (``sqlite:///x.db``, ``postgresql://user@host:port/db``, any
SQLAlchemy URL) an RDBStorage, so workers on several machines join one study (Optuna's distributed mode; a
heartbeat fails the trials of a worker that died). A study remembers the fingerprint of the tuning file that
created it; a rerun with another search space is refused instead of mixing the two.
"""
from __future__ import annotations

import contextlib
import fcntl
import math
import os
import signal
import socket
import sys
import warnings
from pathlib import Path
from typing import IO, Any

import optuna
from optuna.storages import RDBStorage
from optuna.storages._heartbeat import get_heartbeat_thread  # what optimize() uses; pinned Optuna
from optuna.storages.journal import JournalFileBackend, JournalStorage
from optuna.trial import FrozenTrial, TrialState

from cpg_core.errors import CpgConfigError

from .evaluate import Hopeless, SimPool, constraint_names, evaluate_mapping
from .space import TuningSpec, load_tuning_spec

JOURNAL_NAME = "study.journal"
LOCK_NAME = "tune_gait.lock"   # held by the one command that runs a local journal (hold_journal)
FINISHED = (TrialState.COMPLETE, TrialState.PRUNED)
PRUNED_VIOLATION = 10.0   # per constraint: a pruned trial ranks below every complete one (their sum is < ~20)
HEARTBEAT_S = 60          # RDB storages: a worker silent this long (x2 grace) has its running trial failed


def storage_location(storage: str | None, report_dir: str | Path) -> str:
    """What `open_storage` opens: the database URL, or the journal file's path."""
    return storage if storage else str(Path(report_dir) / JOURNAL_NAME)


def open_storage(location: str) -> optuna.storages.BaseStorage:
    if "://" in location:
        return RDBStorage(location, heartbeat_interval=HEARTBEAT_S, grace_period=2 * HEARTBEAT_S,
                          engine_kwargs={"pool_pre_ping": True})
    Path(location).parent.mkdir(parents=True, exist_ok=True)
    return JournalStorage(JournalFileBackend(location))


def constraints_of(trial: FrozenTrial) -> list[float]:
    """Optuna's constraints_func: the values stored with the trial (<= 0 feasible); a pruned trial is infeasible."""
    return list(trial.user_attrs.get("constraints", [1.0]))


def make_sampler(seed: int | None) -> optuna.samplers.BaseSampler:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
        return optuna.samplers.TPESampler(seed=seed, multivariate=True, constant_liar=True,
                                          constraints_func=constraints_of, warn_independent_sampling=False)


def create_or_load(spec: TuningSpec, location: str, study_name: str | None = None,
                   seed: int | None = None) -> optuna.Study:
    """The study (created on first use, with the base mapping's values enqueued as its first trial)."""
    name = study_name or spec.study
    study = optuna.create_study(study_name=name, storage=open_storage(location), direction="maximize",
                                sampler=make_sampler(seed), load_if_exists=True)
    fp = study.user_attrs.get("fingerprint")
    if fp is None:
        study.set_user_attr("fingerprint", spec.fingerprint())
        study.set_user_attr("tuning_file", spec.source)
        if not study.trials:
            study.enqueue_trial(spec.base_params(), user_attrs={"origin": f"base mapping {spec.base_mapping}"})
    elif fp != spec.fingerprint():
        raise CpgConfigError("study", name, f"a study made from this tuning file: '{name}' in {location} was "
                             "created from another search space or conditions "
                             f"({study.user_attrs.get('tuning_file')}); "
                             "use another --study name or report folder")
    return study


def hold_journal(report: Path) -> IO[str]:
    """Take the report folder's lock for this command (a local journal serves one command at a time: its
    ``--workers`` share it). Another command on the same journal is refused instead of failing this one's
    running trials as leftovers. The lock is the open file; the OS releases it when the process ends."""
    report.mkdir(parents=True, exist_ok=True)
    handle = open(report / LOCK_NAME, "a+", encoding="utf-8")
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        handle.seek(0)
        holder = handle.read().strip() or "unknown"
        handle.close()
        raise CpgConfigError("report folder", str(report),
                             f"a study no other tune_gait is running (process {holder} holds it): add workers "
                             "with --workers, or share a --storage database between commands") from None
    handle.seek(0)
    handle.truncate()
    handle.write(str(os.getpid()))
    handle.flush()
    return handle


def fail_orphans(study: optuna.Study) -> int:
    """Mark RUNNING trials as FAIL (a local journal is used by one command at a time: they are leftovers)."""
    n = 0
    for t in study.get_trials(deepcopy=False, states=(TrialState.RUNNING,)):
        study.tell(t.number, state=TrialState.FAIL)
        n += 1
    return n


def suggest(trial: optuna.Trial, spec: TuningSpec) -> dict[str, float]:
    return {name: trial.suggest_float(name, p.low, p.high) for p in spec.parameters for name in p.optuna_names()}


class Interruptible:
    """Ctrl-C handling of a worker: the first SIGINT stops the worker; it interrupts only a running simulation.

    Outside ``with guard:`` (asking, telling, writing the storage) the SIGINT only sets ``stopped``, so a storage
    write is never cut in half; inside, it raises KeyboardInterrupt and the trial is told FAIL.
    """

    def __init__(self) -> None:
        self.active = False
        self.stopped = False

    def install(self) -> None:
        signal.signal(signal.SIGINT, self._on_sigint)

    def _on_sigint(self, signum: int, frame: Any) -> None:
        if self.stopped:
            return
        self.stopped = True
        if self.active:
            raise KeyboardInterrupt

    def __enter__(self) -> "Interruptible":
        if self.stopped:
            raise KeyboardInterrupt
        self.active = True
        return self

    def __exit__(self, *exc: object) -> None:
        self.active = False


def ask(study: optuna.Study, n_trials: int | None) -> optuna.Trial | None:
    """A new trial, or None once the study has n_trials finished or running ones."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
        optuna.storages.fail_stale_trials(study)      # trials of dead workers (RDB heartbeat), as optimize() does
    if n_trials is not None and finished_count(study, with_running=True) >= n_trials:
        return None
    return study.ask()


def run_one_trial(study: optuna.Study, spec: TuningSpec, pool: SimPool, trial: optuna.Trial,
                  guard: Interruptible | None = None) -> TrialState:
    """Evaluate an asked trial and tell the result. Ctrl-C during the evaluation fails it (redone on a rerun)."""
    guard = guard or Interruptible()
    try:
        trial.set_user_attr("worker", f"{socket.gethostname()}:{os.getpid()}")
        params = suggest(trial, spec)
        try:
            # The heartbeat study.optimize would keep (RDB storages only; a no-op otherwise), for ask/tell.
            with get_heartbeat_thread(trial._trial_id, study._storage):
                intermediate: list[tuple[int, float]] = []
                with guard:
                    ev = evaluate_mapping(spec, spec.mapping_data(params), pool,
                                          progress=lambda k, v: intermediate.append((k, v)))
                for k, v in intermediate:
                    trial.report(v, k)
        except Hopeless as why:
            trial.set_user_attr("pruned", str(why))
            trial.set_user_attr("constraints", [PRUNED_VIOLATION] * len(constraint_names(spec)))
            study.tell(trial, state=TrialState.PRUNED)
            return TrialState.PRUNED
        for key, value in ev.attrs().items():
            trial.set_user_attr(key, value)
        trial.set_user_attr("constraints", ev.constraints(spec))
        study.tell(trial, ev.speed_worst_mps)
        return TrialState.COMPLETE
    except BaseException:
        study.tell(trial, state=TrialState.FAIL)
        raise


def finished_count(study: optuna.Study, with_running: bool = False) -> int:
    states = FINISHED + ((TrialState.RUNNING,) if with_running else ())
    return len(study.get_trials(deepcopy=False, states=states))


def load_spec(tuning_file: str, frequency_hz: float | None = None, midpoints: bool = False) -> TuningSpec:
    """The tuning file's spec, or its slice at one frequency (``--frequency``, ``--midpoints``)."""
    spec = load_tuning_spec(tuning_file)
    return spec if frequency_hz is None else spec.at_frequency(frequency_hz, midpoints)


def worker_main(tuning_file: str, location: str, study_name: str, n_trials: int | None, deadline: float | None,
                seed: int | None, ask_lock: Any = None, frequency_hz: float | None = None,
                midpoints: bool = False) -> int:
    """One worker process: trials until the study has n_trials finished ones, the deadline, or Ctrl-C.

    ``ask_lock`` (shared by the workers of one command) makes count-then-ask atomic among them, so they stop at
    exactly n_trials; workers of other commands or machines on the same study may each add one more.
    """
    import time
    guard = Interruptible()
    guard.install()
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    spec = load_spec(tuning_file, frequency_hz, midpoints)
    study = create_or_load(spec, location, study_name, seed)
    pool = SimPool(spec.profile)
    try:
        while not guard.stopped:
            if deadline is not None and time.time() >= deadline:
                break
            with ask_lock if ask_lock is not None else contextlib.nullcontext():
                trial = ask(study, n_trials)
            if trial is None:
                break
            run_one_trial(study, spec, pool, trial, guard)
    except KeyboardInterrupt:
        pass
    finally:
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        pool.close()
    return 130 if guard.stopped else 0


def worker_process(*args: Any) -> None:
    """multiprocessing target: `worker_main` with its result as the exit code."""
    sys.exit(worker_main(*args))


def feasible(trial: FrozenTrial) -> bool:
    return trial.state == TrialState.COMPLETE and all(c <= 0.0 for c in constraints_of(trial))


def violation(trial: FrozenTrial) -> float:
    return sum(max(0.0, c) for c in constraints_of(trial))


def best_trial(study: optuna.Study) -> FrozenTrial | None:
    """The feasible trial with the highest value; with none feasible, the complete one closest to feasible."""
    done = study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
    ok = [t for t in done if feasible(t)]
    if ok:
        return max(ok, key=lambda t: t.value if t.value is not None else -math.inf)
    return min(done, key=lambda t: (violation(t), -(t.value if t.value is not None else -math.inf)), default=None)
