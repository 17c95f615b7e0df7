"""The multivariable measures of entrobot.info against Inform 1.0.1's unit-test values (the
data the Rust crate is validated on, crates/info/tests/inform_values/)."""

import json
import math
import pathlib

import numpy as np
import pytest

from entrobot import info

VALUES = pathlib.Path(__file__).resolve().parents[2] / "crates" / "info" / "tests" / "inform_values"


def load(name):
    return json.loads((VALUES / name).read_text())


def near(got, want, what=""):
    assert got == pytest.approx(want, abs=1e-6), what


def test_separable_info_matches_inform():
    cases = load("separable_info.json")["cases"]
    assert len(cases) == 38
    for c in cases:
        target = np.array(c["target"])
        sources = [np.array(s) for s in c["sources"]]
        k = c["k"]
        near(info.separable_info(sources, target, k), c["want"], c)
        local = info.separable_info(sources, target, k, local=True)
        assert local.shape == (target.shape[0], target.shape[1] - k)
        near(local.mean(), c["want"], c)
    # a 1-D target gives 1-D local values; sources as one array (variables × time)
    x = [0, 1, 1, 0, 1, 0, 0, 1]
    y = [1, 1, 0, 1, 0, 0, 1, 0]
    loc = info.separable_info(np.array([x, y]), x, 2, local=True)
    assert loc.shape == (6,)
    near(loc.mean(), info.separable_info([x, y], x, 2))


def test_separable_info_errors():
    x = [0, 1, 1, 0, 1, 0]
    with pytest.raises(ValueError, match="too few sources"):
        info.separable_info([], x, 1)
    with pytest.raises(ValueError, match="differs"):
        info.separable_info([[0, 1, 1]], x, 1)
    with pytest.raises(ValueError):
        info.separable_info([x], x, 0)


def test_information_flow_matches_inform():
    cases = load("information_flow.json")["cases"]
    assert len(cases) == 33
    for c in cases:
        src = [np.array(v) for v in c["src"]]
        dst = [np.array(v) for v in c["dst"]]
        back = [np.array(v) for v in c["back"]]
        near(info.information_flow(src, dst, back), c["want"], c)


def test_information_flow_groups_and_errors():
    a, b, s = [1, 1, 1, 0, 0, 0], [0, 0, 0, 1, 1, 1], [0, 0, 1, 1, 0, 0]
    near(info.information_flow(a, b), 1.0)
    near(info.information_flow([a, s], b, background=[s]), info.information_flow(a, b, [s]))
    with pytest.raises(ValueError, match="at least one variable"):
        info.information_flow([], b)
    with pytest.raises(ValueError, match="mismatched lengths"):
        info.information_flow(a, [0, 1])


def test_integration_evidence_matches_inform():
    data = load("integration.json")
    assert len(data["evidence"]) == 9 and len(data["evidence_part"]) == 12
    for c in data["evidence"]:
        lo, hi = info.integration_evidence(c["series"])
        assert lo.shape == (len(c["series"][0]),)
        for g, w in zip(lo, c["min"]):
            near(g, w, c)
        for g, w in zip(hi, c["max"]):
            near(g, w, c)
    for c in data["evidence_part"]:
        e = info.integration_evidence_part(c["series"], c["parts"])
        for g, w in zip(e, c["want"]):
            near(g, w, c)
        if c["parts"] is None:
            near(info.integration(c["series"]), float(np.mean(e)))


def test_integration_ensembles_and_errors():
    x = np.array([[0, 1, 1, 0], [1, 0, 0, 1]])
    lo, hi = info.integration_evidence(np.stack([x, x]))
    assert lo.shape == hi.shape == (2, 4)
    assert (lo > 0).all()
    near(info.integration([x, x]), 1.0)
    with pytest.raises(ValueError, match="too few variables"):
        info.integration([[0, 1, 1]])
    with pytest.raises(ValueError, match="invalid partitioning"):
        info.integration_evidence_part([[0, 1], [1, 0]], parts=[1, 1])


def test_pid_matches_inform():
    data = load("pid.json")
    for c in data["cases"]:
        lattice = info.pid(c["stimulus"], c["responses"])
        by_name = {n.sources: n for n in lattice}
        for mask, imin, pi in zip(c["nodes"], c["imin"], c["pi"]):
            name = tuple(sorted(tuple(i for i in range(8) if m >> i & 1) for m in mask))
            node = by_name[name]
            near(node.imin, imin, (c["name"], name))
            near(node.pi, pi, (c["name"], name))
    for n, h in data["hasse"].items():
        lattice = info.pid([1] * 10, [[1] * 10] * int(n))
        assert len(lattice) == h["size"]
        assert sum(len(node.above) for node in lattice) == h["covers"]
        assert all(b < i for i, node in enumerate(lattice) for b in node.below)
    for c in data["sum_rule"]:
        lattice = info.pid(c["stimulus"], c["responses"])
        near(sum(n.pi for n in lattice), lattice[-1].imin)
        joint = info.black_box(c["responses"])
        near(lattice[-1].imin, info.mutual_info(c["stimulus"], joint))


