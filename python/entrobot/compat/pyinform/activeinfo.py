"""Active information storage ``I(x^(k)_{t−1}; x_t)`` (PyInform's ``pyinform.activeinfo``)."""

from __future__ import annotations

import numpy as np

from ... import _entrobot
from ._core import check_history, runs, scan, ulong


def active_info(series, k, local=False):
    """Active information of ``series`` (1-D, or 2-D: one run per row) with history ``k``, in
    bits; ``local=True`` gives one value per window, shape ``(n, m − k)``.

    >>> active_info([0, 0, 1, 1, 1, 1, 0, 0, 0], k=2)  # doctest: +ELLIPSIS
    0.30595...
    """
    xs = np.ascontiguousarray(series, np.int32)
    if xs.ndim == 0:
        raise ValueError("empty timeseries")
    elif xs.ndim > 2:
        raise ValueError("dimension greater than 2")
    lo, hi, a = scan(xs)
    b = max(2, hi + 1)
    n, m = runs(xs)
    k = ulong(k)
    check_history(lo, n, m, b, k)
    if local is True:
        return _entrobot.pi_local_active_info(a, n, m, b, k).reshape(n, m - k)
    return _entrobot.active_info(a.reshape(n, m), k)
