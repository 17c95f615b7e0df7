"""Transfer entropy ``source → target`` with target history ``k``, optionally conditioned on
background series (PyInform's ``pyinform.transferentropy``)."""

from __future__ import annotations

import numpy as np

from ... import _entrobot
from ._core import bounds, check_negative, common, runs, scan, ulong
from .error import EKLONG, EKZERO, ENOINITS, ESHORTSERIES, InformError

_SHAPE = "condition has a shape that's inconsistent with the source and target"


def _count(cs, xs):
    """How many background series ``cs`` holds (PyInform's ``z``)."""
    return 1 if cs.ndim == 1 or (cs.ndim == 2 and xs.ndim == 2) else cs.shape[0]


def transfer_entropy(source, target, k, condition=None, local=False):
    """``I(source_{t−1}; target_t | target^(k)_{t−1}, condition_{t−1})`` in bits: ``source`` and
    ``target`` 1-D, or 2-D (one run per row); ``condition`` one series shaped like them, or a
    stack of such series (one more dimension). ``local=True`` gives one value per window,
    shape ``(n, m − k)``.

    >>> transfer_entropy([0, 1, 1, 1, 1, 0, 0, 0, 0], [0, 0, 1, 1, 1, 1, 0, 0, 0], k=2)  # doctest: +ELLIPSIS
    0.67926...
    """
    ys = np.ascontiguousarray(source, np.int32)
    xs = np.ascontiguousarray(target, np.int32)
    cs = np.ascontiguousarray(condition, np.int32) if condition is not None else None
    if xs.shape != ys.shape:
        raise ValueError("source and target timeseries are different shapes")
    elif xs.ndim > 2:
        raise ValueError("source and target have too great a dimension; must be 2 or less")
    if cs is None:
        pass
    elif cs.ndim == 1 and cs.shape != xs.shape:
        raise ValueError(_SHAPE)
    elif cs.ndim == 2 and xs.ndim == 1 and cs.shape[1:] != xs.shape:
        raise ValueError(_SHAPE)
    elif cs.ndim == 2 and xs.ndim == 2 and cs.shape != xs.shape:
        raise ValueError(_SHAPE)
    elif cs.ndim == 3 and cs.shape[1:] != xs.shape:
        raise ValueError(_SHAPE)
    elif cs.ndim > 3:
        raise ValueError("condition has too great a dimension; must be 3 or less")
    if cs is None and local is not True:
        # PyInform's b from the largest state of every series (numpy's ValueError if one is
        # empty), then the narrowed symbols to the native measure.
        lx, hx, dst = scan(xs)
        ly, hy, src = scan(ys)
        n, m = runs(xs)
        k = ulong(k)
        _check(n, m, k)
        check_negative(ly, lx)
        src, dst = common(src, dst)
        return _entrobot.transfer_entropy(src.reshape(n, m), dst.reshape(n, m), k)
    # The rest reads PyInform's int32 arrays as they are: numpy's ValueError for an empty one,
    # Inform's checks of the shapes, then one pass that counts the windows with PyInform's b
    # guessed and checked on the way (b = 0); only when the guess fails, the states' range
    # first (ENEGSTATE) and a second pass with the base.
    for a in (xs, ys) if cs is None else (xs, ys, cs):
        if a.size == 0:
            np.amax(a)
    n, m = runs(xs)
    k = ulong(k)
    _check(n, m, k)
    flat = (ys.reshape(-1), xs.reshape(-1))
    conds = [] if cs is None else list(cs.reshape(_count(cs, xs), n * m))  # each series, flat
    te = _entrobot.pi_transfer_entropy(*flat, conds, n, m, 0, k, local is True)
    if te is None:
        lx, hx = bounds(xs)
        ly, hy = bounds(ys)
        lc, hc = bounds(cs) if cs is not None else (0, 0)
        check_negative(ly, lx, lc)
        b = max(2, hx + 1, hy + 1, hc + 1)
        te = _entrobot.pi_transfer_entropy(*flat, conds, n, m, b, k, local is True)
    # Inform's local values, or (with a condition) their mean.
    return te.reshape(n, m - k) if local is True else te


def _check(n, m, k):
    """Inform's checks of the shapes, in its order (the base covers every state, so EBADSTATE
    cannot occur; ENEGSTATE comes after these)."""
    if n < 1:
        raise InformError(ENOINITS)
    if m < 2:
        raise InformError(ESHORTSERIES)
    if m <= k:
        raise InformError(EKLONG)
    if k == 0:
        raise InformError(EKZERO)
