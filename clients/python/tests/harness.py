"""The real meniscusd on loopback for the Python client's tests, as tests/integration's harness
(daemon_harness.cpp) starts it: free ports on 127.0.0.1, a temporary database, --workers 1,
--calibrate off; start waits for a Ping, stop is SIGTERM, kill is SIGKILL. Every wait is bounded.
The binaries come from $MENISCUS_BUILD_DIR (ctest sets it), else the checkout's build/."""

from __future__ import annotations

import json
import os
import signal
import socket
import sqlite3
import subprocess
import time
from pathlib import Path
from typing import Any, Optional

import meniscus

REPO = Path(__file__).resolve().parents[3]
BUILD = Path(os.environ.get("MENISCUS_BUILD_DIR", REPO / "build"))
MENISCUSD = BUILD / "services" / "meniscusd" / "meniscusd"
MENISCUS_CLI = BUILD / "clients" / "meniscus" / "meniscus"
TINY_SCENE = REPO / "tests" / "integration" / "daemon" / "data" / "tiny-dry.json"
EXAMPLE_LOG = REPO / "examples" / "rheometer" / "annular-ps500-eps0.03.csv"
EXAMPLE_CELL = REPO / "examples" / "cells" / "navier-annular.json"
EXAMPLE_SAMPLE = REPO / "examples" / "samples" / "ps500-silicone-eps0.03.json"
START_PATIENCE_S = 20.0
CLI_PATIENCE_S = 120.0


def free_port() -> int:
    """A TCP port on 127.0.0.1 that nothing listened on a moment ago."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


class Daemon:
    """meniscusd on two free loopback ports with its database and log in ``folder``."""

    def __init__(self, folder: Path, extra_args: tuple[str, ...] = (),
                 keys: Optional[dict[str, Path]] = None) -> None:
        self.folder = folder
        self.extra_args = extra_args
        self.keys = keys or {}  # key and server_key of every client() of this daemon
        self.api_port = free_port()
        self.events_port = free_port()
        while self.events_port == self.api_port:
            self.events_port = free_port()
        self.process: Optional[subprocess.Popen[bytes]] = None

    @property
    def api(self) -> str:
        return f"tcp://127.0.0.1:{self.api_port}"

    @property
    def events(self) -> str:
        return f"tcp://127.0.0.1:{self.events_port}"

    @property
    def db_path(self) -> Path:
        return self.folder / "meniscus.db"

    @property
    def log(self) -> str:
        path = self.folder / "meniscusd.log"
        return path.read_text(errors="replace") if path.exists() else ""

    def client(self, **options: Any) -> meniscus.Client:
        return meniscus.Client(api=self.api, events=self.events, **{**self.keys, **options})

    def start(self) -> None:
        """Starts the binary and returns once it answers a Ping."""
        args = [str(MENISCUSD), "--db", str(self.db_path), "--api", self.api, "--events",
                self.events, "--workers", "1", "--log-level", "debug", "--calibrate", "off",
                *self.extra_args]
        with open(self.folder / "meniscusd.log", "ab") as log:
            self.process = subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT)
        probe = self.client(timeout=0.2, attempts=1)
        try:
            deadline = time.monotonic() + START_PATIENCE_S
            while time.monotonic() < deadline:
                if self.process.poll() is not None:
                    raise RuntimeError(f"meniscusd exited at start:\n{self.log}")
                try:
                    probe.ping()
                    return
                except meniscus.BusError:
                    pass
            raise RuntimeError(
                f"meniscusd did not answer within {START_PATIENCE_S:g} s:\n{self.log}")
        finally:
            probe.close()

    def terminate(self) -> int:
        """SIGTERM, then waits; returns the exit code."""
        assert self.process is not None
        self.process.send_signal(signal.SIGTERM)
        try:
            return self.process.wait(timeout=30)
        except subprocess.TimeoutExpired:
            self.kill_hard()
            return -1

    def kill_hard(self) -> None:
        """SIGKILL, then reaps it."""
        if self.process is not None and self.process.poll() is None:
            self.process.kill()
            self.process.wait(timeout=30)

    def count(self, sql: str) -> int:
        """The first column of the first row of ``sql`` on the database (read-only)."""
        with sqlite3.connect(f"file:{self.db_path}?mode=ro", uri=True, timeout=10) as db:
            return int(db.execute(sql).fetchone()[0])


def run_cli(*args: str) -> subprocess.CompletedProcess[str]:
    """Runs the meniscus CLI with these arguments; fails the test when it fails."""
    done = subprocess.run([str(MENISCUS_CLI), *args], capture_output=True, text=True,
                          timeout=CLI_PATIENCE_S)
    assert done.returncode == 0, f"meniscus {' '.join(args)}: {done.stderr}"
    return done


def tiny_scene(**run: Any) -> dict[str, Any]:
    """The tiny dry scene of the daemon tests (a few seconds of work), ``run`` fields replaced."""
    scene = json.loads(TINY_SCENE.read_text())
    scene["run"].update(run)
    return scene


def daemon_has_option(option: str) -> bool:
    """Whether ``meniscusd --help`` lists ``option``."""
    shown = subprocess.run([str(MENISCUSD), "--help"], capture_output=True, text=True, timeout=30)
    return option in shown.stdout + shown.stderr
