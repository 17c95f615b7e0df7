"""Entropy rate ``H(x_t | x^(k)_{t−1})`` (PyInform's ``pyinform.entropyrate``)."""

from __future__ import annotations

import numpy as np

from ... import _entrobot
from ._core import history_series, runs, ulong


def entropy_rate(series, k, local=False):
    """Entropy rate of ``series`` (1-D, or 2-D: one run per row) with history ``k``, in bits;
    ``local=True`` gives one value per window, shape ``(n, m − k)``.

    >>> entropy_rate([0, 0, 1, 1, 1, 1, 0, 0, 0], k=2)  # doctest: +ELLIPSIS
    0.67926...
    """
    if local is not True:
        # Inform's checks that need no state first; then one pass over PyInform's int32 array
        # counting the windows with PyInform's base guessed and checked (no copy). Only when
        # that fails (or a check would), the checked path below.
        xs = np.ascontiguousarray(series, np.int32)
        if 1 <= xs.ndim <= 2 and xs.size > 0:
            n, m = runs(xs)
            h = ulong(k)
            if n >= 1 and m >= 2 and h != 0 and m > h:
                er = _entrobot.pi_entropy_rate(xs.reshape(-1), n, m, h)
                if er is not None:
                    return er
        series = xs
    a, n, m, b, k = history_series(series, k, local is True)
    if local is True:
        return _entrobot.pi_local_entropy_rate(a, n, m, b, k).reshape(n, m - k)
    return _entrobot.entropy_rate(a.reshape(n, m), k)
