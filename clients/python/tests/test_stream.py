"""Experiment runs streamed from Python: the same steady states as `meniscus acquire` of the same
points, and every point stored once through a daemon killed with SIGKILL mid-stream."""

from __future__ import annotations

import json
import logging
import sqlite3
import threading
from pathlib import Path
from typing import Any, Iterator

import pytest

import meniscus
from harness import EXAMPLE_CELL, EXAMPLE_LOG, EXAMPLE_SAMPLE, Daemon, run_cli

POINTS = 1003  # of the example log, in 7 blocks


def acquire(daemon: Daemon, folder: Path) -> int:
    """`meniscus acquire` of the example log; returns the run id."""
    done = run_cli("acquire", str(EXAMPLE_LOG), "--cell", str(EXAMPLE_CELL), "--sample",
                   str(EXAMPLE_SAMPLE), "--api", daemon.api, "--outbox", str(folder / "outbox"))
    return int(done.stdout)


def stored_points(daemon: Daemon, run_id: int) -> list[tuple[str, list[dict[str, Any]]]]:
    """The run's samples as the daemon stored them (SI), block by block in order."""
    with sqlite3.connect(f"file:{daemon.db_path}?mode=ro", uri=True, timeout=10) as db:
        names = dict(db.execute("SELECT block_index, name FROM run_blocks WHERE run_id = ?",
                                (run_id,)).fetchall())
        rows = db.execute(
            "SELECT block_index, time_s, torque_nm, normal_force_n, gap_m, rotation_rad_s, "
            "deflection_angle_rad, temperature_c, instrument_status, marked_invalid, source_line "
            "FROM raw_samples WHERE run_id = ? ORDER BY seq", (run_id,)).fetchall()
    blocks: list[tuple[str, list[dict[str, Any]]]] = []
    for block, *channels, celsius, status, invalid, line in rows:
        if not blocks or blocks[-1][0] != names[block]:
            blocks.append((names[block], []))
        sample = dict(zip(meniscus.SAMPLE_CHANNELS, channels))
        sample.update(status=status, marked_invalid=bool(invalid), source_line=line)
        if celsius is not None:
            sample["temperature_k"] = celsius + 273.15
        blocks[-1][1].append(sample)
    return blocks


@pytest.fixture(scope="module")
def reference(tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict[str, Any]]:
    """The example log acquired by the CLI: its steady states (`meniscus steady --json`) and its
    stored points, which the tests stream again from Python."""
    folder = tmp_path_factory.mktemp("reference")
    daemon = Daemon(folder)
    daemon.start()
    try:
        run_id = acquire(daemon, folder)
        steady = json.loads(run_cli("steady", str(run_id), "--json", "--api", daemon.api).stdout)
        blocks = stored_points(daemon, run_id)
    finally:
        daemon.kill_hard()
    assert sum(len(samples) for _, samples in blocks) == POINTS
    yield {"steady": steady, "blocks": blocks}


def stream(run: meniscus.Run, blocks: list[tuple[str, list[dict[str, Any]]]],
           chunk: int, after_chunk: Any = None) -> None:
    """Appends every block's samples ``chunk`` at a time, as a live acquisition script would."""
    for name, samples in blocks:
        for start in range(0, len(samples), chunk):
            run.append(samples[start:start + chunk], block=name)
            if after_chunk is not None:
                after_chunk(run)


def flat(values: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    """Nested dicts as one level ("strain_window.from_strain"), for pytest.approx."""
    out: dict[str, Any] = {}
    for key, value in values.items():
        if isinstance(value, dict):
            out.update(flat(value, f"{prefix}{key}."))
        else:
            out[prefix + key] = value
    return out


def expect_same_steady_states(got: dict[str, Any], want: dict[str, Any]) -> None:
    assert len(got["blocks"]) == len(want["blocks"]) == 7
    for mine, theirs in zip(got["blocks"], want["blocks"]):
        assert (mine["block"], mine["name"], mine["note"]) == \
            (theirs["block"], theirs["name"], theirs["note"])
        assert mine["steady"] is not None, mine["note"]
        assert flat(mine["steady"]) == pytest.approx(flat(theirs["steady"]), rel=1e-12, abs=1e-15)


def test_streamed_run_has_the_steady_states_of_acquire(reference: dict[str, Any],
                                                      started_daemon: Daemon) -> None:
    with started_daemon.client() as client:
        with client.open_run("rheocompass", EXAMPLE_CELL, EXAMPLE_SAMPLE, file="from python",
                             operator="tester", batch=200) as run:
            stream(run, reference["blocks"], chunk=25)
        finished = run.snapshot
        shown = client.steady(run)
        listed = client.runs()
        printed_runs = json.loads(run_cli("runs", "--json", "--api", started_daemon.api).stdout)
        printed_steady = json.loads(run_cli("steady", str(run.id), "--json", "--api",
                                            started_daemon.api).stdout)
        series = client.run_series(run)
    assert finished["status"] == "finished" and finished["points"] == POINTS
    assert finished["format"] == "rheocompass" and finished["operator"] == "tester"
    expect_same_steady_states(shown, reference["steady"])
    assert shown == printed_steady
    assert listed == printed_runs
    assert len(series) == POINTS and series["mu_eff"].notna().all()
    assert series["block"].tolist() == sorted(series["block"].tolist())


def test_killed_daemon_mid_stream_stores_every_point_once(
        reference: dict[str, Any], started_daemon: Daemon,
        caplog: pytest.LogCaptureFixture) -> None:
    restarted: list[threading.Thread] = []

    def kill_once_streaming(run: meniscus.Run) -> None:
        # Right after a batch went out, so that it dies in the socket or the transaction.
        if run.samples_written >= 300 and not restarted:
            started_daemon.kill_hard()
            # Down longer than the client's timeout: what was in flight must be resent.
            restarted.append(threading.Timer(1.5, started_daemon.start))
            restarted[0].start()

    caplog.set_level(logging.WARNING, logger="meniscus")
    with started_daemon.client(timeout=0.5) as client:
        run = client.open_run("rheocompass", EXAMPLE_CELL, EXAMPLE_SAMPLE, batch=10, in_flight=3,
                              retry_for=60)
        stream(run, reference["blocks"], chunk=5, after_chunk=kill_once_streaming)
        steady = run.finish()
        restarted[0].join(timeout=30)
    assert any("resending from sample" in r.getMessage() for r in caplog.records), \
        "the kill missed the stream"
    expect_same_steady_states(steady, reference["steady"])
    assert started_daemon.count("SELECT COUNT(*) FROM raw_samples") == POINTS
    assert started_daemon.count("SELECT COUNT(DISTINCT seq) FROM raw_samples") == POINTS
    assert started_daemon.count("SELECT MAX(seq) FROM raw_samples") == POINTS
    assert started_daemon.count("SELECT COUNT(*) FROM derived_samples") == POINTS
    assert started_daemon.count(
        "SELECT COUNT(*) FROM experiment_runs WHERE status = 'finished'") == 1
