"""Conditional entropy (PyInform's ``pyinform.conditionalentropy``): note PyInform's argument
order, ``conditional_entropy(xs, ys)`` is ``H(ys | xs)`` — the condition comes first."""

from __future__ import annotations

import numpy as np

from ... import _entrobot
from ._core import bounds, check_negative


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
    if us.size == 0 or vs.size == 0:
        np.amax(us), np.amax(vs)  # PyInform's ValueError
    if local is not True:
        # States all in 0..255 (the usual case): the joint counts straight from the arrays.
        ce = _entrobot.pi_conditional_entropy_bytes(us, vs)
        if ce is not None:
            return ce
    else:
        # One pass counting the steps with PyInform's base guessed and checked on the way (no
        # range pass first); only when that fails, the checks and the base below.
        ce = _entrobot.pi_conditional_entropy(us.reshape(-1), vs.reshape(-1), us.size, 0, True)
        if ce is not None:
            return ce.reshape(us.shape)
    lx, hx = bounds(us)
    ly, hy = bounds(vs)
    check_negative(lx, ly)
    # Inform's log2(count(x) / count(x, y)) at each step (one base for the joint code), or
    # their mean, from PyInform's int32 arrays as they are.
    b = max(2, hx + 1, hy + 1)
    ce = _entrobot.pi_conditional_entropy(us.reshape(-1), vs.reshape(-1), us.size, b, local is True)
    return ce.reshape(us.shape) if local is True else ce
