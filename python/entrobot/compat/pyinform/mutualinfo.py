"""Mutual information ``I(X; Y)`` of aligned series (PyInform's ``pyinform.mutualinfo``)."""

from __future__ import annotations

import numpy as np

from ... import _entrobot
from ._core import bounds, check_negative, common, scan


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
    if local is True:
        lx, hx = bounds(us)  # ValueError if empty
        ly, hy = bounds(vs)
        check_negative(lx, ly)
        # One base for the joint code: the values are those of Inform's bx, by.
        b = max(2, hx + 1, hy + 1)
        return _entrobot.pi_local_mutual_info(us.reshape(-1), vs.reshape(-1), us.size, b).reshape(
            us.shape
        )
    lx, hx, a = scan(us)  # ValueError if empty
    ly, hy, c = scan(vs)
    check_negative(lx, ly)
    a, c = common(a, c)
    return _entrobot.mutual_info(a.reshape(1, -1), c.reshape(1, -1))
