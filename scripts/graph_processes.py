"""Start the workspace's executables exactly as `ros2 run PKG EXE` finds them, and stop them cleanly.

`ros2 run` looks the package up in the ament index (AMENT_PREFIX_PATH), then runs `<prefix>/lib/<pkg>/<exe>`.
We do the same with ament_index_python, so a test proves the installed executable, not a module import.
"""
from __future__ import annotations

import os
import signal
import subprocess
import threading
import time
from pathlib import Path
from typing import Callable, Iterable, Optional

from ament_index_python.packages import get_package_prefix


def executable_path(package: str, executable: str) -> Path:
    """Path of `executable` in `package`, resolved like `ros2 run` (ament index -> <prefix>/lib/<pkg>/)."""
    path = Path(get_package_prefix(package)) / "lib" / package / executable
    if not path.is_file() or not os.access(path, os.X_OK):
        raise FileNotFoundError(f"ros2 run would not find {package} {executable}: no executable at {path}")
    return path


def ros_env(extra: Optional[dict] = None) -> dict:
    """The test process's environment with the network rule enforced (DDS stays on this machine)."""
    env = dict(os.environ)
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    env.setdefault("ROS_DOMAIN_ID", "42")
    env["PYTHONUNBUFFERED"] = "1"
    # Keep each node's log lines on stdout/stderr, with no colour codes, so tests can read them.
    env.setdefault("RCUTILS_COLORIZED_OUTPUT", "0")
    env.setdefault("RCUTILS_LOGGING_BUFFERED_STREAM", "0")
    if extra:
        env.update({k: str(v) for k, v in extra.items()})
    return env


class NodeProcess:
    """A running executable in its own process group; its output is collected line by line."""

    def __init__(self, package: str, executable: str, args: Iterable[str] = (),
                 env: Optional[dict] = None, cwd: Optional[str] = None, prefix: Iterable[str] = ()) -> None:
        self.package = package
        self.executable = executable
        # prefix: a command that execs the node (e.g. setpriv with fewer capabilities), so the pid stays the node's
        self.command = [*map(str, prefix), str(executable_path(package, executable)), *map(str, args)]
        self._lines: list[str] = []
        self._cond = threading.Condition()
        self.proc = subprocess.Popen(
            self.command, env=ros_env(env), cwd=cwd, stdin=subprocess.DEVNULL,
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, bufsize=1,
            start_new_session=True)
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()

    def _read(self) -> None:
        assert self.proc.stdout is not None
        for line in self.proc.stdout:
            with self._cond:
                self._lines.append(line.rstrip("\n"))
                self._cond.notify_all()
        with self._cond:
            self._cond.notify_all()

    @property
    def output(self) -> str:
        with self._cond:
            return "\n".join(self._lines)

    def wait_for_line(self, predicate: Callable[[str], bool] | str, timeout: float) -> str:
        """Block until a line of output satisfies `predicate` (or contains the string); return that line."""
        check = (lambda s: predicate in s) if isinstance(predicate, str) else predicate
        deadline = time.monotonic() + timeout
        seen = 0
        with self._cond:
            while True:
                for line in self._lines[seen:]:
                    if check(line):
                        return line
                seen = len(self._lines)
                remaining = deadline - time.monotonic()
                if remaining <= 0 or (self.proc.poll() is not None and not self._reader.is_alive()):
                    raise TimeoutError(f"{self.executable}: no matching output line within {timeout} s; "
                                       f"exit={self.proc.poll()}; output:\n{self.output[-4000:]}")
                self._cond.wait(min(remaining, 0.1))

    def alive(self) -> bool:
        return self.proc.poll() is None

    def interrupt(self, timeout: float = 10.0) -> int:
        """Ctrl-C the process group (what a user's terminal does); return the exit code."""
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGINT)
        try:
            return self.proc.wait(timeout)
        except subprocess.TimeoutExpired:
            os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait(5)
            raise
        finally:
            self._reader.join(2)

    def kill(self) -> None:
        if self.proc.poll() is None:
            try:
                os.killpg(self.proc.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            self.proc.wait(5)
        self._reader.join(2)

    def __enter__(self) -> "NodeProcess":
        return self

    def __exit__(self, *exc) -> None:
        if self.proc.poll() is None:
            try:
                self.interrupt()
            except subprocess.TimeoutExpired:
                pass
        self.kill()
