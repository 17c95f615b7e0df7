"""Entropy rate ``H(x_t | x^(k)_{t−1})`` (PyInform's ``pyinform.entropyrate``)."""

from __future__ import annotations

import numpy as np

from ... import _entrobot
from ._core import check_history, local_entropy, runs, symbols, ulong, windows


def entropy_rate(series, k, local=False):
    """Entropy rate of ``series`` (1-D, or 2-D: one run per row) with history ``k``, in bits;
    ``local=True`` gives one value per window, shape ``(n, m − k)``.

    >>> entropy_rate([0, 0, 1, 1, 1, 1, 0, 0, 0], k=2)  # doctest: +ELLIPSIS
    0.67926...
    """
    xs = np.ascontiguousarray(series, np.int32)
    if xs.ndim == 0:
        raise ValueError("empty timeseries")
    elif xs.ndim > 2:
        raise ValueError("dimension greater than 2")
    b = max(2, np.amax(xs) + 1)
    n, m = runs(xs)
    k = ulong(k)
    check_history(xs, n, m, b, k)
    a = symbols(xs, int(b) - 1)
    if local is True:
        # h(next | past) = h(past, next) − h(past), over the windows that have a next state.
        return local_entropy(windows(a, k + 1)) - local_entropy(windows(a[:, :-1], k))
    return _entrobot.entropy_rate(a, k)
