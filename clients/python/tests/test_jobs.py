"""Simulation jobs from Python against a real daemon, each checked against what the CLI prints."""

from __future__ import annotations

import io
import json
import math

import pandas as pd

import meniscus
from harness import REPO, TINY_SCENE, Daemon, run_cli, tiny_scene

JOB_PATIENCE_S = 90.0


def same(a: object, b: object) -> bool:
    """Equal, NaN equal to NaN (the CLI's JSON writes NaN as a string the client reads back)."""
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    if isinstance(a, float) and isinstance(b, str):
        return math.isnan(a) and b == "NaN"
    return a == b


def test_submit_watch_result_equals_the_cli_json(shared_daemon: Daemon,
                                                 client: meniscus.Client) -> None:
    job = client.submit(TINY_SCENE, name="python tiny", tags=["python"])
    assert job.snapshot["state"] in ("queued", "running")
    assert job.snapshot["name"] == "python tiny"
    progress = list(job.watch(timeout=JOB_PATIENCE_S))
    assert job.snapshot["state"] == "done", job.snapshot
    assert progress, "no progress event in the seconds the job ran"
    for event in progress:
        assert event["job_id"] == job.id
        assert event["phase"] in ("preparation", "shear")
        assert 0 <= event["progress_fraction"] <= 1
    summary = job.result()
    printed = json.loads(
        run_cli("result", str(job.id), "--json", "--api", shared_daemon.api).stdout)
    assert same(summary, printed)
    assert summary["status"] == "ok"
    assert summary["reduced_pressure"] is None  # dry: null, as in summary.json
    assert [j.id for j in client.jobs(tag="python")] == [job.id]
    assert job.id in [j.id for j in client.jobs(state="done")]


def test_series_equals_the_cli_csv(shared_daemon: Daemon, client: meniscus.Client) -> None:
    job = client.submit(tiny_scene())
    assert job.wait(timeout=JOB_PATIENCE_S) == "done"
    for max_points in (0, 7):
        frame = job.series(max_points=max_points)
        args = ["result", str(job.id), "--csv", "--api", shared_daemon.api]
        if max_points:
            args += ["--max-points", str(max_points)]
        printed = pd.read_csv(io.StringIO(run_cli(*args).stdout))
        assert list(frame.columns) == list(printed.columns)
        assert "normal_stress_pa" in frame.columns and "time_s" in frame.columns
        assert len(frame) == len(printed) > 0
        if max_points:
            assert len(frame) <= max_points
        # The CSV prints 10 significant digits.
        pd.testing.assert_frame_equal(frame.reset_index(drop=True), printed, check_exact=False,
                                      rtol=1e-9, atol=0)
    assert frame.index.name == "seq"


def test_cancel_and_jobs_by_state(client: meniscus.Client) -> None:
    job = client.submit(tiny_scene(strain=200.0), name="long")
    cancelled = client.cancel(job)
    assert cancelled["id"] == job.id
    assert job.wait(timeout=JOB_PATIENCE_S) == "cancelled"
    assert job.id in [j.id for j in client.jobs(state=["cancelled", "failed"])]
    assert job.id not in [j.id for j in client.jobs(state="done")]


def test_quote_equals_the_cli_json(shared_daemon: Daemon, client: meniscus.Client) -> None:
    scene = REPO / "examples" / "scenes" / "dry-accuracy.json"
    printed = json.loads(run_cli("submit", str(scene), "--quote", "--daemon-model", "--json",
                                 "--api", shared_daemon.api).stdout)
    assert same(client.quote(scene), printed)


def test_ping(client: meniscus.Client) -> None:
    pong = client.ping()
    assert pong["workers"] == 1
    assert pong["version"]
