"""A simulation job on meniscusd: its progress, its summary and its time series."""

from __future__ import annotations

import time
from typing import TYPE_CHECKING, Any, Iterator, Optional

import pandas as pd

from ._messages import job_dict, message_dict, summary_dict
from .errors import BusError
from .v1 import bus_pb2

if TYPE_CHECKING:
    from .client import Client

# Without an event for this long, ask the daemon directly (PUB may drop events).
_POLL_AFTER_SILENCE_S = 2.0
_FINAL_STATES = {bus_pb2.JOB_STATE_DONE, bus_pb2.JOB_STATE_FAILED, bus_pb2.JOB_STATE_CANCELLED}
# The columns of the series (timeseries.csv), units in their names: SeriesPoint after seq.
SERIES_COLUMNS = tuple(f.name for f in bus_pb2.SeriesPoint.DESCRIPTOR.fields if f.name != "seq")


class Job:
    """A job of the daemon, by id. ``snapshot`` is the job as the call that made this object saw
    it (a dict of the ``Job`` message's fields, ``state`` by its public name)."""

    def __init__(self, client: "Client", job: bus_pb2.Job) -> None:
        self._client = client
        self.id: int = job.id
        self.snapshot: dict[str, Any] = job_dict(job)

    def __repr__(self) -> str:
        return f"Job({self.id}, {self.snapshot.get('name', '')!r}, {self.snapshot['state']})"

    def _get(self) -> bus_pb2.Job:
        request = bus_pb2.Request()
        request.get_job.job_id = self.id
        job = self._client._expect(request, "get_job").job
        self.snapshot = job_dict(job)
        return job

    def get(self) -> dict[str, Any]:
        """The job as the daemon holds it now (state, progress_fraction, strain, attempts, ...)."""
        self._get()
        return self.snapshot

    def state(self) -> str:
        """``"queued"``, ``"running"``, ``"done"``, ``"failed"`` or ``"cancelled"``."""
        return self.get()["state"]

    def watch(self, timeout: Optional[float] = None) -> Iterator[dict[str, Any]]:
        """Yields the job's progress events as they are published (dicts of ``JobProgress``:
        phase, step, strain, target_strain, steps_per_s, eta_s, mu_eff, solid_fraction,
        progress_fraction) and returns once the job is done, failed or cancelled. Events may be
        dropped under load; the job's state is then asked directly, so the end is never missed.
        Raises BusError when ``timeout`` seconds pass first."""
        deadline = None if timeout is None else time.monotonic() + timeout
        events = self._client._event_stream()
        try:
            # Subscribed before the first look at the job, so nothing in between is missed.
            events.subscribe(f"job/{self.id}/")
            job = self._get()
            last_heard = time.monotonic()
            while job.state not in _FINAL_STATES:
                if deadline is not None and time.monotonic() > deadline:
                    raise BusError(f"job {self.id} is still {self.snapshot['state']} after "
                                   f"{timeout:g} s")
                got = events.receive(0.5)
                event = got[1] if got else None
                if event is not None and event.HasField("job_progress"):
                    last_heard = time.monotonic()
                    yield message_dict(event.job_progress)
                elif event is not None and event.HasField("job_done"):
                    job = self._get()  # the stored outcome is the authority
                    last_heard = time.monotonic()
                elif time.monotonic() - last_heard >= _POLL_AFTER_SILENCE_S:
                    job = self._get()
                    last_heard = time.monotonic()
        finally:
            events.close()

    def wait(self, timeout: Optional[float] = None) -> str:
        """Blocks until the job ends and returns its final state (see ``watch``)."""
        for _ in self.watch(timeout):
            pass
        return self.snapshot["state"]

    def result(self) -> dict[str, Any]:
        """The summary of a done job, as ``meniscus result --json`` prints it (summary.json:
        mu_eff, mu_eff_err, solid_fraction, ..., reduced_pressure None when dry). Raises
        RequestError with code NOT_READY while the job has no result."""
        request = bus_pb2.Request()
        request.get_result.job_id = self.id
        return summary_dict(self._client._expect(request, "get_result").summary)

    def series(self, max_points: int = 0) -> pd.DataFrame:
        """The time series of a done job as ``meniscus result --csv`` prints it: one row per
        sample, columns strain, time_s, mu_eff, solid_fraction, coordination, normal_stress_pa,
        shear_stress_pa, cell_height_m, kinetic_energy_j, max_overlap_over_d (SI units, the unit
        in each name), indexed by ``seq``, the row's index in the full series. ``max_points``
        thins it to at most that many rows (0: all)."""
        request = bus_pb2.Request()
        request.get_result.job_id = self.id
        request.get_result.include_series = True
        request.get_result.max_points = max_points
        points = self._client._expect(request, "get_result").series
        frame = pd.DataFrame({name: [getattr(p, name) for p in points] for name in SERIES_COLUMNS},
                             index=pd.Index([p.seq for p in points], name="seq"), dtype="float64")
        return frame

    def cancel(self) -> dict[str, Any]:
        """Cancels the job (a running one stops at its next check) and returns it as it stands."""
        return self._client.cancel(self.id)
