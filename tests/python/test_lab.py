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
