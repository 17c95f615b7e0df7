"""Relative entropy (Kullback–Leibler divergence) of the state distributions of two series
(PyInform's ``pyinform.relativeentropy``)."""

from __future__ import annotations

import numpy as np

from ... import _entrobot
from ._core import check_negative, common, scan


def relative_entropy(xs, ys, local=False):
    """``D(p_xs || p_ys)`` of the distributions of states of ``xs`` and ``ys`` (same shape;
    2-D arrays are pooled), in bits: NaN where ``ys`` never takes a state that ``xs`` takes.
    ``local=True`` gives ``log2 p_xs(s) / p_ys(s)`` for every state ``s`` of ``0 … b − 1``
    (``b`` one more than the largest state of either series): an array of length ``b``.

    >>> relative_entropy([0, 0, 1, 1, 1, 1, 0, 0, 0], [1, 0, 0, 1, 0, 0, 1, 0, 0])  # doctest: +ELLIPSIS
    0.03833...
    """
    us = np.ascontiguousarray(xs, dtype=np.int32)
    vs = np.ascontiguousarray(ys, dtype=np.int32)
    if us.shape != vs.shape:
        raise ValueError("timeseries lengths do not match")
    if us.size == 0 or vs.size == 0:
        np.amax(us), np.amax(vs)  # PyInform's ValueError
    # States all in 0..255 (the usual case): the counts straight from the int32 arrays.
    re = _entrobot.pi_relative_entropy_bytes(us, vs, local is True)
    if re is not None:
        return re
    lx, hx, a = scan(us)
    ly, hy, c = scan(vs)
    b = max(2, hx + 1, hy + 1)
    check_negative(lx, ly)
    a, c = common(a, c)
    return _entrobot.pi_relative_entropy(a, c, b, local is True)
