"""Encoding a tuple of states as one integer in base ``b`` and back (PyInform's
``pyinform.utils.encoding``; Inform's 32-bit codes)."""

from __future__ import annotations

import math
from ctypes import c_int, c_int32

import numpy as np

from ..error import EARG, EBASE, EENCODE, InformError


def encode(state, b=None):
    """The integer whose base-``b`` digits are ``state`` (most significant first); ``b``
    defaults to one more than the largest state (at least 2).

    >>> encode([1, 0, 1], b=2)
    5
    """
    xs = np.ascontiguousarray(state, dtype=np.int32)
    if xs.size == 0:
        raise ValueError("cannot encode an empty array")
    if b is None:
        b = max(2, np.amax(xs) + 1)
    b = c_int(b).value
    if b < 2:
        raise InformError(EBASE)
    if xs.size * math.log2(b) > 31:
        raise InformError(EENCODE)
    code = 0
    for s in xs.reshape(-1).tolist():
        if b <= s:
            raise InformError(EENCODE)
        code = c_int32(code * b + s).value
    return code


def decode(encoding, b, n=None):
    """The ``n`` base-``b`` digits of ``encoding`` (an ``int32`` array); without ``n``, the
    digits from the first non-zero one.

    >>> decode(5, b=2)
    array([1, 0, 1], dtype=int32)
    """
    state = np.empty(32 if n is None else n, dtype=np.int32)
    code, b = c_int(encoding).value, c_int(b).value
    if code < 0:
        raise InformError(EARG)
    if b < 2:
        raise InformError(EBASE)
    if state.size == 0:
        raise InformError(EARG)
    for i in range(state.size):
        state[state.size - i - 1] = code % b
        code //= b
    if code != 0:
        raise InformError(EENCODE)
    if n is None:
        for i in range(32):
            if state[i] != 0:
                break
        state = state[i:]
    return state
