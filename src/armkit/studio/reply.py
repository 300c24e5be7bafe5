"""The studio's answer to one request from the page: :class:`Reply`, with a
:class:`ReplyStatus` and a message the page shows.

>>> accepted("done").ok, declined(ReplyStatus.FAULT, "no").status.value
(True, 'fault')
"""
from __future__ import annotations

import enum
from dataclasses import dataclass

from armkit.errors import ParameterError

__all__ = ["Reply", "ReplyStatus", "accepted", "declined"]


class ReplyStatus(enum.Enum):
    """How a request from the page ended."""

    OK = "ok"
    REFUSED = "refused"      # not allowed now: another tab holds control, a program runs
    FAULT = "fault"          # the controller's checks said no: the arm did not move
    INVALID = "invalid"      # bad input (a name, a number, a program with errors)


@dataclass(frozen=True)
class Reply:
    """The answer to one request: ``ok``, a ``status`` and a message for the page."""

    ok: bool
    status: ReplyStatus
    message: str = ""

    def raise_if_failed(self) -> Reply:
        """Return self when ok, else raise :class:`armkit.errors.ParameterError`.

        >>> Reply(True, ReplyStatus.OK, "done").raise_if_failed().message
        'done'
        """
        if not self.ok:
            raise ParameterError(f"{self.status.value}: {self.message}")
        return self


def accepted(message: str = "") -> Reply:
    """A request that was done: ``ok``, status OK.

    >>> accepted("x2").message
    'x2'
    """
    return Reply(True, ReplyStatus.OK, message)


def declined(status: ReplyStatus, message: str) -> Reply:
    """A request that was not done, and why.

    >>> declined(ReplyStatus.INVALID, "bad joint").ok
    False
    """
    return Reply(False, status, message)
