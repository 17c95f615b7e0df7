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

The rest of Inform's measures take several variables — a sequence of series (or one array
whose first axis indexes the variables): :func:`separable_info`, :func:`information_flow`,
:func:`integration`, :func:`integration_evidence`, :func:`integration_evidence_part`,
:func:`pid`, :func:`black_box`, :func:`black_box_parts`; :func:`partitions` enumerates
partitionings, :func:`transition_matrix` and :func:`effective_info` work on transition
probability matrices.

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
    "PIDNode",
    "active_info",
    "black_box",
    "black_box_parts",
    "block_entropies",
    "block_entropy",
    "block_entropy_rate",
    "conditional_entropy",
    "conditional_mutual_info",
    "effective_info",
    "entropy",
    "entropy_rate",
    "excess_entropy",
    "information_flow",
    "integration",
    "integration_evidence",
    "integration_evidence_part",
    "mutual_info",
    "partitions",
    "pid",
    "separable_info",
    "transfer_entropy",
    "transition_matrix",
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


# --------------------------------------------------------------------------------------------
# Measures over several variables (Inform's separable information, information flow,
# integration, partial information decomposition, black-boxing, partitions, transition
# matrices and effective information).
#
# A *variable* is a series (1-D) or an ensemble (2-D, one run per row); several variables are
# given as a sequence of them or as one array whose first axis indexes the variables
# (variables × time, or variables × runs × time). All variables of one call have one shape.


def _variables(xs: Any, what: str, *, allow_empty: bool = False) -> tuple[list[np.ndarray], bool]:
    """``xs`` as a list of 2-D ``uint64`` arrays of one shape, and whether they were 1-D."""
    if isinstance(xs, np.ndarray):
        items = [xs] if xs.ndim == 1 else list(xs)
    else:
        items = list(xs)
        if items and all(np.ndim(v) == 0 for v in items):
            items = [items]  # one flat series
    if not items:
        if allow_empty:
            return [], True
        raise ValueError(f"{what}: expected at least one variable")
    out, shapes, one_d = [], set(), True
    for i, v in enumerate(items):
        a, one = _as_series(v, f"{what}[{i}]")
        one_d = one_d and one
        shapes.add(a.shape)
        out.append(np.ascontiguousarray(a, dtype=np.uint64))
    if len(shapes) > 1:
        raise ValueError(f"{what}: the variables have different shapes {sorted(shapes)}")
    return out, one_d


def _target(x: Any, what: str) -> tuple[np.ndarray, bool]:
    a, one_d = _as_series(x, what)
    return np.ascontiguousarray(a, dtype=np.uint64), one_d


def _shape_steps(values: list[float], like: np.ndarray, one_d: bool) -> np.ndarray:
    v = np.asarray(values, dtype=np.float64)
    return v if one_d else v.reshape(like.shape[0], -1)


def separable_info(sources: Any, target: Any, k: int, local: bool = False) -> float | np.ndarray:
    """Separable information into ``target`` from ``sources`` (a sequence of series shaped like
    the target), target history ``k``, in bits: the active information of the target plus the
    transfer entropy from each source, over the ``n − k`` windows of each run. With
    ``local=True``, one value per window (shaped like :func:`active_info`'s local values).

    >>> source = [0, 1, 1, 0, 1, 0, 0, 1, 1, 0]
    >>> target = [0] + source[:-1]
    >>> s = separable_info([source], target, 1)
    >>> abs(s - (active_info(target, 1) + transfer_entropy(source, target, 1))) < 1e-12
    True
    """
    k = _check_k(k)
    t, one_d = _target(target, "target")
    srcs, _ = _variables(sources, "sources", allow_empty=True)
    for i, s in enumerate(srcs):
        if s.shape != t.shape:
            raise ValueError(f"sources[{i}]: shape {s.shape} differs from the target's {t.shape}")
    if local:
        return _shape_steps(_entrobot.local_separable_info(srcs, t, k), t, one_d)
    return _entrobot.separable_info(srcs, t, k)


def information_flow(source: Any, target: Any, background: Any = ()) -> float:
    """Information flow from the ``source`` variables to the ``target`` variables given the
    ``background`` variables (Inform's ``inform_information_flow``), in bits: the same-time
    conditional mutual information ``I(A; B | S)`` of their joint states, all time steps of
    all runs pooled; ``I(A; B)`` without background. Each group is one series or a sequence of
    them.

    >>> a, b, s = [1, 1, 1, 0, 0, 0], [0, 0, 0, 1, 1, 1], [0, 0, 1, 1, 0, 0]
    >>> round(information_flow(a, b), 12), round(information_flow(s, a, background=b), 12)
    (1.0, 0.0)
    """
    src, _ = _variables(source, "source")
    dst, _ = _variables(target, "target")
    back, _ = _variables(background, "background", allow_empty=True)
    return _entrobot.information_flow(src, dst, back)