def test_pid_errors_and_repr():
    with pytest.raises(ValueError, match="at least one variable"):
        info.pid([0, 1], [])
    with pytest.raises(ValueError, match="at most 4 sources"):
        info.pid([0, 1], [[0, 1]] * 5)
    with pytest.raises(ValueError, match="differs"):
        info.pid([0, 1, 1], [[0, 1]])
    node = info.pid([0, 1, 1, 0], [[0, 1, 0, 1], [0, 0, 1, 1]])[-1]
    assert repr(node) == "PIDNode({0,1}, imin=1, pi=1)"
    assert node.sources == ((0, 1),) and node.pi == 1.0


def test_black_box_matches_inform():
    data = load("black_box.json")
    assert len(data["black_box"]) == 44
    for c in data["black_box"]:
        got = info.black_box(
            [np.array(v) for v in c["series"]], c["history"], c["future"], bases=c["bases"]
        )
        assert got.dtype == np.uint64
        assert got.tolist() == c["want"], c
    for c in data["black_box_parts"]:
        got = info.black_box_parts(c["series"], c["parts"])
        assert [g.tolist() for g in got] == c["want"]
    for c in data["black_box_parts_invalid"]:
        with pytest.raises(ValueError):
            info.black_box_parts(c["series"], c["parts"])
    with pytest.raises(ValueError, match="symbol 2 outside alphabet of size 2"):
        info.black_box([[0, 2, 1]], bases=[2])
    with pytest.raises(ValueError, match="window of length 4"):
        info.black_box([0, 1, 1], history=[4])


def test_partitions_match_inform():
    data = load("black_box.json")
    for n, p in data["partitions"].items():
        all_ = info.partitions(int(n))
        assert all_[0] == (0,) * int(n)
        assert [list(x) for x in all_[1:]] == p["parts"]
    assert [len(info.partitions(n)) for n in range(1, 10)] == data["bell_numbers"][:9]
    assert info.partitions(0) == []
    with pytest.raises(ValueError, match="at most 12"):
        info.partitions(13)


def test_transition_matrix_and_effective_info_match_inform():
    for c in load("tpm.json")["cases"]:
        got = info.transition_matrix(np.array(c["runs"]))
        assert got.shape == (len(c["want"]),) * 2
        np.testing.assert_allclose(got, c["want"], atol=1e-6)
    assert info.transition_matrix([0, 1, 0], b=3).shape == (3, 3)
    data = load("effective_info.json")
    for c in data["cases"]:
        near(info.effective_info(c["tpm"], c["intervention"]), c["want"], c)
    for c in data["invalid"]:
        what = "TPM row" if c["error"] == "tpm" else "intervention"
        with pytest.raises(ValueError, match=f"invalid {what}"):
            info.effective_info(c["tpm"], c["intervention"])
    with pytest.raises(ValueError, match="2-D"):
        info.effective_info([0.5, 0.5])


def test_effective_info_of_the_empirical_tpm_is_active_info():
    rng = np.random.default_rng(3)
    x = rng.integers(0, 3, size=500)
    tpm = info.transition_matrix(x)
    p = np.bincount(x[:-1], minlength=3) / (len(x) - 1)
    near(info.effective_info(tpm, p), info.active_info(x, 1))
    assert math.isclose(info.effective_info(np.eye(4)), 2.0)


def test_multivariable_measures_match_dit(vectors):
    data = json.loads((vectors / "multivariable_dit.json").read_text())
    for c in data["pid"]:
        by_name = {frozenset(n.sources): n for n in info.pid(c["stimulus"], c["sources"])}
        assert len(by_name) == len(c["nodes"])
        for n in c["nodes"]:
            node = by_name[frozenset(tuple(s) for s in n["sources"])]
            assert node.imin == pytest.approx(n["imin"], abs=1e-9)
            assert node.pi == pytest.approx(n["pi"], abs=1e-9)
    for c in data["integration"]:
        assert info.integration(c["variables"]) == pytest.approx(c["integration"], abs=1e-9)
    for c in data["flow"]:
        got = info.information_flow(c["source"], c["target"], c["background"])
        assert got == pytest.approx(c["flow"], abs=1e-9)
    for c in data["effective_info"]:
        got = info.effective_info(c["tpm"], c["intervention"])
        assert got == pytest.approx(c["effective_info"], abs=1e-9)
    for c in data["separable"]:
        got = info.separable_info(c["sources"], c["target"], c["k"])
        assert got == pytest.approx(c["separable_info"], abs=1e-9)
