"""What the PyInform modules share: Inform's argument checks (the codes Inform 1.0.1 sets, in
its order) and the data path to the Rust core: :func:`scan` reads PyInform's ``int32`` series
once (smallest and largest state, and the symbols as the ``uint8``/``uint32`` array the core
reads); local values come from the core with Inform's own formulas (``pi_local_*``)."""

from __future__ import annotations

from ctypes import c_ulong

import numpy as np

from ... import _entrobot
from .error import EBASE, EKLONG, EKZERO, ENEGSTATE, ENOINITS, ESHORTSERIES, InformError

__all__ = [
    "bounds",
    "check_history",
    "check_negative",
    "common",
    "runs",
    "scan",
    "ulong",
]


def ulong(k) -> int:
    """``k`` as Inform receives it (a C ``unsigned long``: negative values wrap around)."""
    return c_ulong(k).value


def runs(xs: np.ndarray) -> tuple[int, int]:
    """``(n, m)``: runs and their length, as PyInform passes them."""
    return (1, xs.shape[0]) if xs.ndim == 1 else xs.shape


def scan(xs: np.ndarray) -> tuple[int, int, np.ndarray | None]:
    """``(min, max, symbols)`` of a C-contiguous ``int32`` array in one pass; ``symbols`` is
    flat (reshape it), ``None`` when a state is negative. An empty array raises numpy's
    ``ValueError``, as PyInform's ``np.amax`` does."""
    if xs.size == 0:
        np.amax(xs)
    return _entrobot.pi_narrow(xs)


def bounds(xs: np.ndarray) -> tuple[int, int]:
    """``(min, max)`` of a C-contiguous ``int32`` array in one pass, without a copy: for the
    ``pi_*`` functions, which read PyInform's ``int32`` arrays as they are. An empty array
    raises numpy's ``ValueError``, as PyInform's ``np.amax`` does."""
    if xs.size == 0:
        np.amax(xs)
    return _entrobot.pi_range(xs)


def common(*arrays: np.ndarray) -> list[np.ndarray]:
    """The symbol arrays in one dtype (the widest)."""
    dtype = np.result_type(*arrays)
    return [a if a.dtype == dtype else a.astype(dtype) for a in arrays]


def check_history(lo: int, n: int, m: int, b: int, k: int) -> None:
    """Inform's checks of block entropy, active information and entropy rate (``lo``: the
    smallest state)."""
    if n < 1:
        raise InformError(ENOINITS)
    if m < 2:
        raise InformError(ESHORTSERIES)
    if b < 2:
        raise InformError(EBASE)
    if k == 0:
        raise InformError(EKZERO)
    if m <= k:
        raise InformError(EKLONG)
    # The base is one more than the largest state, so no state can exceed it (EBADSTATE).
    check_negative(lo)


def history_series(series, k, local=False):
    """A series of block entropy, active information or entropy rate as Inform takes it —
    PyInform's conversion and refusals, then Inform's checks: ``(symbols, n, m, b, k)``; the
    symbols flat, narrowed for the global measures, PyInform's ``int32`` array itself for the
    local ones (``pi_*``)."""
    xs = np.ascontiguousarray(series, np.int32)
    if xs.ndim == 0:
        raise ValueError("empty timeseries")
    elif xs.ndim > 2:
        raise ValueError("dimension greater than 2")
    if local:
        lo, hi = bounds(xs)
        a = xs.reshape(-1)
    else:
        lo, hi, a = scan(xs)
    b = max(2, hi + 1)
    n, m = runs(xs)
    k = ulong(k)
    check_history(lo, n, m, b, k)
    return a, n, m, b, k


def check_negative(*lows: int) -> None:
    """``ENEGSTATE`` if any smallest state is negative."""
    if any(lo < 0 for lo in lows):
        raise InformError(ENEGSTATE)