def integration(variables: Any) -> float:
    """Integration (multi-information, total correlation) ``Σ H(X_i) − H(X_1, …, X_n)`` of two or
    more variables, in bits.

    >>> integration([[0, 1, 1, 0], [0, 1, 1, 0], [0, 1, 1, 0]])  # 3 H(x) − H(x)
    2.0
    """
    v, _ = _variables(variables, "variables")
    return _entrobot.integration(v)


def integration_evidence(variables: Any) -> tuple[np.ndarray, np.ndarray]:
    """``(minimum, maximum)`` local evidence of integration of two or more variables over all
    their partitionings into at least two parts (Inform's ``inform_integration_evidence``), in
    bits, one value per time step (arrays shaped like one variable). The evidence for a
    partitioning is ``log2 p(x_t) / Π_j p(part_j at t)``; see :func:`integration_evidence_part`.

    >>> lo, hi = integration_evidence([[1, 1, 0], [1, 0, 1], [0, 1, 1]])
    >>> [round(float(v), 6) for v in lo], [round(float(v), 6) for v in hi]
    ([0.584963, 0.584963, 0.584963], [1.584963, 1.584963, 1.584963])
    """
    v, one_d = _variables(variables, "variables")
    lo, hi = _entrobot.integration_evidence(v)
    return _shape_steps(lo, v[0], one_d), _shape_steps(hi, v[0], one_d)


def integration_evidence_part(variables: Any, parts: Any = None) -> np.ndarray:
    """Local evidence of integration for one partitioning of the variables, in bits:
    ``parts[i]`` is the part of variable ``i`` (labels ``0..k``, each used, see
    :func:`partitions`); ``None`` is the finest partitioning (every variable alone).

    >>> e = integration_evidence_part([[1, 1, 0], [1, 0, 1], [0, 1, 1]], parts=[0, 1, 1])
    >>> [round(float(x), 6) for x in e]
    [0.584963, 0.584963, 1.584963]
    """
    v, one_d = _variables(variables, "variables")
    p = None if parts is None else [_check_k(x, "parts[i]") for x in parts]
    return _shape_steps(_entrobot.integration_evidence_part(v, p), v[0], one_d)


class PIDNode(tuple):
    """One node of a partial information decomposition: ``(sources, imin, pi, below, above)``.

    ``sources`` is the antichain as a tuple of tuples of source indices (``((0,), (1,))`` is the
    redundancy of sources 0 and 1, ``((0, 1),)`` their synergy), ``imin`` its Williams–Beer
    ``I_min`` and ``pi`` its partial information, in bits; ``below`` and ``above`` are the
    indices of the nodes directly below and above it in the list :func:`pid` returns.
    """

    __slots__ = ()

    def __new__(cls, sources: Any, imin: float, pi: float, below: Any, above: Any) -> "PIDNode":
        return super().__new__(
            cls, (tuple(tuple(s) for s in sources), imin, pi, tuple(below), tuple(above))
        )

    sources = property(lambda self: self[0], doc="the antichain of source sets")
    imin = property(lambda self: self[1], doc="I_min of the node, bits")
    pi = property(lambda self: self[2], doc="partial information of the node, bits")
    below = property(lambda self: self[3], doc="indices of the nodes directly below")
    above = property(lambda self: self[4], doc="indices of the nodes directly above")

    def __repr__(self) -> str:
        name = "".join("{" + ",".join(map(str, s)) + "}" for s in self.sources)
        return f"PIDNode({name}, imin={self.imin:.6g}, pi={self.pi:.6g})"


def pid(stimulus: Any, sources: Any) -> list[PIDNode]:
    """Partial information decomposition of what 1 to 4 ``sources`` (series shaped like the
    stimulus) carry about ``stimulus``, on the Williams–Beer redundancy lattice with ``I_min``
    (Inform's ``inform_pid``), in bits. Returns the lattice nodes in a topological order: the
    redundancy of all sources first, all sources jointly last. The ``pi`` of all nodes sum to
    ``I(stimulus; all sources)``.

    >>> lattice = pid([0, 1, 1, 0], [[0, 1, 0, 1], [0, 0, 1, 1]])  # XOR
    >>> [(n.sources, n.pi) for n in lattice]
    [(((0,), (1,)), 0.0), (((0,),), 0.0), (((1,),), 0.0), (((0, 1),), 1.0)]
    """
    s, _ = _target(stimulus, "stimulus")
    r, _ = _variables(sources, "sources")
    for i, x in enumerate(r):
        if x.shape != s.shape:
            raise ValueError(f"sources[{i}]: shape {x.shape} differs from the stimulus's {s.shape}")
    return [PIDNode(*n) for n in _entrobot.pid(s, r)]


