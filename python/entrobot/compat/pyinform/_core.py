"""What the PyInform modules share: Inform's argument checks (the codes Inform 1.0.1 sets, in
its order); local values come from :mod:`entrobot._local`."""

from __future__ import annotations

from ctypes import c_ulong

import numpy as np

from ..._local import combine, local_cmi, local_entropy, local_mi, symbols, windows
from .error import EBASE, EKLONG, EKZERO, ENEGSTATE, ENOINITS, ESHORTSERIES, InformError

__all__ = [
    "check_history",
    "check_negative",
    "combine",
    "local_cmi",
    "local_entropy",
    "local_mi",
    "runs",
    "symbols",
    "ulong",
    "windows",
]


def ulong(k) -> int:
    """``k`` as Inform receives it (a C ``unsigned long``: negative values wrap around)."""
    return c_ulong(k).value


def runs(xs: np.ndarray) -> tuple[int, int]:
    """``(n, m)``: runs and their length, as PyInform passes them."""
    return (1, xs.shape[0]) if xs.ndim == 1 else xs.shape


def check_history(xs: np.ndarray, n: int, m: int, b: int, k: int) -> None:
    """Inform's checks of block entropy, active information and entropy rate."""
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
    if xs.size and int(xs.min()) < 0:
        raise InformError(ENEGSTATE)


def check_negative(*arrays: np.ndarray) -> None:
    for a in arrays:
        if a.size and int(a.min()) < 0:
            raise InformError(ENEGSTATE)
