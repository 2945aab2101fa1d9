"""Fixtures: a daemon of one test, and one shared by the tests that only add their own jobs and
runs (harness.py starts them)."""

from __future__ import annotations

from pathlib import Path
from typing import Iterator

import pytest

import meniscus
from harness import Daemon


@pytest.fixture
def started_daemon(tmp_path: Path) -> Iterator[Daemon]:
    """A daemon of this test alone."""
    daemon = Daemon(tmp_path)
    daemon.start()
    yield daemon
    daemon.kill_hard()


@pytest.fixture(scope="session")
def shared_daemon(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Daemon]:
    """One daemon for the tests that only add jobs and runs of their own (with a low particle
    limit, so that a limit can be exceeded cheaply)."""
    daemon = Daemon(tmp_path_factory.mktemp("meniscusd"), ("--max-particles", "2000"))
    daemon.start()
    yield daemon
    daemon.kill_hard()


@pytest.fixture
def client(shared_daemon: Daemon) -> Iterator[meniscus.Client]:
    with shared_daemon.client() as connected:
        yield connected
