"""Transfer entropy ``source → target`` with target history ``k``, optionally conditioned on
background series (PyInform's ``pyinform.transferentropy``)."""

from __future__ import annotations

import numpy as np

from ... import _entrobot
from ._core import combine, local_cmi, runs, symbols, ulong, windows
from .error import EKLONG, EKZERO, ENEGSTATE, ENOINITS, ESHORTSERIES, InformError

_SHAPE = "condition has a shape that's inconsistent with the source and target"


def _conditions(cs, xs):
    """The background series as a list of arrays shaped like the target."""
    if cs.ndim == 1 or (cs.ndim == 2 and xs.ndim == 2):
        return [cs.reshape(xs.shape)]
    return [cs[u] for u in range(cs.shape[0])]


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
    if cs is None:
        b = max(2, max(np.amax(xs), np.amax(ys)) + 1)
    else:
        b = max(2, max(np.amax(xs), np.amax(ys), np.amax(cs)) + 1)
    n, m = runs(xs)
    k = ulong(k)
    # Inform's checks, in its order (the base covers every state, so EBADSTATE cannot occur).
    if n < 1:
        raise InformError(ENOINITS)
    if m < 2:
        raise InformError(ESHORTSERIES)
    if m <= k:
        raise InformError(EKLONG)
    if k == 0:
        raise InformError(EKZERO)
    for a in (ys, xs) if cs is None else (ys, xs, cs):
        if a.size and int(a.min()) < 0:
            raise InformError(ENEGSTATE)

    # One base for every series (PyInform's b), so one dtype and no extra passes.
    src, dst = symbols(ys, int(b) - 1), symbols(xs, int(b) - 1)
    dtype = src.dtype
    if cs is None:
        if local is True:
            te = _entrobot.local_transfer_entropy(src, dst, k)
            return np.asarray(te, dtype=np.float64).reshape(n, m - k)
        return _entrobot.transfer_entropy(src, dst, k)
    # The background states at one time step, as one variable.
    conds = _conditions(cs, xs)
    back = conds[0].reshape(n, m) if len(conds) == 1 else combine([c.reshape(n, m) for c in conds])
    if local is True:
        past = windows(dst[:, :-1], k)  # the target's k states before each predicted one
        return local_cmi(src[:, k - 1 : m - 1], dst[:, k:], combine([past, back[:, k - 1 : m - 1]]))
    cond = symbols(back, int(b) - 1) if len(conds) == 1 else symbols(back)
    dtype = np.promote_types(dtype, cond.dtype)
    return _entrobot.conditional_transfer_entropy(
        src.astype(dtype), dst.astype(dtype), cond.astype(dtype), k
    )
