"""Edge cases of entrobot.compat.pyinform against what the real PyInform 0.2.0 returned or
raised on them (recorded as data by data/record_pyinform_edges.py): series no longer than the
history, one-row 2-D against 1-D arrays, constant series, empty and negative input, and local
values of small random series. Local values must be PyInform's bits (Inform's formulas, the
sign of zero included); global values agree to 1e-12 and have PyInform's sign of zero. The
native API's documented differences on the same inputs are tested at the end."""

import importlib
import json
import math
from pathlib import Path

import numpy as np
import pytest

from entrobot import info
from entrobot.compat.pyinform.error import InformError

CASES = json.loads((Path(__file__).parent / "data" / "pyinform_edges.json").read_text())


def _id(case):
    return f"{case['function']}-{CASES.index(case)}"


def _call(case):
    module = importlib.import_module(f"entrobot.compat.pyinform.{case['module']}")
    return getattr(module, case["function"])(*case["args"], **case["kwargs"])


def _bits(x: float) -> tuple:
    """A float by its bits (nan equal to nan, -0.0 unequal to 0.0)."""
    return ("nan",) if math.isnan(x) else (x, math.copysign(1.0, x))


@pytest.mark.parametrize("case", [c for c in CASES if "raises" in c], ids=_id)
def test_compat_raises_as_pyinform(case):
    want = case["raises"]
    kind = InformError if want["type"] == "InformError" else ValueError
    with pytest.raises(kind) as e:
        _call(case)
    assert type(e.value).__name__ == want["type"]
    assert str(e.value) == want["message"]


@pytest.mark.parametrize("case", [c for c in CASES if "result" in c], ids=_id)
def test_compat_returns_as_pyinform(case):
    want, got = case["result"], _call(case)
    if "shape" in want:
        assert isinstance(got, np.ndarray) and got.dtype == np.float64
        assert list(got.shape) == want["shape"]
        assert [_bits(v) for v in got.ravel().tolist()] == [_bits(float(v)) for v in want["values"]]
    else:
        assert not isinstance(got, np.ndarray)
        value = float(want["value"])
        assert got == pytest.approx(value, abs=1e-12, nan_ok=True)
        if value == 0.0:
            assert math.copysign(1.0, got) == math.copysign(1.0, value)


def test_local_block_entropy_of_a_constant_series_is_negative_zero_as_in_pyinform():
    # Inform's −log2(s/N) with s = N: the compat layer keeps PyInform's −0.0 ...
    from entrobot.compat.pyinform import block_entropy

    got = block_entropy([3, 3, 3, 3], 2, local=True)
    assert got.shape == (1, 3) and np.all(got == 0.0) and np.all(np.signbit(got))
    # ... the native API never returns −0.0 (a documented difference).
    native = info.block_entropy([3, 3, 3, 3], 2, local=True)
    assert native.shape == (3,) and np.all(native == 0.0) and not np.any(np.signbit(native))


# The native API on the same inputs: each documented difference from PyInform.
def test_native_block_entropy_needs_one_window_not_two():
    assert info.block_entropy([1], 1) == 0.0  # PyInform: InformError "timeseries is too short"
    assert info.block_entropy([0, 1], 2) == 0.0  # PyInform: "history length is too long"
    with pytest.raises(ValueError, match="window"):
        info.active_info([0, 1], 2)  # as PyInform, which raises "history length is too long"
    with pytest.raises(ValueError, match="window"):
        info.block_entropy([0, 1], 3)  # no window at all: an error, as in PyInform


def test_native_one_row_2d_and_1d_are_the_same_series():
    # PyInform refuses the shape mismatch (ValueError); the native API reads a one-row 2-D
    # array as an ensemble of one run, the same series.
    x, y = [0, 1, 0, 1, 1], [0, 1, 1, 1, 0]
    assert info.mutual_info([x], y) == info.mutual_info(x, y)
    assert info.conditional_entropy([x], given=y) == info.conditional_entropy(x, given=y)
    assert info.transfer_entropy([x], y, 1) == info.transfer_entropy(x, y, 1)


def test_native_local_values_of_a_constant_series_are_positive_zero():
    c = [1, 1, 1, 1, 1]
    for got in (
        info.block_entropy(c, 1, local=True),
        info.entropy_rate(c, 1, local=True),
        info.active_info(c, 1, local=True),
        info.mutual_info(c, c, local=True),
        info.conditional_entropy(c, given=c, local=True),
        info.transfer_entropy(c, c, 1, local=True),
    ):
        assert np.all(got == 0.0) and not np.any(np.signbit(got)), got


def test_native_local_values_of_a_1d_series_are_1d():
    # PyInform returns shape (1, m − k + 1) for a 1-D series' local block entropy, active
    # information, entropy rate and transfer entropy; the native API keeps the input's rank.
    assert info.block_entropy([0, 1, 1, 0], 2, local=True).shape == (3,)
    assert info.active_info([0, 1, 1, 0], 1, local=True).shape == (3,)
    assert info.block_entropy([[0, 1, 1, 0]], 2, local=True).shape == (1, 3)
