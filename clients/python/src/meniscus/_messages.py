"""Protobuf messages to and from plain Python objects, with the field names and the nulls of the
CLI's JSON outputs (``meniscus result --json``, ``steady --json``, ``runs --json``, ``compare
--json``, ``submit --quote --json``). Unlike JSON, 64-bit integers are ints and NaN is a float."""

from __future__ import annotations

import json
import os
import re
from pathlib import Path
from typing import Any, Iterable, Mapping, Union

from google.protobuf import json_format
from google.protobuf.descriptor import Descriptor, FieldDescriptor
from google.protobuf.message import Message

from .errors import InputError
from .v1 import bus_pb2

JsonInput = Union[Mapping[str, Any], str, "os.PathLike[str]"]

_INT64_TYPES = {FieldDescriptor.TYPE_INT64, FieldDescriptor.TYPE_UINT64,
                FieldDescriptor.TYPE_SINT64, FieldDescriptor.TYPE_FIXED64,
                FieldDescriptor.TYPE_SFIXED64}
_FLOAT_TYPES = {FieldDescriptor.TYPE_DOUBLE, FieldDescriptor.TYPE_FLOAT}

# Optional summary fields that summary.json prints as null when the run has none (dry runs), as
# core/runner/src/output.cpp does.
_SUMMARY_NULLABLE = ("reduced_pressure", "bridges_per_particle", "rupture_distance_over_d",
                     "capillary_force_n")


def _plain_values(descriptor: Descriptor, value: dict[str, Any]) -> dict[str, Any]:
    """Turns the JSON mapping's strings for 64-bit integers and NaN back into numbers."""
    for field in descriptor.fields:
        if field.name not in value:
            continue
        repeated = field.label == FieldDescriptor.LABEL_REPEATED
        items = value[field.name] if repeated else [value[field.name]]
        if field.type in _INT64_TYPES:
            items = [int(v) for v in items]
        elif field.type in _FLOAT_TYPES:
            items = [float(v) if isinstance(v, str) else v for v in items]
        elif (field.message_type is not None and not field.message_type.GetOptions().map_entry
              and not field.message_type.full_name.startswith("google.protobuf.")):
            items = [_plain_values(field.message_type, v) for v in items]
        value[field.name] = items if repeated else items[0]
    return value


def message_dict(message: Message, defaults: bool = True) -> dict[str, Any]:
    """``message`` as protobuf's JSON mapping with the .proto field names; fields at their default
    value included unless ``defaults`` is False (as the CLI prints them)."""
    try:
        value = json_format.MessageToDict(message, preserving_proto_field_name=True,
                                          including_default_value_fields=defaults)
    except TypeError:  # protobuf >= 5.26 renamed the option
        value = json_format.MessageToDict(message, preserving_proto_field_name=True,
                                          always_print_fields_with_no_presence=defaults)
    return _plain_values(message.DESCRIPTOR, value)


