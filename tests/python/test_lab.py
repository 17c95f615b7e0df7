import pytest

import entrobot


def test_learn_records():
    doc = entrobot.learn(seed=1)
    assert doc["seed"] == 1 and doc["moves"] == 502
    assert len(doc["steps"]) == 502
    assert set(doc["steps"][0]) == {"t", "x", "y", "heading", "state", "state_name", "explore",
                                    "action", "reward", "policy"}
    assert sum(p["moves"] for p in doc["policies"]) == 502


def test_evaluate_and_reproduce():
    ev = entrobot.evaluate("none=F,FL=R,FR=A,FL+FR=A", evaluation_runs=5)
    assert ev["runs"] == 5 and len(ev["run_measures"]) == 5
    assert "total_reward" in ev["mean"] or ev["mean"]
    rep = entrobot.reproduce(evaluation_runs=3)
    assert rep["seed"] == 1
    assert len(rep["summary"]) == len(rep["policies"])
    assert len(rep["runs"]) == 3 * len(rep["policies"])
    assert len(rep["learning"]) == 502
    assert {f["id"] for f in rep["findings"]} >= {"C1"}


def test_requests_too_large_for_memory_are_refused_before_anything_is_allocated():
    # 10^11 learning moves, kept by learn and reproduce, are tens of terabytes; 2^52 runs'
    # measures too: a ValueError with the estimate, not an abort of the interpreter.
    with pytest.raises(ValueError, match=r"entrobot\.lab\.learn: learning\.moves = 100000000000 would take about"):
        entrobot.learn(learning_moves=10**11)
    with pytest.raises(ValueError, match=r"entrobot\.lab\.reproduce: .* would take about"):
        entrobot.reproduce(learning_moves=10**11)
    with pytest.raises(ValueError, match=r"entrobot\.lab\.evaluate: .* would take about"):
        entrobot.evaluate("none=F", evaluation_runs=2**52, evaluation_moves=1)
