"""The client of meniscusd: jobs, experiment runs, steady states, comparisons and quotes."""

from __future__ import annotations

import os
import time
from typing import Any, Iterable, Optional, Sequence, Union

import pandas as pd
import zmq

from ._messages import (JsonInput, job_state_value, json_text, message_dict, parse_message,
                        quote_dict, run_dict, steady_dict)
from ._wire import (DEFAULT_API, EventStream, Pipeline, RequestChannel, default_client_name,
                    events_endpoint_for)
from .errors import BusError, InputError, RequestError
from .job import Job
from .keys import PathLike, client_keys
from .run import Run, StreamOptions
from .v1 import bus_pb2

JobRef = Union[int, Job]
RunRef = Union[int, Run]
# A column of the instrument's table: a label, or a dict of RunColumn's fields (label, unit,
# channel, si_unit).
Column = Union[str, dict[str, str]]
_RETRY_PAUSE_S = 0.3


def _job_id(job: JobRef) -> int:
    return job.id if isinstance(job, Job) else int(job)


def _run_id(run: RunRef) -> int:
    return run.id if isinstance(run, Run) else int(run)


def _column(spec: Column) -> bus_pb2.RunColumn:
    if isinstance(spec, str):
        return bus_pb2.RunColumn(label=spec)
    try:
        return bus_pb2.RunColumn(**spec)
    except (TypeError, ValueError) as e:
        raise InputError("columns",
                         f"{spec!r}: {e} (keys: label, unit, channel, si_unit)") from None