def _bases(bases: Any, n: int) -> list[int] | None:
    if bases is None:
        return None
    b = [_check_k(x, "bases[i]") for x in bases]
    if len(b) != n:
        raise ValueError(f"bases: {len(b)} given for {n} variables")
    return b


def _lengths(v: Any, name: str) -> list[int] | None:
    return None if v is None else [_check_k(x, f"{name}[i]") for x in v]


def black_box(
    variables: Any, history: Any = None, future: Any = None, *, bases: Any = None
) -> np.ndarray:
    """Black-boxes variables into one (Inform's ``inform_black_box``): at time ``t`` the state
    is the joint state of each variable's block of ``history[i]`` symbols before ``t`` (default
    1) and ``future[i]`` symbols from ``t`` on (default 0), ``t`` running from
    ``max(1, max history)`` to ``n − max future``. Blocks are read base ``bases[i]`` (default:
    the variable's ``max(2, max + 1)``), oldest symbol most significant; the first variable is
    most significant. Returns ``uint64`` codes, one row per run for 2-D variables.

    >>> black_box([[0, 1, 1, 0, 1], [1, 1, 0, 0, 1]]).tolist()  # 2·x + y
    [1, 3, 2, 0, 3]
    >>> black_box([0, 1, 1, 0, 1], history=[2]).tolist()  # blocks 01, 11, 10, 01
    [1, 3, 2, 1]
    """
    v, one_d = _variables(variables, "variables")
    runs, _ = _entrobot.black_box(
        v, _lengths(history, "history"), _lengths(future, "future"), _bases(bases, len(v))
    )
    out = np.asarray(runs, dtype=np.uint64).reshape(len(runs), -1)
    return out[0] if one_d else out


def black_box_parts(variables: Any, parts: Any, *, bases: Any = None) -> list[np.ndarray]:
    """Black-boxes the variables of each part of a partitioning (Inform's
    ``inform_black_box_parts``): ``parts[i]`` is the part of variable ``i``; a lone member is
    kept as it is, several are coded as by :func:`black_box`. Returns one array per part.

    >>> [p.tolist() for p in black_box_parts([[0, 1, 1], [1, 0, 1], [0, 0, 1]], [0, 1, 0])]
    [[0, 2, 3], [1, 0, 1]]
    """
    v, one_d = _variables(variables, "variables")
    p = [_check_k(x, "parts[i]") for x in parts]
    out = []
    for runs, _ in _entrobot.black_box_parts(v, p, _bases(bases, len(v))):
        a = np.asarray(runs, dtype=np.uint64).reshape(len(runs), -1)
        out.append(a[0] if one_d else a)
    return out


def partitions(n: int) -> list[tuple[int, ...]]:
    """Every partitioning of ``n`` variables as part labels (Inform's partition enumeration):
    restricted growth strings in lexicographic order, from the coarsest ``(0, …, 0)`` to the
    finest ``(0, 1, …, n − 1)``; Bell(n) of them (at most ``n = 12``).

    >>> partitions(3)
    [(0, 0, 0), (0, 0, 1), (0, 1, 0), (0, 1, 1), (0, 1, 2)]
    """
    return [tuple(p) for p in _entrobot.partitions(_check_k(n, "n"))]


def transition_matrix(series: Any, b: int | None = None) -> np.ndarray:
    """Transition probability matrix of a series or ensemble (Inform's ``inform_tpm``): row
    ``i`` is the distribution of the symbol after each ``i`` (transitions within runs), over
    the states ``0..b`` (default ``max(2, max + 1)``). A state never followed by another has a
    row of zeros.

    >>> transition_matrix([0, 0, 1, 1, 0, 1, 0, 1, 1, 1]).tolist()
    [[0.25, 0.75], [0.4, 0.6]]
    """
    a, _ = _target(series, "series")
    return np.asarray(
        _entrobot.transition_matrix(a, None if b is None else _check_k(b, "b")), dtype=np.float64
    )


def effective_info(tpm: Any, intervention: Any = None) -> float:
    """Effective information of a transition probability matrix under an intervention
    distribution (uniform by default), in bits (Inform's ``inform_effective_info``, Hoel et
    al.): the mean Kullback–Leibler divergence of the rows from the effect distribution.

    >>> effective_info([[0, 0, 1, 0], [1, 0, 0, 0], [0, 0, 0, 1], [0, 1, 0, 0]])
    2.0
    """
    m = np.asarray(tpm, dtype=np.float64)
    if m.ndim != 2:
        raise ValueError(f"tpm: expected a 2-D matrix, got {m.ndim} dimensions")
    p = None if intervention is None else np.asarray(intervention, dtype=np.float64).tolist()
    return _entrobot.effective_info(m.tolist(), p)
