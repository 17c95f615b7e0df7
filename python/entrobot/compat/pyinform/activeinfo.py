"""Active information storage ``I(x^(k)_{t−1}; x_t)`` (PyInform's ``pyinform.activeinfo``)."""

from __future__ import annotations

from ... import _entrobot
from ._core import history_series


def active_info(series, k, local=False):
    """Active information of ``series`` (1-D, or 2-D: one run per row) with history ``k``, in
    bits; ``local=True`` gives one value per window, shape ``(n, m − k)``.

    >>> active_info([0, 0, 1, 1, 1, 1, 0, 0, 0], k=2)  # doctest: +ELLIPSIS
    0.30595...
    """
    a, n, m, b, k = history_series(series, k, local is True)
    if local is True:
        return _entrobot.pi_local_active_info(a, n, m, b, k).reshape(n, m - k)
    return _entrobot.active_info(a.reshape(n, m), k)