class Client:
    """A connection to meniscusd.

    Args:
        api: the daemon's request endpoint (``meniscusd --api``).
        events: its event endpoint (``--events``); default: ``api`` with the next port.
        key: this client's CURVE secret key file (NAME.key, from ``meniscus keys new``);
            default $MENISCUS_KEY. With ``server_key``, the connection is authenticated and
            encrypted (a daemon started with ``--curve-secret``); with neither, plain text.
        server_key: the daemon's public key file (SERVER.pub); default $MENISCUS_SERVER_KEY.
        timeout: seconds to wait for each reply.
        attempts: how many times a request is sent before BusError (each request is
            idempotent, so a resend is safe).
        client_name: who is asking (default ``user@host``); with CURVE the daemon uses the
            key's name instead.
    """

    def __init__(self, api: str = DEFAULT_API, events: Optional[str] = None,
                 key: Optional[PathLike] = None, server_key: Optional[PathLike] = None,
                 timeout: float = 5.0, attempts: int = 3,
                 client_name: Optional[str] = None) -> None:
        if timeout <= 0:
            raise InputError("timeout", f"must be positive, not {timeout!r}")
        self.api = api
        self.events = events or events_endpoint_for(api)
        self.timeout = timeout
        self._curve = client_keys(key, server_key)
        self._context = zmq.Context()
        self._client_name = client_name or default_client_name()
        self._channel = RequestChannel(self._context, api, timeout, attempts, self._client_name,
                                       self._curve)

    def __enter__(self) -> "Client":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def close(self) -> None:
        """Closes the sockets (runs and jobs of this client can no longer be used)."""
        self._channel.reset()
        self._context.destroy(linger=0)

    # -- plumbing shared with Job and Run ---------------------------------------------------

    @staticmethod
    def _request_error(error: bus_pb2.Error) -> RequestError:
        return RequestError(bus_pb2.Error.Code.Name(error.code), error.message, error.field)

    def _expect(self, request: bus_pb2.Request, body: str) -> Any:
        """Sends ``request``; returns the reply's ``body``; RequestError for an Error."""
        reply = self._channel.call(request)
        if reply.HasField("error"):
            raise self._request_error(reply.error)
        if reply.WhichOneof("body") != body:
            raise BusError(f"unexpected reply from {self.api} ({reply.WhichOneof('body')}, "
                           f"expected {body})")
        return getattr(reply, body)

    def _call_through_restarts(self, request: bus_pb2.Request, retry_for_s: float) -> bus_pb2.Reply:
        """Sends ``request`` (with one request_id, so resends are idempotent) until it is
        answered, through timeouts and UNAVAILABLE (a daemon shutting down or restarting), for
        at most ``retry_for_s`` seconds."""
        give_up = time.monotonic() + retry_for_s
        while True:
            try:
                reply = self._channel.call(request)
                if not reply.HasField("error"):
                    return reply
                if reply.error.code != bus_pb2.Error.UNAVAILABLE:
                    raise self._request_error(reply.error)
            except BusError:
                if time.monotonic() > give_up:
                    raise
            if time.monotonic() > give_up:
                raise BusError(f"{self.api} did not answer within {retry_for_s:g} s")
            time.sleep(_RETRY_PAUSE_S)

    def _event_stream(self) -> EventStream:
        return EventStream(self._context, self.events, self._curve)

    def _pipeline(self) -> Pipeline:
        return Pipeline(self._context, self.api, self._client_name, self._curve)

    # -- service ----------------------------------------------------------------------------

    def ping(self) -> dict[str, Any]:
        """The daemon's version, workers and queue (the ``Pong`` message's fields)."""
        request = bus_pb2.Request()
        request.ping.SetInParent()
        return message_dict(self._expect(request, "pong"))

    # -- simulation jobs --------------------------------------------------------------------

    def submit(self, scene: JsonInput, name: str = "", priority: int = 0,
               tags: Sequence[str] = ()) -> Job:
        """Queues a scene (a dict, or the path of a scene file as ``meniscus submit`` reads it)
        and returns its Job. ``name`` defaults to the scene's; higher ``priority`` runs first;
        ``tags`` find the job in ``jobs(tag=...)``. Raises InputError naming the field of a scene
        that is not a Scene, RequestError (INVALID_ARGUMENT, field named) for one the daemon
        refuses, LIMIT_EXCEEDED (the limit named) over a configured limit."""
        request = bus_pb2.Request()
        submit = request.submit_job
        parse_message(scene, submit.scene, "scene")
        submit.name = name
        submit.priority = priority
        submit.tags.extend(tags)
        return Job(self, self._expect(request, "submit_job").job)

    def job(self, job_id: int) -> Job:
        """The job with this id (RequestError NOT_FOUND when there is none)."""
        request = bus_pb2.Request()
        request.get_job.job_id = job_id
        return Job(self, self._expect(request, "get_job").job)

    def jobs(self, state: Union[None, str, Iterable[str]] = None, tag: str = "",
             limit: int = 50, client: str = "") -> list[Job]:
        """Jobs newest first, as ``meniscus jobs`` lists them: in any of ``state`` ("queued",
        "running", "done", "failed", "cancelled"; all when None), with ``tag``, submitted by
        ``client`` (any when empty), at most ``limit``."""
        request = bus_pb2.Request()
        filter_ = request.list_jobs
        states = [state] if isinstance(state, str) else list(state or [])
        filter_.states.extend(job_state_value(s) for s in states)
        filter_.tag = tag
        filter_.limit = limit
        filter_.client = client
        return [Job(self, job) for job in self._expect(request, "list_jobs").jobs]

    def cancel(self, job: JobRef) -> dict[str, Any]:
        """Cancels a queued or running job; returns it as it stands once the cancel is taken into
        account (see ``Job.snapshot`` for the fields)."""
        request = bus_pb2.Request()
        request.cancel_job.job_id = _job_id(job)
        return Job(self, self._expect(request, "cancel_job").job).snapshot

    def quote(self, scene: JsonInput) -> dict[str, Any]:
        """What the scene would cost on this daemon with the model its submits use now, as
        ``meniscus submit --quote --daemon-model --json`` prints it (particles, strain,
        timestep_fraction, stiffness_level (None: the real stiffness), predicted_cpu_s,
        predicted_mu_eff_err, ..., feasible)."""
        request = bus_pb2.Request()
        parse_message(scene, request.quote_scene.scene, "scene")
        return quote_dict(self._expect(request, "quote_scene").quote)

    # -- experiment runs --------------------------------------------------------------------

    def open_run(self, format_or_columns: Union[str, Sequence[Column]], cell: JsonInput,
                 sample: JsonInput, *, name: str = "", file: str = "",
                 operator: Optional[str] = None, sha256: str = "", batch: int = 1000,
                 in_flight: int = 3, retry_for: float = 120.0) -> Run:
        """Opens an experiment run to stream samples into, as ``meniscus acquire`` does.

        Args:
            format_or_columns: the export format the samples come from (stored with the run,
                e.g. ``"rheocompass"``), or the columns of the instrument's table, each a label
                or a dict of label, unit (as written), channel and si_unit, whose values the
                samples may carry as ``original`` (the format is then ``"python"``).
            cell: the shear cell (a dict or a cell file, as ``--cell``).
            sample: the granular sample (a dict or a sample file, as ``--sample``).
            name, file, sha256: the run's name, and the export's file name and SHA-256.
            operator: who runs the experiment (default: $USER, as ``meniscus acquire``).
            batch: samples per request; in_flight: requests sent before their Ack;
            retry_for: seconds without progress (a daemon down) before BusError.

        Raises InputError for a cell or sample that is not one, RequestError (INVALID_ARGUMENT,
        field named, e.g. ``cell.outer_radius_m``) for one the daemon refuses."""
        if batch < 1 or batch > 100000:
            raise InputError("batch", f"must be in 1..100000, not {batch!r}")
        if in_flight < 1:
            raise InputError("in_flight", f"must be at least 1, not {in_flight!r}")
        if isinstance(format_or_columns, str):
            columns: list[bus_pb2.RunColumn] = []
            format_name = format_or_columns
        else:
            columns = [_column(spec) for spec in format_or_columns]
            format_name = "python"
        request = bus_pb2.Request()
        open_ = request.open_run
        parse_message(cell, open_.cell, "cell")
        parse_message(sample, open_.sample, "sample")
        open_.cell_json = json_text(open_.cell)
        open_.sample_json = json_text(open_.sample)
        open_.name = name
        open_.file = file
        open_.file_sha256 = sha256
        open_.format = format_name
        open_.operator_name = (operator if operator is not None
                               else os.environ.get("USER") or default_client_name())
        options = StreamOptions(batch, in_flight, self.timeout, retry_for)
        reply = self._call_through_restarts(request, retry_for)
        return Run(self, reply.open_run.run, columns, options)

    def runs(self, limit: int = 100) -> list[dict[str, Any]]:
        """The experiment runs, newest first, as ``meniscus runs --json`` prints them (id, file,
        format, points, status, sha256, operator, steady_states, started_unix_ms,
        finished_unix_ms, message)."""
        request = bus_pb2.Request()
        request.list_runs.limit = limit
        return [run_dict(run) for run in self._expect(request, "list_runs").runs]

    def steady(self, run: RunRef) -> dict[str, Any]:
        """A run's steady states per block, as ``meniscus steady --json`` prints them:
        ``{"run", "file", "blocks": [{"block", "name", "note", "steady"}]}`` where ``steady`` is
        None for a block without one, else the SteadyState fields (mu_eff, mu_eff_err,
        solid_fraction, inertial_number, reduced_pressure (None when dry), ...)."""
        request = bus_pb2.Request()
        request.get_run_steady.run_id = _run_id(run)
        reply = self._expect(request, "get_run_steady")
        return steady_dict(reply.run, reply.blocks)

    def run_series(self, run: RunRef, max_points: int = 0) -> pd.DataFrame:
        """A run's derived points (physics.md Eq. 3-8), one row each, indexed by ``seq``: block,
        time_s, shear_stress_pa, normal_stress_pa, shear_rate_per_s, strain, solid_fraction,
        mu_eff, inertial_number, reduced_pressure (NaN when dry). ``max_points`` thins them."""
        request = bus_pb2.Request()
        request.get_run_series.run_id = _run_id(run)
        request.get_run_series.max_points = max_points
        points = self._expect(request, "get_run_series").points
        names = [f.name for f in bus_pb2.RunSeriesPoint.DESCRIPTOR.fields if f.name != "seq"]
        data: dict[str, list[Any]] = {name: [] for name in names}
        for point in points:
            for name in names:
                missing = name == "reduced_pressure" and not point.HasField(name)
                data[name].append(float("nan") if missing else getattr(point, name))
        frame = pd.DataFrame(data, index=pd.Index([p.seq for p in points], name="seq"))
        return frame.astype({name: "float64" for name in names if name != "block"})

    def compare(self, run: Optional[RunRef] = None, limit: int = 0) -> list[dict[str, Any]]:
        """The comparisons of a run with the simulations (every run's when None), oldest first,
        as ``meniscus compare --json`` prints them (the Comparison fields: block,
        inertial_number, experiment, simulation, delta_mu_eff, z_mu_eff, agrees, ...)."""
        request = bus_pb2.Request()
        request.list_comparisons.run_id = 0 if run is None else _run_id(run)
        request.list_comparisons.limit = limit
        comparisons = self._expect(request, "list_comparisons").comparisons
        return [message_dict(c) for c in comparisons]

