"""Information measures of discrete series, from the Rust crate ``entrobot-info``.

Call shapes follow PyInform where it has the measure (``block_entropy(series, k)``,
``active_info(series, k)``, ``transfer_entropy(source, target, k)``, each with
``local=False``); values are in bits. A series is a 1-D list or numpy integer array of
non-negative symbols; a 2-D array is an ensemble, one run per row: counts pool over the runs and
windows never cross from one run into the next. Local values come back as a numpy array of the
input's dimensionality (one row per run for 2-D input). Errors are ``ValueError`` with the Rust
message.

Conditional measures name the condition by keyword: ``conditional_entropy(x, given=y)`` is
``H(x | y)``, ``conditional_mutual_info(x, y, given=z)`` is ``I(x; y | z)`` and
``transfer_entropy(source, target, k, given=c)`` conditions on ``c``. (PyInform's
``conditional_entropy(xs, ys)`` is ``H(ys | xs)``, condition first: to port PyInform code
unchanged, use :mod:`entrobot.compat.pyinform`.)

Where the native API differs from PyInform on edge cases (:mod:`entrobot.compat.pyinform`
behaves exactly as PyInform on all of them):

- A measure needs one window, not two: the block entropy of a series of exactly ``k``
  symbols is ``0.0`` — ``block_entropy([1], 1)`` and ``block_entropy([0, 1], 2)`` — where
  PyInform raises ``InformError`` ("timeseries is too short" for one symbol, "history length
  is too long" for ``k`` of them). When no window fits, ``ValueError``. (The other measures'
  windows are ``k + 1`` long, so their limits are PyInform's.)
- A one-row 2-D array is an ensemble of one run, the same series as the 1-D array:
  ``mutual_info([[0, 1, 0]], [0, 1, 0])`` is ``mutual_info([0, 1, 0], [0, 1, 0])`` (PyInform
  raises ``ValueError``, "timeseries lengths do not match").
- Values are never ``-0.0``: the local values of a constant series are ``+0.0`` (PyInform's
  local block entropy gives ``-0.0``, Inform's ``−log2(1)``), and information values within
  ``1e-13`` bits of zero are exactly ``0.0``.
- Local values keep the input's rank: a 1-D series gives a 1-D array (PyInform's block
  entropy, active information, entropy rate and transfer entropy give one row, ``(1, m − k)``).
"""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np

from . import _entrobot
from ._local import combine, local_cmi, local_entropy, windows

__all__ = [
    "ESTIMATORS",
    "active_info",
    "block_entropies",
    "block_entropy",
    "block_entropy_rate",
    "conditional_entropy",
    "conditional_mutual_info",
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
    loc = local_entropy(windows(a, k))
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
    # h(next | past) = h(past, next) − h(past)
    loc = local_entropy(windows(a, k + 1))
    if k:
        loc = loc - local_entropy(windows(a[:, :-1], k))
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


def _given(caller: str, args: tuple[Any, ...], given: Any, local: Any) -> tuple[Any, Any]:
    """The condition of a conditional measure: the ``given`` keyword, or (deprecated) the old
    positional form ``caller(x, y[, local])``."""
    if args:
        if given is not None or len(args) > 2:
            raise TypeError(f"{caller}() takes the condition once, as given=")
        warnings.warn(
            f"{caller}(x, y) is deprecated: write {caller}(x, given=y) (the same H(x | y))",
            DeprecationWarning,
            stacklevel=3,
        )
        given = args[0]
        if len(args) == 2:
            local = args[1]
    if given is None:
        raise TypeError(f"{caller}() missing the keyword argument 'given' (the condition)")
    return given, local


def _condition(given: Any, like: np.ndarray) -> np.ndarray:
    c, _ = _as_series(given, "given")
    if c.shape != like.shape:
        raise ValueError(f"given: shape {c.shape} differs from {like.shape}")
    return c


def conditional_entropy(
    x: Any, *args: Any, given: Any = None, local: bool = False
) -> float | np.ndarray:
    """Conditional entropy ``H(x | given) = H(x, given) − H(given)``, in bits: what is left
    unknown of ``x`` once ``given`` is known.

    >>> conditional_entropy([0, 0, 1, 1], given=[0, 1, 0, 1])  # independent: H(x)
    1.0
    >>> conditional_entropy([0, 0, 1, 1], given=[0, 0, 1, 1])  # x is a function of given
    0.0

    The positional form ``conditional_entropy(x, y)`` (the same ``H(x | y)``) is deprecated
    and warns. PyInform's ``conditional_entropy(xs, ys)`` is ``H(ys | xs)``, the other way
    round.
    """
    given, local = _given("conditional_entropy", args, given, local)
    a, b, one_d = _pair(x, given, "x", "given")
    value = _entrobot.conditional_entropy(a, b)
    if not local:
        return value
    # h(x | y) = h(x, y) − h(y)
    loc = local_entropy(combine([a, b])) - local_entropy(b)
    return loc[0] if one_d else loc


def conditional_mutual_info(x: Any, y: Any, *, given: Any) -> float:
    """Conditional mutual information ``I(x; y | given)``, in bits.

    >>> conditional_mutual_info([0, 1, 0, 1], [0, 1, 1, 0], given=[0, 0, 1, 1])
    1.0
    """
    a, b, _ = _pair(x, y, "x", "y")
    c = _condition(given, a)
    dtype = np.promote_types(a.dtype, c.dtype)
    return _entrobot.conditional_mutual_info(a.astype(dtype), b.astype(dtype), c.astype(dtype))


def transfer_entropy(
    source: Any, target: Any, k: int, local: bool = False, *, given: Any = None
) -> float | np.ndarray:
    """Transfer entropy ``source → target`` with target history ``k``:
    ``I(source_{t−1}; target_t | target^(k)_{t−1})``, in bits; with ``given=c`` (a series
    shaped like the target) the conditional transfer entropy
    ``I(source_{t−1}; target_t | target^(k)_{t−1}, c_{t−1})``.

    >>> source = [0, 1, 1, 0, 1, 0, 0, 1, 1, 0]
    >>> target = [0] + source[:-1]  # the source, one step later
    >>> round(transfer_entropy(source, target, 1), 6)
    0.983861
    >>> transfer_entropy(source, target, 1, given=source)  # the source itself: nothing left
    0.0
    """
    k = _check_k(k)
    a, b, one_d = _pair(source, target, "source", "target")
    if given is None:
        if local:
            return _shape_local(_entrobot.local_transfer_entropy(a, b, k), a.shape[0], one_d)
        return _entrobot.transfer_entropy(a, b, k)
    c = _condition(given, b)
    if local:
        n = a.shape[1]
        if k == 0 or n <= k:
            _entrobot.transfer_entropy(a, b, k)  # the core's error for this k
        past = windows(b[:, :-1], k)
        loc = local_cmi(a[:, k - 1 : n - 1], b[:, k:], combine([past, c[:, k - 1 : n - 1]]))
        return loc[0] if one_d else loc
    dtype = np.promote_types(a.dtype, c.dtype)
    return _entrobot.conditional_transfer_entropy(
        a.astype(dtype), b.astype(dtype), c.astype(dtype), k
    )
