"""CURVE keys: czmq's zcert text files that ``meniscus keys new`` writes, and the socket options
that make a client authenticate to a daemon started with ``meniscusd --curve-secret``.

A NAME.key file holds the key pair (keep it private), a NAME.pub file the public key only::

    metadata
        name = "NAME"
    curve
        public-key = "<40 characters of Z85>"
        secret-key = "<40 characters of Z85>"
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Optional, Union

import zmq

from .errors import InputError

PathLike = Union[str, "os.PathLike[str]"]

_ENTRY = re.compile(r'^\s*(name|public-key|secret-key)\s*=\s*"([^"]*)"\s*$')
_Z85_KEY_LENGTH = 40


@dataclass(frozen=True)
class KeyFile:
    """What a .key or .pub file holds (``secret_key`` is empty for a .pub file)."""

    name: str
    public_key: str
    secret_key: str


def read_key_file(path: PathLike, field: str = "key") -> KeyFile:
    """Reads a .key or .pub file; raises InputError naming ``field`` when it is unreadable or has
    no Z85 public key."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as e:
        raise InputError(field, f"{path}: cannot read the key file ({e.strerror})") from None
    values: dict[str, str] = {}
    for line in text.splitlines():
        if line.lstrip().startswith("#"):
            continue
        if match := _ENTRY.match(line):
            values[match.group(1)] = match.group(2)
    key = KeyFile(values.get("name", ""), values.get("public-key", ""),
                  values.get("secret-key", ""))
    for what, value in (("public-key", key.public_key), ("secret-key", key.secret_key)):
        if value and len(value) != _Z85_KEY_LENGTH:
            raise InputError(field, f"{path}: {what} is not a 40-character Z85 key")
    if not key.public_key:
        raise InputError(field, f"{path}: no public-key in the key file")
    return key


@dataclass(frozen=True)
class CurveKeys:
    """A client's own key pair and the daemon's public key."""

    own: KeyFile
    server_public_key: str

    def apply(self, socket: zmq.Socket) -> None:
        """Sets the CURVE client options on ``socket`` (before it connects)."""
        socket.curve_serverkey = self.server_public_key.encode("ascii")
        socket.curve_publickey = self.own.public_key.encode("ascii")
        socket.curve_secretkey = self.own.secret_key.encode("ascii")


def client_keys(key: Optional[PathLike], server_key: Optional[PathLike]) -> Optional[CurveKeys]:
    """The CURVE keys from ``key`` (the client's .key file) and ``server_key`` (the daemon's .pub
    file), each defaulting to $MENISCUS_KEY and $MENISCUS_SERVER_KEY. None when neither is given
    (plain text, as on loopback); InputError when only one is, or a file is not usable: a client
    that meant to authenticate must not fall back to plain text."""
    if key is None:
        key = os.environ.get("MENISCUS_KEY") or None
    if server_key is None:
        server_key = os.environ.get("MENISCUS_SERVER_KEY") or None
    if key is None and server_key is None:
        return None
    if key is None:
        raise InputError("key", "server_key is given without key (the client's .key file)")
    if server_key is None:
        raise InputError("server_key", "key is given without server_key (the daemon's .pub file)")
    if not zmq.has("curve"):
        raise InputError("key", "this libzmq has no CURVE support")
    own = read_key_file(key, "key")
    if not own.secret_key:
        raise InputError("key", f"{key}: no secret-key (give the .key file, not the .pub)")
    server = read_key_file(server_key, "server_key")
    return CurveKeys(own, server.public_key)
