"""Conditional entropy (PyInform's ``pyinform.conditionalentropy``): note PyInform's argument
order, ``conditional_entropy(xs, ys)`` is ``H(ys | xs)`` — the condition comes first."""

from __future__ import annotations

import numpy as np

from ... import _entrobot
from ._core import check_negative, combine, local_entropy, symbols


def conditional_entropy(xs, ys, local=False):
    """``H(ys | xs)`` of aligned series (same shape; 2-D arrays are pooled), in bits;
    ``local=True`` gives one value per time step, in the shape of ``xs``.

    >>> conditional_entropy([0, 0, 1, 1, 1, 1, 0, 0, 0], [1, 0, 0, 1, 0, 0, 1, 0, 0])  # doctest: +ELLIPSIS
    0.89998...
    """
    us = np.ascontiguousarray(xs, dtype=np.int32)
    vs = np.ascontiguousarray(ys, dtype=np.int32)
    if us.shape != vs.shape:
        raise ValueError("timeseries lengths do not match")
    bx, by = max(2, np.amax(us) + 1), max(2, np.amax(vs) + 1)  # ValueError if empty
    check_negative(us, vs)
    u, v = us.reshape(-1), vs.reshape(-1)
    if local is True:
        # h(y | x) = h(x, y) − h(x)
        return (local_entropy(combine([u, v])) - local_entropy(u)).reshape(us.shape)
    a, b = symbols(v, int(max(bx, by)) - 1), symbols(u, int(max(bx, by)) - 1)
    dtype = np.promote_types(a.dtype, b.dtype)
    return _entrobot.conditional_entropy(a.astype(dtype), b.astype(dtype))
