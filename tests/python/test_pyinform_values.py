"""PyInform's hand-computed expected values (recorded from its test files as data, see
data/README.md) against entrobot.compat.pyinform, and the native API where it expresses the
same quantity."""

import importlib
import json
import math
from pathlib import Path

import numpy as np
import pytest

from entrobot import info
from entrobot.compat.pyinform.dist import Dist

CASES = json.loads((Path(__file__).parent / "data" / "pyinform_values.json").read_text())


def _arg(v):
    return Dist(v["dist"]) if isinstance(v, dict) and "dist" in v else v


def _call(case, module):
    f = getattr(module, case["function"])
    args = [_arg(a) for a in case["args"]]
    kwargs = {k: _arg(v) for k, v in case["kwargs"].items()}
    out = f(*args, **kwargs)
    return float(np.mean(out)) if case["reduce"] == "mean" else float(out)


def _id(case):
    return f"{case['module']}.{case['function']}-{CASES.index(case)}"


@pytest.mark.parametrize("case", CASES, ids=_id)
def test_compat_matches_pyinform_expected_value(case):
    module = importlib.import_module(f"entrobot.compat.pyinform.{case['module']}")
    got = _call(case, module)
    assert got == pytest.approx(case["expected"], abs=0.5 * 10 ** -case["places"])


# The native API's name for each PyInform measure, with PyInform's arguments mapped onto it.
def _native(case):
    a, kw = case["args"], dict(case["kwargs"])
    local = kw.pop("local", False)
    name = case["function"]
    if case["module"] == "shannon" or name == "relative_entropy":
        return None
    if name in ("block_entropy", "active_info", "entropy_rate"):
        series = a[0]
        k = a[1] if len(a) > 1 else kw.pop("k")
        return lambda: getattr(info, name)(series, k, local=local)
    if name == "mutual_info":
        return lambda: info.mutual_info(np.ravel(a[0]), np.ravel(a[1]), local=local)
    if name == "conditional_entropy":  # PyInform's H(ys | xs)
        return lambda: info.conditional_entropy(np.ravel(a[1]), given=np.ravel(a[0]), local=local)
    if name == "transfer_entropy":
        src, dst = a[0], a[1]
        k = a[2] if len(a) > 2 else kw.pop("k")
        cond = kw.pop("condition", None)
        if cond is not None and np.asarray(cond).ndim != np.asarray(dst).ndim:
            return None  # several background series: the native API takes one condition
        return lambda: info.transfer_entropy(src, dst, k, local=local, given=cond)
    return None


NATIVE = [c for c in CASES if _native(c) is not None]


@pytest.mark.parametrize("case", NATIVE, ids=_id)
def test_native_api_matches_pyinform_expected_value(case):
    out = _native(case)()
    got = float(np.mean(out)) if case["reduce"] == "mean" else float(out)
    assert not math.isnan(got)
    assert got == pytest.approx(case["expected"], abs=0.5 * 10 ** -case["places"])


def test_the_recorded_values_cover_every_pyinform_measure():
    covered = {(c["module"], c["function"]) for c in CASES}
    for m, f in [
        ("activeinfo", "active_info"),
        ("blockentropy", "block_entropy"),
        ("conditionalentropy", "conditional_entropy"),
        ("entropyrate", "entropy_rate"),
        ("mutualinfo", "mutual_info"),
        ("relativeentropy", "relative_entropy"),
        ("transferentropy", "transfer_entropy"),
        ("shannon", "entropy"),
        ("shannon", "conditional_entropy"),
        ("shannon", "relative_entropy"),
    ]:
        assert (m, f) in covered
