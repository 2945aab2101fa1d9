#!/usr/bin/env python3
"""Submits three wet states to meniscusd, waits for them, and plots mu_eff against the inertial
number I beside the steady states of an experiment run the daemon holds.

    python3 wet_states_vs_experiment.py --api tcp://127.0.0.1:5570 --run 1 --out mu_eff_vs_I.png

The simulations are the base scene (default: examples/scenes/wet-quick.json) at each
--inertial-numbers value and at the run's reduced pressure P* (the mean of its blocks), so that
both curves belong to the same state; the run must be there first (`meniscus acquire`, or
``Client.open_run`` from a script).
"""

from __future__ import annotations

import argparse
import copy
import json
import statistics
import sys
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")  # a file, no display needed
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)

import meniscus  # noqa: E402

DEFAULT_SCENE = Path(__file__).resolve().parents[3] / "examples" / "scenes" / "wet-quick.json"


def arguments() -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--api", default="tcp://127.0.0.1:5570", help="meniscusd's --api")
    parser.add_argument("--events", help="meniscusd's --events (default: --api's port + 1)")
    parser.add_argument("--run", type=int, help="experiment run id (default: the newest finished)")
    parser.add_argument("--scene", type=Path, default=DEFAULT_SCENE, help="base wet scene")
    parser.add_argument("--inertial-numbers", default="0.02,0.05,0.1",
                        help="the three states' I, comma-separated")
    parser.add_argument("--out", type=Path, default=Path("mu_eff_vs_I.png"), help="the figure")
    return parser.parse_args()


def experiment_run(client: meniscus.Client, run_id: int | None) -> dict[str, Any]:
    """The run's steady states (`meniscus steady --json`); the newest finished run's by default."""
    if run_id is None:
        finished = [r for r in client.runs() if r["status"] == "finished" and r["steady_states"]]
        if not finished:
            sys.exit("no finished experiment run with steady states: acquire one first")
        run_id = finished[0]["id"]
    return client.steady(run_id)


def wet_state(base: dict[str, Any], label: str, inertial_number: float,
              reduced_pressure: float | None) -> dict[str, Any]:
    """The base scene at this I, and at this P* unless the run is dry."""
    scene = copy.deepcopy(base)
    shear = scene.setdefault("shear", {})
    shear["inertial_number"] = inertial_number
    if reduced_pressure is not None:
        shear.pop("normal_stress_pa", None)
        shear["reduced_pressure"] = reduced_pressure
    at_pstar = f", P* = {reduced_pressure:.3g}" if reduced_pressure is not None else ""
    scene["name"] = f"{label} at I = {inertial_number:g}{at_pstar}"
    return scene


def main() -> None:
    args = arguments()
    with meniscus.Client(api=args.api, events=args.events) as client:
        run = experiment_run(client, args.run)
        measured = [b["steady"] for b in run["blocks"] if b["steady"] is not None]
        wet = [s["reduced_pressure"] for s in measured if s["reduced_pressure"] is not None]
        pstar = statistics.fmean(wet) if wet else None
        print(f"run {run['run']} ({run['file']}): {len(measured)} steady states"
              + (f", P* = {pstar:.3g}" if pstar is not None else ", dry"))

        base = json.loads(args.scene.read_text())
        states = [float(i) for i in args.inertial_numbers.split(",")]
        jobs = [client.submit(wet_state(base, args.scene.stem, i, pstar), tags=["python-example"])
                for i in states]
        for job in jobs:
            print(f"job {job.id}: {job.snapshot['name']}")
            for progress in job.watch():
                print(f"  {progress['phase']:<11} strain {progress['strain']:.3g} / "
                      f"{progress['target_strain']:.3g}, mu_eff {progress['mu_eff']:.3f}",
                      end="\r", flush=True)
            print(f"\n  {job.snapshot['state']}")
        results = [job.result() for job in jobs if job.snapshot["state"] == "done"]

    figure, axes = plt.subplots(figsize=(6, 4.5))
    axes.errorbar([s["inertial_number"] for s in measured], [s["mu_eff"] for s in measured],
                  yerr=[s["mu_eff_std"] for s in measured], fmt="o", capsize=3,
                  label=f"experiment, run {run['run']} (± std)")
    axes.errorbar([r["inertial_number"] for r in results], [r["mu_eff"] for r in results],
                  yerr=[r["mu_eff_err"] for r in results], fmt="s-", capsize=3,
                  label="simulation (± standard error)")
    axes.set_xscale("log")
    axes.set_xlabel("inertial number I")
    axes.set_ylabel("effective friction mu_eff")
    title = f"P* = {pstar:.3g}" if pstar is not None else "dry"
    axes.set_title(f"mu_eff(I), {title}")
    axes.legend()
    figure.tight_layout()
    figure.savefig(args.out, dpi=120)
    print(f"{args.out}: {len(results)} simulations, {len(measured)} experiment steady states")


if __name__ == "__main__":
    main()
