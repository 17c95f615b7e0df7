"""Information measures of discrete series, from the Rust crate ``entrobot-info``.

Call shapes follow PyInform where it has the measure (``block_entropy(series, k)``,
``active_info(series, k)``, ``transfer_entropy(source, target, k)``, each with
``local=False``); values are in bits. A series is a 1-D list or numpy integer array of
non-negative symbols; a 2-D array is an ensemble, one run per row: counts pool over the runs and
windows never cross from one run into the next. Local values come back as a numpy array of the
input's dimensionality (one row per run for 2-D input). Errors are ``ValueError`` with the Rust
message.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import _entrobot

__all__ = [
    "ESTIMATORS",
    "active_info",
    "block_entropies",
    "block_entropy",
    "block_entropy_rate",
    "conditional_entropy",
    "entropy",
    "entropy_rate",
    "excess_entropy",
    "mutual_info",
    "transfer_entropy",
]

#: The names of the entropy estimators accepted by :func:`entropy`.
ESTIMATORS: tuple[str, ...] = tuple(_entrobot.estimators())


def _as_series(x: Any, what: str = "series") -> tuple[np.ndarray, bool]:
    """``x`` as a 2-D C-contiguous unsigned array, and whether it was 1-D."""
    a = np.asarray(x)
    if a.dtype == object or a.dtype.kind not in "biu":
        if a.size == 0 and a.dtype.kind == "f":
            a = a.astype(np.int64)
        else:
            raise ValueError(f"{what}: expected integer symbols, got dtype {a.dtype}")
    if a.ndim == 1:
        one_d = True
        a = a[np.newaxis, :]
    elif a.ndim == 2:
        one_d = False
    else:
        raise ValueError(f"{what}: expected a 1-D series or a 2-D ensemble, got {a.ndim} dimensions")
    if a.size and a.dtype.kind == "i" and int(a.min()) < 0:
        raise ValueError(f"{what}: symbols must be non-negative, found {int(a.min())}")
    top = int(a.max()) if a.size else 0
    dtype = np.uint8 if top < 2**8 else np.uint32 if top < 2**32 else np.uint64
    return np.ascontiguousarray(a, dtype=dtype), one_d


def _pair(x: Any, y: Any, wx: str, wy: str) -> tuple[np.ndarray, np.ndarray, bool]:
    a, one_a = _as_series(x, wx)
    b, one_b = _as_series(y, wy)
    if a.shape != b.shape:
        raise ValueError(f"{wx} and {wy}: shapes {a.shape} and {b.shape} differ")
    dtype = np.promote_types(a.dtype, b.dtype)
    return a.astype(dtype, copy=False), b.astype(dtype, copy=False), one_a and one_b


def _shape_local(values: list[float], rows: int, one_d: bool) -> np.ndarray:
    v = np.asarray(values, dtype=np.float64)
    return v if one_d else v.reshape(rows, -1)


def _check_k(k: Any, name: str = "k") -> int:
    if isinstance(k, bool) or not hasattr(k, "__index__"):
        raise TypeError(f"{name} must be an integer, not {type(k).__name__}")
    k = int(k)
    if k < 0:
        raise ValueError(f"{name} = {k}: must not be negative")
    return k


def _windows(a: np.ndarray, length: int) -> np.ndarray:
    """Codes of every window of ``length`` of each run (rows kept), as one int per window."""
    b = int(max(2, int(a.max()) + 1)) if a.size else 2
    n = a.shape[1] - length + 1
    codes = np.zeros((a.shape[0], max(n, 0)), dtype=np.float64 if b**length >= 2**62 else np.int64)
    for j in range(length):
        codes = codes * b + a[:, j : j + n]
    return codes


def _local_from_codes(joint: np.ndarray, cond: np.ndarray | None) -> np.ndarray:
    """``-log2 p(joint)`` or ``-log2 p(joint | cond)`` per window, pooled over runs."""
    _, inv, cnt = np.unique(joint.ravel(), return_inverse=True, return_counts=True)
    p = cnt[inv] / joint.size
    if cond is None:
        return (-np.log2(p)).reshape(joint.shape)
    _, cinv, ccnt = np.unique(cond.ravel(), return_inverse=True, return_counts=True)
    pc = ccnt[cinv] / cond.size
    return (-np.log2(p / pc)).reshape(joint.shape) + 0.0


def entropy(series: Any, estimator: str = "plugin") -> float:
    """Entropy ``H(X)`` of the symbols, with an estimator of :data:`ESTIMATORS`."""
    a, _ = _as_series(series)
    return _entrobot.entropy(a, estimator)


def block_entropy(series: Any, k: int, local: bool = False) -> float | np.ndarray:
    """Block entropy ``H(k)`` over the overlapping windows of length ``k``."""
    k = _check_k(k)
    a, one_d = _as_series(series)
    value = _entrobot.block_entropy(a, k)
    if not local:
        return value
    loc = _local_from_codes(_windows(a, k), None)
    return loc[0] if one_d else loc


def block_entropies(series: Any, k: int) -> list[float]:
    """``[H(1), …, H(k)]``."""
    a, _ = _as_series(series)
    return _entrobot.block_entropies(a, _check_k(k))


def block_entropy_rate(series: Any, k: int) -> float:
    """``H(k) − H(k − 1)``, each over its own windows (not :func:`entropy_rate`)."""
    a, _ = _as_series(series)
    return _entrobot.block_entropy_rate(a, _check_k(k))


def entropy_rate(series: Any, k: int, local: bool = False) -> float | np.ndarray:
    """Entropy rate ``H(x_t | x^(k)_{t−1})`` over the ``n − k`` windows of length ``k + 1``."""
    k = _check_k(k)
    a, one_d = _as_series(series)
    value = _entrobot.entropy_rate(a, k)
    if not local:
        return value
    loc = _local_from_codes(_windows(a, k + 1), _windows(a[:, :-1], k) if k else None)
    return loc[0] if one_d else loc


def active_info(series: Any, k: int, local: bool = False) -> float | np.ndarray:
    """Active information storage ``I(x^(k)_{t−1}; x_t)``."""
    k = _check_k(k)
    a, one_d = _as_series(series)
    if local:
        return _shape_local(_entrobot.local_active_info(a, k), a.shape[0], one_d)
    return _entrobot.active_info(a, k)


def excess_entropy(series: Any, k: int) -> float:
    """Excess entropy ``I(past k; future k)`` over the ``n − 2k + 1`` windows of length ``2k``."""
    a, _ = _as_series(series)
    return _entrobot.excess_entropy(a, _check_k(k))


def mutual_info(xs: Any, ys: Any, local: bool = False) -> float | np.ndarray:
    """Mutual information ``I(X; Y)``."""
    a, b, one_d = _pair(xs, ys, "xs", "ys")
    if local:
        return _shape_local(_entrobot.local_mutual_info(a, b), a.shape[0], one_d)
    return _entrobot.mutual_info(a, b)


def conditional_entropy(xs: Any, ys: Any, local: bool = False) -> float | np.ndarray:
    """Conditional entropy ``H(X | Y)`` (PyInform's argument order)."""
    a, b, one_d = _pair(xs, ys, "xs", "ys")
    value = _entrobot.conditional_entropy(a, b)
    if not local:
        return value
    base = int(max(2, int(a.max()) + 1)) if a.size else 2
    joint = b.astype(np.int64) * base + a
    loc = _local_from_codes(joint, b.astype(np.int64))
    return loc[0] if one_d else loc


def transfer_entropy(source: Any, target: Any, k: int, local: bool = False) -> float | np.ndarray:
    """Transfer entropy ``source → target`` with target history ``k``."""
    k = _check_k(k)
    a, b, one_d = _pair(source, target, "source", "target")
    if local:
        return _shape_local(_entrobot.local_transfer_entropy(a, b, k), a.shape[0], one_d)
    return _entrobot.transfer_entropy(a, b, k)