def _reject_duplicate_keys(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    seen: set[str] = set()
    for key, _ in pairs:
        if key in seen:
            raise InputError(key, f"the key {key!r} appears twice")
        seen.add(key)
    return dict(pairs)


def _reject_constant(name: str) -> Any:
    raise InputError("", f"{name} is not JSON")


def load_json(value: JsonInput, what: str) -> dict[str, Any]:
    """A dict as given, or the JSON object in the file at that path (strict: no duplicate keys,
    no NaN). InputError names ``what`` when the file cannot be read or is not a JSON object."""
    if isinstance(value, Mapping):
        return dict(value)
    if not isinstance(value, (str, os.PathLike)):
        raise InputError(what, "expected a dict or a path to a JSON file, got "
                               f"{type(value).__name__}")
    path = Path(value)
    try:
        text = path.read_text(encoding="utf-8-sig")  # a byte order mark is not content
    except OSError as e:
        raise InputError(what, f"{path}: cannot read the file ({e.strerror})") from None
    try:
        loaded = json.loads(text, object_pairs_hook=_reject_duplicate_keys,
                            parse_constant=_reject_constant)
    except json.JSONDecodeError as e:
        raise InputError(what, f"{path}:{e.lineno}:{e.colno}: {e.msg}") from None
    except InputError as e:
        raise InputError(e.field or what, f"{path}: {e.message}") from None
    if not isinstance(loaded, dict):
        raise InputError(what, f"{path}: expected a JSON object")
    return loaded


def _parse_error_field(text: str) -> str:
    """The dotted path protobuf's ParseError names ("grains.count"), or ""."""
    names = re.findall(r"Failed to parse (\w+) field", text)
    if unknown := re.search(r'has no field named "(\w+)"', text):
        names.append(unknown.group(1))
    return ".".join(names)


def parse_message(value: JsonInput, message: Message, what: str) -> Message:
    """Fills ``message`` from a dict or a JSON file (unknown fields refused by name)."""
    data = load_json(value, what)
    try:
        json_format.ParseDict(data, message, ignore_unknown_fields=False)
    except json_format.ParseError as e:
        text = str(e).splitlines()[0]
        raise InputError(_parse_error_field(text) or what, f"not a valid {what}: {text}") from None
    return message


def json_text(message: Message) -> str:
    """Compact JSON of ``message`` (kept by the daemon for provenance)."""
    return json.dumps(json_format.MessageToDict(message, preserving_proto_field_name=True),
                      separators=(",", ":"), ensure_ascii=False)


def job_state_name(state: int) -> str:
    """"queued", "running", "done", "failed", "cancelled": the public state names."""
    return bus_pb2.JobState.Name(state).removeprefix("JOB_STATE_").lower()


def job_state_value(name: str) -> int:
    """The JobState of a public state name; InputError naming "state" for anything else."""
    for value in bus_pb2.JobState.values():
        if value != bus_pb2.JOB_STATE_UNSPECIFIED and job_state_name(value) == name:
            return value
    raise InputError("state", f"{name!r}: expected queued, running, done, failed or cancelled")


def job_dict(job: bus_pb2.Job) -> dict[str, Any]:
    """A Job with its state by its public name."""
    value = message_dict(job)
    value["state"] = job_state_name(job.state)
    return value


def summary_dict(summary: Message) -> dict[str, Any]:
    """The summary as ``meniscus result --json`` prints it (summary.json)."""
    value = message_dict(summary)
    for key in _SUMMARY_NULLABLE:
        if not summary.HasField(key):
            value[key] = None
    return value


def quote_dict(quote: Message) -> dict[str, Any]:
    """A quote as ``meniscus submit --quote --json`` prints it: the real stiffness is null."""
    value = message_dict(quote)
    if not quote.HasField("stiffness_level"):
        value["stiffness_level"] = None
    return value


def steady_dict(run: Message, blocks: Iterable[Message]) -> dict[str, Any]:
    """A run's steady states as ``meniscus steady --json`` prints them."""
    out: list[dict[str, Any]] = []
    for block in blocks:
        steady = None
        if block.HasField("steady"):
            steady = message_dict(block.steady)
            if block.steady.dry:
                steady["reduced_pressure"] = None
        out.append({"block": block.block, "name": block.block_name, "note": block.note,
                    "steady": steady})
    return {"run": run.id, "file": run.file, "blocks": out}


_RUN_STATES = {bus_pb2.RUN_STATE_ACQUIRING: "acquiring", bus_pb2.RUN_STATE_FINISHED: "finished",
               bus_pb2.RUN_STATE_ABORTED: "aborted"}


def run_dict(run: Message) -> dict[str, Any]:
    """An experiment run as one entry of ``meniscus runs --json``."""
    return {"id": run.id, "file": run.file, "format": run.format, "points": run.points,
            "status": _RUN_STATES.get(run.state, "unknown"), "sha256": run.file_sha256,
            "operator": run.operator_name, "steady_states": run.steady_states,
            "started_unix_ms": run.started_unix_ms, "finished_unix_ms": run.finished_unix_ms,
            "message": run.message}

