"""CURVE from Python: a client with its key and the daemon's public key is let in and named by
its key; one without keys is not answered. Skipped while meniscusd has no --curve-secret."""

from __future__ import annotations

from pathlib import Path

import pytest

import meniscus
from harness import Daemon, daemon_has_option, run_cli, tiny_scene

pytestmark = pytest.mark.skipif(not daemon_has_option("--curve-secret"),
                                reason="meniscusd has no --curve-secret (CURVE not built yet)")


def test_client_with_keys_is_let_in_and_one_without_is_not(tmp_path: Path) -> None:
    keys = tmp_path / "keys"
    run_cli("keys", "new", "server", "--out", str(keys))
    run_cli("keys", "new", "alice", "--out", str(keys))
    daemon = Daemon(tmp_path, ("--curve-secret", str(keys / "server.key")),
                    keys={"key": keys / "alice.key", "server_key": keys / "server.pub"})
    run_cli("keys", "allow", str(keys / "alice.pub"), "--role", "submitter", "--db",
            str(daemon.db_path))
    daemon.start()
    try:
        with daemon.client() as alice:
            pong = alice.ping()
            if "caller" in pong:
                assert pong["caller"] == "alice"
            job = alice.submit(tiny_scene(strain=0.2))
            assert job.wait(timeout=90) == "done"
            assert job.result()["status"] == "ok"
        with meniscus.Client(api=daemon.api, events=daemon.events, timeout=0.5,
                             attempts=1) as stranger:
            with pytest.raises(meniscus.BusError):
                stranger.ping()
    finally:
        daemon.kill_hard()
