"""A real, throw-away PostgreSQL server for tests: initdb in a temporary folder, 127.0.0.1 on a free port.

PostgreSQL refuses to run as root, so as root the folder belongs to the ``postgres`` system user and every server
command runs through ``runuser -u postgres``; as any other user it runs as that user. The binaries come from
Debian's postgresql-15 package (the Makefile's set-up installs it when missing: scripts/ensure_postgresql.sh).
"""
from __future__ import annotations

import os
import pwd
import shutil
import socket
import subprocess
import tempfile
from pathlib import Path

PG_BIN_DIRS = ("/usr/lib/postgresql/15/bin",)


def postgres_bin() -> Path:
    """The folder of initdb / pg_ctl, or an AssertionError saying how to install them (never a silent skip)."""
    for d in PG_BIN_DIRS:
        if (Path(d) / "initdb").is_file() and (Path(d) / "pg_ctl").is_file():
            return Path(d)
    try:
        listed = subprocess.run(["dpkg", "-L", "postgresql-15"], capture_output=True, text=True).stdout.split()
        initdb = [p for p in listed if p.endswith("/bin/initdb")]
        if initdb:
            return Path(initdb[0]).parent
    except FileNotFoundError:
        pass
    raise AssertionError("PostgreSQL 15 (initdb, pg_ctl) is not installed: run `make build`, whose set-up installs "
                         "Debian's postgresql-15 (scripts/ensure_postgresql.sh), or apt-get install postgresql-15")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class PostgresServer:
    """``with PostgresServer() as pg: pg.url`` -> postgresql://postgres@127.0.0.1:<port>/postgres."""

    def __init__(self) -> None:
        self.bin = postgres_bin()
        self.root = os.geteuid() == 0
        self.dir = Path(tempfile.mkdtemp(prefix="pg_test_"))
        self.port = _free_port()
        self.url = f"postgresql://postgres@127.0.0.1:{self.port}/postgres"

    def _run(self, *cmd: str, timeout: float = 60) -> subprocess.CompletedProcess:
        prefix = ["runuser", "-u", "postgres", "--"] if self.root else []
        return subprocess.run(prefix + list(cmd), capture_output=True, text=True, timeout=timeout, cwd="/")

    def start(self) -> "PostgresServer":
        if self.root:
            pw = pwd.getpwnam("postgres")
            os.chown(self.dir, pw.pw_uid, pw.pw_gid)
        os.chmod(self.dir, 0o700)
        data, sock = self.dir / "data", self.dir / "sock"
        out = self._run(str(self.bin / "initdb"), "-D", str(data), "-U", "postgres", "-A", "trust", "--no-sync")
        assert out.returncode == 0, out.stdout + out.stderr
        out = self._run("mkdir", str(sock))
        assert out.returncode == 0, out.stderr
        opts = f"-p {self.port} -k {sock} -c listen_addresses=127.0.0.1 -c fsync=off"
        out = self._run(str(self.bin / "pg_ctl"), "-D", str(data), "-o", opts, "-l", str(self.dir / "log"),
                        "-w", "-t", "60", "start")
        assert out.returncode == 0, out.stdout + out.stderr + self.log()
        return self

    def log(self) -> str:
        try:
            return (self.dir / "log").read_text()
        except OSError:
            return ""

    def stop(self) -> None:
        if (self.dir / "data" / "postmaster.pid").exists():
            self._run(str(self.bin / "pg_ctl"), "-D", str(self.dir / "data"), "-m", "immediate", "-w", "stop")
        shutil.rmtree(self.dir, ignore_errors=True)

    def __enter__(self) -> "PostgresServer":
        try:
            return self.start()
        except BaseException:
            self.stop()
            raise

    def __exit__(self, *exc: object) -> None:
        self.stop()
