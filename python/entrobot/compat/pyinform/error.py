"""Inform's error codes and PyInform's exception: ``InformError(e=-1, func=None)`` with
``.error_code`` (a ``ctypes.c_int``, as PyInform's, so ``.error_code.value`` is the code)."""

from __future__ import annotations

from ctypes import c_int

#: The type of an error code, as PyInform's ``ErrorCode``.
ErrorCode = c_int

# Inform 1.0.1's codes (inform/error.h) and their messages (inform_strerror).
SUCCESS = 0
FAILURE = -1
EARG = 2
ENOSOURCES = 5
ENOINITS = 6
ESHORTSERIES = 7
EKZERO = 8
EKLONG = 9
EBASE = 10
ENEGSTATE = 11
EBADSTATE = 12
EBIN = 14
EENCODE = 15

_MESSAGES = {
    0: "success",
    -1: "generic failure",
    1: "invalid pointer encountered",
    2: "invalid argument provided",
    3: "memory allocation failed",
    4: "timeseries is NULL",
    5: "timeseries has no sources",
    6: "timeseries has no initial conditions",
    7: "timeseries is too short",
    8: "history length is zero",
    9: "history length is too long",
    10: "base is invalid",
    11: "negative state in timeseries",
    12: "unexpected state in timeseries",
    13: "invalid distribution encountered",
    14: "invalid binning",
    15: "encoding/decoding failed",
    16: "invalid TPM",
    17: "all zero row in TPM",
    18: "invalid size",
    19: "invalid partitioning",
}


def _code(e) -> int:
    return e.value if isinstance(e, ErrorCode) else ErrorCode(e).value


def error_string(e) -> str:
    """The message of the error code ``e`` (an int or an ``ErrorCode``)."""
    return _MESSAGES.get(_code(e), "unrecognized error")


def is_success(e) -> bool:
    """Whether ``e`` is the success code 0."""
    return _code(e) == SUCCESS


def is_failure(e) -> bool:
    """Whether ``e`` is any code but success."""
    return not is_success(e)


class InformError(Exception):
    """An error code set by an Inform function (``func`` names it in the message)."""

    def __init__(self, e=-1, func=None):
        msg = error_string(e)
        if func is None:
            msg = f'an inform error occurred - "{msg}"'
        else:
            msg = f'an inform error occurred in `{func}` - "{msg}"'
        super().__init__(msg)
        self.error_code = e if isinstance(e, ErrorCode) else ErrorCode(e)


def error_guard(e, func=None) -> None:
    """Raises :class:`InformError` if ``e`` is a failure."""
    if is_failure(e):
        raise InformError(e, func)
