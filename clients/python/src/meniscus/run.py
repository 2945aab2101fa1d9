"""Streaming an experiment run from a script: the rule of ``meniscus acquire``, at-least-once
on the wire and exactly once in storage. Every sample gets the next per-run sequence number and
stays in memory until the daemon acknowledges it (the daemon commits, then answers with the
highest sequence number it holds without a gap). After a timeout, an UNAVAILABLE (a daemon
shutting down) or a gap (a batch lost with a daemon that died), everything in flight is dropped
and every unacknowledged sample resent: the daemon ignores the ones it already stored."""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Iterable, Mapping, Optional, Union

import pandas as pd

from ._messages import run_dict, steady_dict
from ._wire import Pipeline
from .errors import BusError, InputError
from .v1 import bus_pb2

if TYPE_CHECKING:
    from .client import Client

_log = logging.getLogger("meniscus")

# The channels of the annular cell every sample must have (SI units, as RunSample names them).
SAMPLE_CHANNELS = ("time_s", "torque_nm", "normal_force_n", "gap_m", "rotation_rad_s",
                   "deflection_angle_rad")
_OPTIONAL_SAMPLE_FIELDS = ("temperature_k", "status", "marked_invalid", "source_line", "original")
_RETRY_PAUSE_S = 0.3

Samples = Union[pd.DataFrame, Mapping[str, Any], Iterable[Mapping[str, Any]]]


@dataclass(frozen=True)
class StreamOptions:
    """How a Run sends: samples per request, requests sent before their Ack, seconds to wait
    for an Ack before resending, and seconds without progress before giving up."""

    batch: int
    in_flight: int
    timeout_s: float
    retry_for_s: float


def _finite_number(value: Any, name: str, seq: int) -> float:
    try:
        number = float(value) if not isinstance(value, (bool, str, bytes)) else math.nan
    except (TypeError, ValueError):
        number = math.nan
    if not math.isfinite(number):
        raise InputError(name, f"sample {seq}: {name} = {value!r} is not a finite number")
    return number


def _sample_message(values: Mapping[str, Any], seq: int, block: int) -> bus_pb2.RunSample:
    for key in values:
        if key not in SAMPLE_CHANNELS and key not in _OPTIONAL_SAMPLE_FIELDS:
            raise InputError(str(key), f"{key!r} is not a sample field (channels: "
                                       f"{', '.join(SAMPLE_CHANNELS + _OPTIONAL_SAMPLE_FIELDS)})")
    sample = bus_pb2.RunSample(seq=seq, block=block)
    for name in SAMPLE_CHANNELS:
        if name not in values:
            raise InputError(name, f"sample {seq} has no {name}")
        setattr(sample, name, _finite_number(values[name], name, seq))
    temperature = values.get("temperature_k")
    if temperature is not None and math.isfinite(float(temperature)):
        sample.temperature_k = float(temperature)
    if "status" in values:
        sample.status = str(values["status"])
    if "marked_invalid" in values:
        sample.marked_invalid = bool(values["marked_invalid"])
    if "source_line" in values:
        sample.source_line = int(values["source_line"])
    if "original" in values:
        sample.original.extend(float(v) for v in values["original"])
    return sample


def _rows(samples: Samples) -> Iterable[Mapping[str, Any]]:
    if isinstance(samples, pd.DataFrame):
        return samples.to_dict("records")
    if isinstance(samples, Mapping):
        return [samples]
    return samples


