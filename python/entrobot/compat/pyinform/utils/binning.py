"""Binning of continuous series (PyInform's ``pyinform.utils.binning``)."""

from __future__ import annotations

import math
import sys
from ctypes import c_double, c_int

import numpy as np

from ..error import EBIN, ESHORTSERIES, InformError

_TINY = 10.0 * sys.float_info.epsilon  # Inform refuses steps at or below 10·DBL_EPSILON


def _range(xs: np.ndarray) -> tuple[float, float, float]:
    flat = xs.reshape(-1)
    if flat.size == 0:
        raise InformError(ESHORTSERIES)
    # Inform scans from the first value with `<` comparisons: a leading NaN sticks, later
    # NaNs are skipped.
    if math.isnan(flat[0]):
        return math.nan, math.nan, math.nan
    lo, hi = float(np.nanmin(flat)), float(np.nanmax(flat))
    return hi - lo, lo, hi


def series_range(series):
    """``(max − min, min, max)`` of the values (``InformError`` if there is none).

    >>> series_range([1, 2, 3, 4])
    (3.0, 1.0, 4.0)
    """
    xs = np.ascontiguousarray(series, dtype=np.float64)
    return _range(xs)


def bin_series(series, b=None, step=None, bounds=None):
    """Bins ``series`` by exactly one of: ``b`` equal bins, bins of width ``step``, or the
    ``bounds`` between bins. Returns ``(binned, b, spec)``: the bin of every value (an
    ``int32`` array of the series' shape), the number of bins and the step or bounds used.

    >>> bin_series([1, 2, 3, 4, 5, 6], b=2)
    (array([0, 0, 0, 1, 1, 1], dtype=int32), 2, 2.5)
    """
    if b is None and step is None and bounds is None:
        raise ValueError("must provide either number of bins, step size, or bin boundaries")
    elif b is not None and step is not None:
        raise ValueError("cannot provide both number of bins and step size")
    elif b is not None and bounds is not None:
        raise ValueError("cannot provide both number of bins and bin boundaries")
    elif step is not None and bounds is not None:
        raise ValueError("cannot provide both step size and bin boundaries")
    xs = np.ascontiguousarray(series, dtype=np.float64)
    if b is not None:
        b = c_int(b).value
        if xs.size == 0:
            raise InformError(ESHORTSERIES)
        if b < 2:
            raise InformError(EBIN)
        rng, lo, hi = _range(xs)
        spec = rng / b
        if spec <= _TINY:
            raise InformError(EBIN)
        binned = np.floor((xs - lo) / spec).astype(np.int32) - (xs == hi)
        return binned.astype(np.int32), b, spec
    if step is not None:
        spec = step
        step = c_double(step).value
        if xs.size == 0:
            raise InformError(ESHORTSERIES)
        if step <= _TINY:
            raise InformError(EBIN)
        rng, lo, _ = _range(xs)
        b = int(math.ceil(rng / step))
        if math.fmod(rng, step) == 0.0:
            b += 1
        return np.floor((xs - lo) / step).astype(np.int32), b, spec
    spec = bounds
    edges = np.ascontiguousarray(bounds, dtype=np.float64).reshape(-1)
    if xs.size == 0:
        raise InformError(ESHORTSERIES)
    if edges.size == 0:
        raise InformError(EBIN)
    # The first bound above the value, in the order given (Inform does not sort them).
    below = xs.reshape(-1)[:, np.newaxis] < edges[np.newaxis, :]
    first = np.where(below.any(axis=1), below.argmax(axis=1), edges.size)
    binned = first.astype(np.int32).reshape(xs.shape)
    return binned, int(binned.max()) + 1, spec
