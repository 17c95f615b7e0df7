"""Coalescing: renumber the states of a series ``0 … b − 1`` in increasing order (PyInform's
``pyinform.utils.coalesce``)."""

from __future__ import annotations

import numpy as np

from ..error import ESHORTSERIES, InformError


def coalesce_series(series):
    """``(coalesced, b)``: every state replaced by its rank among the distinct states (an
    ``int32`` array of the series' shape), and the number of distinct states.

    >>> coalesce_series([2, 9, 2, 5])
    (array([0, 2, 0, 1], dtype=int32), 3)
    """
    xs = np.ascontiguousarray(series, dtype=np.int32)
    if xs.size == 0:
        raise InformError(ESHORTSERIES)
    states, ranks = np.unique(xs.reshape(-1), return_inverse=True)
    return ranks.astype(np.int32).reshape(xs.shape), int(states.size)
