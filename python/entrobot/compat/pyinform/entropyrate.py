"""Entropy rate ``H(x_t | x^(k)_{t−1})`` (PyInform's ``pyinform.entropyrate``)."""

from __future__ import annotations

from ... import _entrobot
from ._core import history_series


def entropy_rate(series, k, local=False):
    """Entropy rate of ``series`` (1-D, or 2-D: one run per row) with history ``k``, in bits;
    ``local=True`` gives one value per window, shape ``(n, m − k)``.

    >>> entropy_rate([0, 0, 1, 1, 1, 1, 0, 0, 0], k=2)  # doctest: +ELLIPSIS
    0.67926...
    """
    a, n, m, b, k = history_series(series, k, local is True)
    if local is True:
        return _entrobot.pi_local_entropy_rate(a, n, m, b, k).reshape(n, m - k)
    return _entrobot.entropy_rate(a.reshape(n, m), k)
