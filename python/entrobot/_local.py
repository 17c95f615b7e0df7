"""Local values by identities over the Rust core's local mutual information, on window
codes built here with numpy (every count and logarithm is the core's): the local entropy of a
variable is ``i(x; x) = −log2 p(x)``, a local conditional mutual information is
``i(a; b | c) = i(a; (b, c)) − i(a; c)``. Shared by :mod:`entrobot.info` and the PyInform
layer."""

from __future__ import annotations

import numpy as np

from . import _entrobot


def symbols(a: np.ndarray, top: int | None = None) -> np.ndarray:
    """A non-negative integer array as the 2-D unsigned array the core takes (1-D: one run);
    ``top``, the largest symbol, when the caller knows it already (saves a pass)."""
    a = np.asarray(a)
    if a.ndim < 2:
        a = a.reshape(1, -1)
    if top is None:
        top = int(a.max()) if a.size else 0
    dtype = np.uint8 if top < 2**8 else np.uint32 if top < 2**32 else np.uint64
    return np.ascontiguousarray(a, dtype=dtype)


def combine(columns: list[np.ndarray]) -> np.ndarray:
    """One code per position for the tuple of equally shaped non-negative arrays (mixed radix;
    exact ranks of the distinct tuples when the radix product would not fit in 63 bits)."""
    columns = [np.asarray(c, dtype=np.int64) for c in columns]
    shape = columns[0].shape
    radices = [int(c.max()) + 1 if c.size else 1 for c in columns]
    if float(np.prod([float(r) for r in radices])) < 2.0**62:
        code = np.zeros(shape, dtype=np.int64)
        for c, r in zip(columns, radices):
            code = code * r + c
        return code
    stacked = np.stack([c.ravel() for c in columns], axis=1)
    _, inverse = np.unique(stacked, axis=0, return_inverse=True)
    return inverse.reshape(shape).astype(np.int64)


def windows(a: np.ndarray, length: int) -> np.ndarray:
    """Codes of every window of ``length`` symbols of each run (rows kept)."""
    w = a.shape[1] - length + 1
    return combine([a[:, j : j + w] for j in range(length)])


def _pair(x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    a, b = symbols(x), symbols(y)
    dtype = np.promote_types(a.dtype, b.dtype)
    return a.astype(dtype, copy=False), b.astype(dtype, copy=False)


def local_mi(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """The core's local mutual information of two equally shaped code arrays, in that shape."""
    a, b = _pair(x, y)
    return np.asarray(_entrobot.local_mutual_info(a, b), dtype=np.float64).reshape(np.shape(x))


def local_entropy(x: np.ndarray) -> np.ndarray:
    """``−log2 p(x)`` at each position, pooled over the whole array."""
    return local_mi(x, x)


def local_cmi(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """``i(a; b | c)`` at each position."""
    return local_mi(a, combine([b, c])) - local_mi(a, c)
