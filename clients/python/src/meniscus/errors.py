"""What the client raises: the daemon's refusals, an unreachable daemon, and bad input."""

from __future__ import annotations


class MeniscusError(Exception):
    """Base of every error this package raises.

    Attributes:
        code: the daemon's ``Error.Code`` name (``"INVALID_ARGUMENT"``, ``"NOT_FOUND"``, ...), or
            ``"UNAVAILABLE"`` when the daemon could not be reached.
        field: the field or limit at fault (``"grains.count"``, ``"max_particles"``), or ``""``.
        message: one line for a human.
    """

    def __init__(self, code: str, message: str, field: str = "") -> None:
        super().__init__(f"{message} [{code}{', field ' + field if field else ''}]")
        self.code = code
        self.message = message
        self.field = field


class RequestError(MeniscusError):
    """The daemon answered the request with an ``Error`` (its code, message and field)."""


class InputError(MeniscusError, ValueError):
    """An argument was refused before anything was sent (a scene with an unknown field, a sample
    without a channel); ``code`` is ``"INVALID_ARGUMENT"`` and ``field`` names what is wrong."""

    def __init__(self, field: str, message: str) -> None:
        super().__init__("INVALID_ARGUMENT", message, field)


class BusError(MeniscusError, ConnectionError):
    """No answer from the daemon in time (after every retry), or an answer that makes no sense."""

    def __init__(self, message: str) -> None:
        super().__init__("UNAVAILABLE", message)