class Run:
    """An experiment run being acquired (made by ``Client.open_run``). ``snapshot`` is the run
    as the daemon opened it (the fields of ``meniscus runs --json``). Use it as a context manager
    to finish it when the block ends without an exception (after an exception it is left
    acquiring, its stored samples kept)."""

    def __init__(self, client: "Client", run: bus_pb2.ExperimentRun,
                 columns: list[bus_pb2.RunColumn], options: StreamOptions) -> None:
        self._client = client
        self.id: int = run.id
        self.snapshot: dict[str, Any] = run_dict(run)
        self._columns = columns
        self._options = options
        self._pipeline: Pipeline = client._pipeline()
        self._blocks: dict[int, bus_pb2.RunBlock] = {}
        self._block_names: dict[str, int] = {}
        self._current_block: Optional[int] = None
        self._pending: dict[int, bus_pb2.RunSample] = {}  # unacknowledged, by seq
        self._highest_seq = 0
        self._acked_seq = 0
        self._sent_up_to = 0
        self._batches: dict[str, int] = {}  # in flight: request_id -> its last seq
        self._last_reply = 0.0
        self._waiting_since = time.monotonic()  # for the sample after the acknowledged ones
        self._recovering = False
        self._finished = False

    def __repr__(self) -> str:
        return f"Run({self.id}, {self._highest_seq} samples, {self._acked_seq} acknowledged)"

    def __enter__(self) -> "Run":
        return self

    def __exit__(self, kind: Any, error: Any, trace: Any) -> None:
        if kind is None and not self._finished:
            self.finish()

    @property
    def samples_written(self) -> int:
        """Sequence number of the last sample appended."""
        return self._highest_seq

    @property
    def acknowledged(self) -> int:
        """Every sample 1..acknowledged is stored by the daemon."""
        return self._acked_seq

    def append(self, samples: Samples, block: Optional[str] = None) -> int:
        """Adds samples to the run and sends them, up to ``in_flight`` requests ahead of their
        Acks; waits for Acks only while a whole batch is left unsent. Each sample is a mapping
        with the channels in SI units: ``time_s``, ``torque_nm``, ``normal_force_n``, ``gap_m``,
        ``rotation_rad_s``, ``deflection_angle_rad``; optionally ``temperature_k``, ``status``
        (the instrument's quality flag), ``marked_invalid``, ``source_line`` and ``original``
        (the values in the units of the columns given to ``open_run``). A DataFrame gives one
        sample per row. ``block`` names the step (interval) the samples belong to; steady states
        are found per block, and blocks come in order (None: the current one, at first
        "block 0"). Returns the sequence number of the last sample. Raises InputError naming the
        field of a bad sample (then none of these samples is added)."""
        if self._finished:
            raise InputError("run_id", f"run {self.id} is finished")
        index = self._block_index(block)
        made = [_sample_message(values, self._highest_seq + k + 1, index)
                for k, values in enumerate(_rows(samples))]
        if not made:
            return self._highest_seq  # a block begins with its first sample
        self._enter_block(index, block)
        for sample in made:
            self._pending[sample.seq] = sample
        self._highest_seq += len(made)
        self._take_ready_replies()
        self._send_ready()
        while self._unsent() >= self._options.batch:
            self._await_reply()
            self._send_ready()
        return self._highest_seq

    def flush(self) -> None:
        """Returns once the daemon holds every sample appended so far."""
        while self._pending:
            self._send_ready()
            self._await_reply()

    def finish(self) -> dict[str, Any]:
        """Waits until every sample is stored, then ends the run: the daemon analyses the blocks
        left. Returns the run's steady states as ``steady`` does (the shape of ``meniscus
        steady --json``)."""
        self.flush()
        request = bus_pb2.Request()
        request.finish_run.run_id = self.id
        request.finish_run.total_samples = self._highest_seq
        reply = self._call(request).finish_run
        self._finished = True
        self._pipeline.reset()
        self.snapshot = run_dict(reply.run)
        return steady_dict(reply.run, reply.steady_states)

    def abort(self, message: str = "") -> None:
        """Gives the run up (a broken instrument, say): the daemon marks it aborted and drops its
        samples."""
        request = bus_pb2.Request()
        request.finish_run.run_id = self.id
        request.finish_run.abort = True
        request.finish_run.message = message
        self.snapshot = run_dict(self._call(request).finish_run.run)
        self._finished = True
        self._pipeline.reset()
        self._pending.clear()

    # -- blocks ----------------------------------------------------------------------------

    def _block_index(self, name: Optional[str]) -> int:
        if name is None:
            return 0 if self._current_block is None else self._current_block
        if name in self._block_names:
            index = self._block_names[name]
            if index != self._current_block:
                raise InputError("block", f"block {name!r} was closed by a later one: blocks "
                                          "come in the order of the experiment")
            return index
        return len(self._blocks)

    def _enter_block(self, index: int, name: Optional[str]) -> None:
        if index not in self._blocks:
            label = name if name is not None else f"block {index}"
            self._blocks[index] = bus_pb2.RunBlock(index=index, name=label, columns=self._columns)
            self._block_names[label] = index
        self._current_block = index

    # -- the sender (clients/meniscus/sample_sender.cpp) ------------------------------------

    def _unsent(self) -> int:
        return self._highest_seq - max(self._sent_up_to, self._acked_seq)

    def _send_ready(self) -> None:
        while len(self._batches) < max(1, self._options.in_flight):
            first = max(self._sent_up_to, self._acked_seq) + 1
            if first > self._highest_seq:
                return
            last = min(self._highest_seq, first + self._options.batch - 1)
            request = bus_pb2.Request()
            append = request.append_samples
            append.run_id = self.id
            append.samples.extend(self._pending[seq] for seq in range(first, last + 1))
            for index in sorted({sample.block for sample in append.samples}):
                append.blocks.append(self._blocks[index])
            now = time.monotonic()
            if not self._batches:
                self._last_reply = now  # the stall clock starts with the first request in flight
                if not self._recovering:
                    self._waiting_since = now
            self._batches[self._pipeline.send(request)] = last
            self._sent_up_to = last

    def _take_ready_replies(self) -> None:
        while self._batches:
            reply = self._pipeline.receive(0)
            if reply is None:
                return
            self._take(reply)

    def _await_reply(self) -> None:
        if not self._batches:
            return
        stalled_at = self._last_reply + self._options.timeout_s
        reply = self._pipeline.receive(max(0.0, stalled_at - time.monotonic()))
        if reply is not None:
            self._take(reply)
        elif time.monotonic() >= stalled_at:
            self._restart(f"no Ack from {self._pipeline.endpoint} within "
                          f"{self._options.timeout_s:g} s")

    def _take(self, reply: bus_pb2.Reply) -> None:
        self._last_reply = time.monotonic()
        last = self._batches.pop(reply.request_id, None)
        if last is None:
            return
        if reply.HasField("error"):
            if reply.error.code != bus_pb2.Error.UNAVAILABLE:
                raise self._client._request_error(reply.error)
            self._restart("the daemon is shutting down")
            return
        if not reply.HasField("ack"):
            raise BusError("the daemon answered AppendSamples without an Ack")
        acked = reply.ack.acked_seq
        if acked < self._acked_seq:
            raise BusError(f"the daemon acknowledges only 1..{acked} after it acknowledged "
                           f"1..{self._acked_seq}: samples were lost")
        if acked > self._acked_seq:
            for seq in range(self._acked_seq + 1, acked + 1):
                self._pending.pop(seq, None)
            self._acked_seq = acked
            self._waiting_since = self._last_reply
            self._recovering = False
        if acked < last:
            # Batches go and are committed in order, so an earlier one was lost on the way.
            self._restart(f"the daemon holds samples 1..{acked} only")

    def _restart(self, why: str) -> None:
        if time.monotonic() - self._waiting_since > self._options.retry_for_s:
            raise BusError(f"the daemon did not take the samples within "
                           f"{self._options.retry_for_s:g} s ({why})")
        _log.warning("run %d: %s; resending from sample %d", self.id, why, self._acked_seq + 1)
        self._pipeline.reset()
        self._batches.clear()
        self._sent_up_to = self._acked_seq
        self._recovering = True
        time.sleep(_RETRY_PAUSE_S)

    def _call(self, request: bus_pb2.Request) -> bus_pb2.Reply:
        """One request (FinishRun), retried through timeouts and daemon restarts."""
        return self._client._call_through_restarts(request, self._options.retry_for_s)
