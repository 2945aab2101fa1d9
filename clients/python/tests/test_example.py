"""The example script end to end on tiny wet scenes: three states submitted and waited for, the
figure written beside an acquired experiment run."""

from __future__ import annotations

import json
import statistics
import subprocess
import sys
from pathlib import Path

import pytest
from google.protobuf import json_format

from harness import EXAMPLE_CELL, EXAMPLE_LOG, EXAMPLE_SAMPLE, REPO, Daemon, run_cli, tiny_scene
from meniscus._messages import message_dict
from meniscus.v1 import twin_pb2

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "wet_states_vs_experiment.py"


def test_example_plots_three_wet_states_beside_a_run(started_daemon: Daemon,
                                                     tmp_path: Path) -> None:
    run_id = run_cli("acquire", str(EXAMPLE_LOG), "--cell", str(EXAMPLE_CELL), "--sample",
                     str(EXAMPLE_SAMPLE), "--api", started_daemon.api, "--outbox",
                     str(tmp_path / "outbox")).stdout.strip()
    wet = json.loads((REPO / "examples" / "scenes" / "wet-quick.json").read_text())
    scene = tiny_scene()
    scene["effects"] = wet["effects"]
    scene["shear"] = {"inertial_number": 0.05, "reduced_pressure": 1.0}
    (tmp_path / "tiny-wet.json").write_text(json.dumps(scene))
    figure = tmp_path / "mu_eff_vs_I.png"
    done = subprocess.run(
        [sys.executable, str(EXAMPLE), "--api", started_daemon.api, "--events",
         started_daemon.events, "--run", run_id, "--scene", str(tmp_path / "tiny-wet.json"),
         "--inertial-numbers", "0.034,0.1,0.2", "--out", str(figure)],
        capture_output=True, text=True, timeout=180)
    assert done.returncode == 0, done.stderr
    assert f"{figure}: 3 simulations, 7 experiment steady states" in done.stdout
    assert figure.read_bytes().startswith(b"\x89PNG")
    with started_daemon.client() as client:
        jobs = client.jobs(tag="python-example")
        blocks = client.steady(int(run_id))["blocks"]
        summaries = [job.result() for job in jobs]
        compared = client.compare(int(run_id))
    # Every state at the run's P*, not at the base scene's 1.0.
    pstar = statistics.fmean(b["steady"]["reduced_pressure"] for b in blocks)
    assert sorted(s["inertial_number"] for s in summaries) == pytest.approx([0.034, 0.1, 0.2])
    assert [s["reduced_pressure"] for s in summaries] == pytest.approx([pstar] * 3)
    # The simulations at the I of two blocks are compared with them, as `meniscus compare` says
    # (whose JSON writes 64-bit integers as strings).
    printed = json.loads(run_cli("compare", run_id, "--json", "--api", started_daemon.api).stdout)
    assert len(compared) >= 2
    assert compared == [message_dict(json_format.ParseDict(c, twin_pb2.Comparison()))
                        for c in printed]
    assert compared[0]["run_id"] == int(run_id) and isinstance(compared[0]["comparison_id"], int)
