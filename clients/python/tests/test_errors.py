"""Bad arguments raise an exception that names the field (and carries the daemon's code)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

import meniscus
from harness import EXAMPLE_CELL, EXAMPLE_SAMPLE, free_port, tiny_scene


def test_unknown_scene_field_is_named_before_sending(client: meniscus.Client) -> None:
    scene = tiny_scene()
    scene["grains"]["cont"] = 100
    with pytest.raises(meniscus.InputError) as raised:
        client.submit(scene)
    assert raised.value.field == "grains.cont"
    assert raised.value.code == "INVALID_ARGUMENT"


def test_scene_file_with_a_repeated_key_is_refused(client: meniscus.Client,
                                                   tmp_path: Path) -> None:
    path = tmp_path / "twice.json"
    path.write_text('{"name": "a", "name": "b"}')
    with pytest.raises(meniscus.InputError) as raised:
        client.submit(path)
    assert raised.value.field == "name"
    with pytest.raises(meniscus.InputError) as raised:
        client.submit(tmp_path / "missing.json")
    assert raised.value.field == "scene"


def test_scene_the_daemon_refuses_names_the_field(client: meniscus.Client) -> None:
    scene = tiny_scene()
    scene["grains"]["diameter_m"] = -1.0
    with pytest.raises(meniscus.RequestError) as raised:
        client.submit(scene)
    assert raised.value.code == "INVALID_ARGUMENT"
    assert raised.value.field == "grains.diameter_m"


def test_limit_is_named(client: meniscus.Client) -> None:
    scene = tiny_scene()
    scene["grains"]["count"] = 5000  # the shared daemon allows 2000
    with pytest.raises(meniscus.RequestError) as raised:
        client.submit(scene)
    assert raised.value.code == "LIMIT_EXCEEDED"
    assert raised.value.field == "max_particles"


def test_unknown_job_and_unfinished_result(client: meniscus.Client) -> None:
    with pytest.raises(meniscus.RequestError) as raised:
        client.job(999999)
    assert raised.value.code == "NOT_FOUND"
    job = client.submit(tiny_scene(strain=200.0))
    try:
        with pytest.raises(meniscus.RequestError) as raised:
            job.result()
        assert raised.value.code == "NOT_READY"
    finally:
        job.cancel()


def test_bad_job_state_is_named(client: meniscus.Client) -> None:
    with pytest.raises(meniscus.InputError) as raised:
        client.jobs(state="finished")
    assert raised.value.field == "state"


def test_bad_cell_is_refused_with_its_field(client: meniscus.Client) -> None:
    cell = json.loads(EXAMPLE_CELL.read_text())
    cell["outer_radius_m"] = cell["inner_radius_m"] / 2
    with pytest.raises(meniscus.RequestError) as raised:
        client.open_run("python", cell, EXAMPLE_SAMPLE)
    assert raised.value.code == "INVALID_ARGUMENT"
    assert "outer_radius_m" in raised.value.field


def test_bad_samples_are_named_and_not_added(client: meniscus.Client) -> None:
    run = client.open_run([{"label": "Torque", "unit": "mN·m", "channel": "torque"}],
                          EXAMPLE_CELL, EXAMPLE_SAMPLE)
    good = {"time_s": 0.5, "torque_nm": 4e-3, "normal_force_n": 2.9, "gap_m": 9.7e-3,
            "rotation_rad_s": 0.05, "deflection_angle_rad": 0.026, "original": [4.0]}
    without_torque = {k: v for k, v in good.items() if k != "torque_nm"}
    with pytest.raises(meniscus.InputError) as raised:
        run.append([good, without_torque])
    assert raised.value.field == "torque_nm"
    with pytest.raises(meniscus.InputError) as raised:
        run.append({**good, "torque": 1.0})
    assert raised.value.field == "torque"
    with pytest.raises(meniscus.InputError) as raised:
        run.append({**good, "gap_m": float("nan")})
    assert raised.value.field == "gap_m"
    assert run.samples_written == 0
    assert run.append(good, block="step 1") == 1
    run.append(good, block="step 2")
    with pytest.raises(meniscus.InputError) as raised:
        run.append(good, block="step 1")
    assert raised.value.field == "block"
    steady = run.finish()
    assert run.snapshot["points"] == 2 and run.snapshot["format"] == "python"
    assert [b["name"] for b in steady["blocks"]] == ["step 1", "step 2"]


def test_unreachable_daemon_raises_bus_error() -> None:
    client = meniscus.Client(api=f"tcp://127.0.0.1:{free_port()}", timeout=0.2, attempts=2)
    with pytest.raises(meniscus.BusError) as raised:
        client.ping()
    assert raised.value.code == "UNAVAILABLE"
    client.close()
