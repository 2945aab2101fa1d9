"""The bus as core/bus lays it out (framing.hpp, client.cpp): a DEALER sends one frame holding a
``Request`` and receives one frame holding the ``Reply`` that echoes its request_id; a SUB
receives two frames, the topic and an ``Event``."""

from __future__ import annotations

import getpass
import secrets
import socket as net
import time
from typing import Optional

import zmq
from google.protobuf.message import DecodeError

from .errors import BusError
from .keys import CurveKeys
from .v1 import bus_pb2

DEFAULT_API = "tcp://127.0.0.1:5570"
DEFAULT_EVENTS = "tcp://127.0.0.1:5571"
# Larger messages are refused by ZeroMQ itself, as on the daemon's sockets.
MAX_MESSAGE_BYTES = 16 * 1024 * 1024


def new_request_id() -> str:
    """128 random bits in hex: a resent request is recognised by it (submit is idempotent)."""
    return secrets.token_hex(16)


def default_client_name() -> str:
    """``user@host``, as the C++ clients name themselves."""
    try:
        user = getpass.getuser()
    except (KeyError, OSError):
        user = "unknown"
    return f"{user or 'unknown'}@{net.gethostname() or 'localhost'}"


def events_endpoint_for(api: str) -> str:
    """The api endpoint with the next port: how the daemon's defaults pair them."""
    head, _, port = api.rpartition(":")
    if api.startswith("tcp://") and port.isdigit() and 0 < int(port) < 65535:
        return f"{head}:{int(port) + 1}"
    return DEFAULT_EVENTS


def open_socket(context: zmq.Context, kind: int, endpoint: str,
                curve: Optional[CurveKeys]) -> zmq.Socket:
    """A socket connected to ``endpoint`` that drops what the daemon never took when closed."""
    sock = context.socket(kind)
    sock.setsockopt(zmq.LINGER, 0)
    sock.setsockopt(zmq.MAXMSGSIZE, MAX_MESSAGE_BYTES)
    if curve is not None:
        curve.apply(sock)
    sock.connect(endpoint)
    return sock


def decode_reply(frames: list[bytes]) -> Optional[bus_pb2.Reply]:
    """A Reply from the frames a DEALER received (an empty delimiter is skipped), else None."""
    if len(frames) == 2 and not frames[0]:
        frames = frames[1:]
    if len(frames) != 1:
        return None
    reply = bus_pb2.Reply()
    try:
        reply.ParseFromString(frames[0])
    except DecodeError:
        return None
    return reply


class RequestChannel:
    """One request at a time with a timeout per attempt. After a timeout the same request is
    resent on a new socket (so that a stale reply cannot arrive), which is safe because every
    request is idempotent by its request_id."""

    def __init__(self, context: zmq.Context, endpoint: str, timeout_s: float, attempts: int,
                 client_name: str, curve: Optional[CurveKeys]) -> None:
        self._context = context
        self.endpoint = endpoint
        self.timeout_s = timeout_s
        self.attempts = max(1, attempts)
        self.client_name = client_name
        self._curve = curve
        self._socket: Optional[zmq.Socket] = None

    def call(self, request: bus_pb2.Request) -> bus_pb2.Reply:
        """Sends ``request`` (a fresh request_id and the client name are set when empty) and
        returns the reply that echoes it, which may hold an Error. BusError when no attempt is
        answered."""
        if not request.request_id:
            request.request_id = new_request_id()
        if not request.client:
            request.client = self.client_name
        payload = request.SerializeToString()
        for _ in range(self.attempts):
            if self._socket is None:
                self._socket = open_socket(self._context, zmq.DEALER, self.endpoint, self._curve)
            self._socket.send(payload)
            deadline = time.monotonic() + self.timeout_s
            while (left := deadline - time.monotonic()) > 0:
                if not self._socket.poll(max(1, int(left * 1000)), zmq.POLLIN):
                    continue
                reply = decode_reply(self._socket.recv_multipart())
                # A late answer to an earlier attempt or request is not ours: keep waiting.
                if reply is not None and reply.request_id == request.request_id:
                    return reply
            self.reset()
        raise BusError(f"no reply from {self.endpoint} after {self.attempts} attempts of "
                       f"{self.timeout_s:g} s (is meniscusd running?)")

    def reset(self) -> None:
        """Closes the socket; the next call opens a new one."""
        if self._socket is not None:
            self._socket.close(0)
            self._socket = None


class Pipeline:
    """Several requests in flight on one DEALER, each reply matched to its request by request_id
    (core/bus/pipeline.hpp). What to resend after a timeout is the caller's decision."""

    def __init__(self, context: zmq.Context, endpoint: str, client_name: str,
                 curve: Optional[CurveKeys]) -> None:
        self._context = context
        self.endpoint = endpoint
        self.client_name = client_name
        self._curve = curve
        self._socket: Optional[zmq.Socket] = None
        self._in_flight: set[str] = set()

    def send(self, request: bus_pb2.Request) -> str:
        """Queues ``request`` without waiting and returns its request_id."""
        if not request.request_id:
            request.request_id = new_request_id()
        if not request.client:
            request.client = self.client_name
        if self._socket is None:
            self._socket = open_socket(self._context, zmq.DEALER, self.endpoint, self._curve)
        self._socket.send(request.SerializeToString())
        self._in_flight.add(request.request_id)
        return request.request_id

    def receive(self, timeout_s: float) -> Optional[bus_pb2.Reply]:
        """The next reply to a request in flight, or None once ``timeout_s`` has passed."""
        deadline = time.monotonic() + timeout_s
        while self._socket is not None and self._in_flight:
            left = deadline - time.monotonic()
            if not self._socket.poll(max(0, int(left * 1000)), zmq.POLLIN):
                if left <= 0:
                    return None
                continue
            reply = decode_reply(self._socket.recv_multipart())
            if reply is not None and reply.request_id in self._in_flight:
                self._in_flight.discard(reply.request_id)
                return reply
        return None

    def reset(self) -> None:
        """Forgets every request in flight and closes the socket, so late replies cannot arrive."""
        if self._socket is not None:
            self._socket.close(0)
            self._socket = None
        self._in_flight.clear()

    @property
    def in_flight(self) -> int:
        """Requests sent and not answered yet."""
        return len(self._in_flight)


class EventStream:
    """The daemon's PUB: topics are matched by prefix ("job/7/" receives progress and done)."""

    def __init__(self, context: zmq.Context, endpoint: str, curve: Optional[CurveKeys]) -> None:
        self._socket = open_socket(context, zmq.SUB, endpoint, curve)

    def subscribe(self, topic_prefix: str) -> None:
        """Receives the topics that start with ``topic_prefix`` too."""
        self._socket.setsockopt(zmq.SUBSCRIBE, topic_prefix.encode())

    def receive(self, timeout_s: float) -> Optional[tuple[str, bus_pb2.Event]]:
        """The next (topic, event), or None once ``timeout_s`` has passed; undecodable messages
        are skipped."""
        deadline = time.monotonic() + timeout_s
        while (left := deadline - time.monotonic()) >= 0:
            if not self._socket.poll(max(0, int(left * 1000)), zmq.POLLIN):
                continue
            frames = self._socket.recv_multipart()
            if len(frames) != 2:
                continue
            event = bus_pb2.Event()
            try:
                event.ParseFromString(frames[1])
            except DecodeError:
                continue
            return frames[0].decode("utf-8", "replace"), event
        return None

    def close(self) -> None:
        """Closes the socket."""
        self._socket.close(0)
