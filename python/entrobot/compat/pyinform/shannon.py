"""Shannon's measures on :class:`~entrobot.compat.pyinform.dist.Dist` distributions, in any
base ``b`` (PyInform's ``pyinform.shannon``): each is the value in bits from the Rust core
divided by ``log2(b)``, as Inform computes it, so ``b < 0`` gives NaN and ``b = 0`` gives 0;
an invalid distribution (no observation) gives NaN."""

from __future__ import annotations

import math

import numpy as np

from ... import _entrobot


def _per_base(bits: float, b) -> float:
    with np.errstate(divide="ignore", invalid="ignore"):
        return float(np.float64(bits) / np.log2(np.float64(b)))


def _bits(p) -> float:
    return _entrobot.plugin_entropy_counts(p._histogram.astype(np.uint64)) if p.valid() else math.nan


def entropy(p, b=2.0):
    """``H(p)``.

    >>> from entrobot.compat.pyinform.dist import Dist
    >>> entropy(Dist([1, 1, 1, 1]))
    2.0
    """
    return _per_base(_bits(p), b)


def mutual_info(p_xy, p_x, p_y, b=2.0):
    """``I(X; Y) = H(X) + H(Y) − H(X, Y)`` from the joint and the two marginals."""
    return _per_base(_bits(p_x) + _bits(p_y) - _bits(p_xy), b)


def conditional_entropy(p_xy, p_y, b=2.0):
    """``H(X | Y) = H(X, Y) − H(Y)`` from the joint and the marginal of the condition."""
    return _per_base(_bits(p_xy) - _bits(p_y), b)


def conditional_mutual_info(p_xyz, p_xz, p_yz, p_z, b=2.0):
    """``I(X; Y | Z) = H(X, Z) + H(Y, Z) − H(X, Y, Z) − H(Z)``."""
    return _per_base(_bits(p_xz) + _bits(p_yz) - _bits(p_xyz) - _bits(p_z), b)


def relative_entropy(p, q, b=2.0):
    """``D(p || q)``: NaN if either is invalid, their supports differ in size, or ``q`` gives
    zero probability to an event ``p`` observed."""
    if not (p.valid() and q.valid()) or len(p) != len(q):
        return math.nan
    bits = _entrobot.relative_entropy_counts(
        p._histogram.astype(np.uint64), q._histogram.astype(np.uint64)
    )
    return _per_base(bits, b)
