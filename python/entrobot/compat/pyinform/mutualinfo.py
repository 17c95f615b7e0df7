"""Mutual information ``I(X; Y)`` of aligned series (PyInform's ``pyinform.mutualinfo``)."""

from __future__ import annotations

import numpy as np

from ... import _entrobot
from ._core import check_negative, local_mi, symbols


def mutual_info(xs, ys, local=False):
    """Mutual information of ``xs`` and ``ys`` (same shape; 2-D arrays are pooled, as one long
    series), in bits; ``local=True`` gives one value per time step, in the shape of ``xs``.

    >>> mutual_info([0, 0, 1, 1, 1, 1, 0, 0, 0], [1, 1, 0, 0, 0, 0, 1, 1, 1])  # doctest: +ELLIPSIS
    0.99107...
    """
    us = np.ascontiguousarray(xs, dtype=np.int32)
    vs = np.ascontiguousarray(ys, dtype=np.int32)
    if us.shape != vs.shape:
        raise ValueError("timeseries lengths do not match")
    bx, by = max(2, np.amax(us) + 1), max(2, np.amax(vs) + 1)  # ValueError if empty
    check_negative(us, vs)
    u, v = us.reshape(-1), vs.reshape(-1)
    if local is True:
        return local_mi(u, v).reshape(us.shape)
    a, b = symbols(u, int(max(bx, by)) - 1), symbols(v, int(max(bx, by)) - 1)
    dtype = np.promote_types(a.dtype, b.dtype)
    return _entrobot.mutual_info(a.astype(dtype), b.astype(dtype))
