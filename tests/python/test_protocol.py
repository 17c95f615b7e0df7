"""entrobot.protocol and entrobot.sb3 with numpy only: hand-derived values on Gymnasium's
toy-text environments, a small tabular agent written here, the robot against the CLI binary,
and the bad inputs."""

from __future__ import annotations

import csv
import json
import math
import pathlib
import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest

import entrobot
from entrobot import protocol
from entrobot.protocol import Checkpointer, Policy

from conftest import entrobot_binary


def H(*counts: int) -> float:
    """Plug-in entropy (bits) of the counts, by hand."""
    n = sum(counts)
    return -sum(c / n * math.log2(c / n) for c in counts if c)


def lake() -> gym.Env:
    # 4x4 FrozenLake without slipping: SFFF / FHFH / FFFH / HFFG; actions 0 L, 1 D, 2 R, 3 U.
    return gym.make("FrozenLake-v1", is_slippery=False)


L, D, R, U = 0, 1, 2, 3
GOAL_PATH = {0: D, 4: D, 8: R, 9: R, 10: D, 14: R}


def right(obs):
    return R


def down(obs):
    return D


def to_goal(obs):
    return GOAL_PATH.get(int(obs), R)


# --- hand-checkable values on FrozenLake ---------------------------------------------------


def test_frozen_lake_by_hand(tmp_path):
    res = protocol.evaluate(lake, [right, down, to_goal], runs=3, moves=12, seed=5, out=tmp_path / "r")
    s = {row["checkpoint"]: row for row in res.summary}
    # Always right: 0, 1, 2, then stuck against the wall at 3 for the other 9 moves.
    assert s[1]["H_state_mean"] == pytest.approx(H(1, 1, 1, 9), abs=1e-12)
    assert s[1]["H_action_mean"] == 0.0
    assert s[1]["total_reward_mean"] == 0.0
    # Always down: 0, 4, 8, into the hole at 12 (episode ends, reset to 0): four times.
    assert s[2]["H_state_mean"] == pytest.approx(math.log2(3), abs=1e-12)
    assert s[2]["total_reward_mean"] == 0.0
    # To the goal in 6 moves (reward 1 on the last), twice: 6 states, D and R 3 each.
    assert s[3]["H_state_mean"] == pytest.approx(math.log2(6), abs=1e-12)
    assert s[3]["H_action_mean"] == pytest.approx(1.0, abs=1e-12)
    assert s[3]["total_reward_mean"] == 2.0
    assert s[3]["H_R0_mean"] == pytest.approx(H(10, 2), abs=1e-12)
    assert s[3]["H_R2_mean"] == pytest.approx(H(10, 2), abs=1e-12)  # distinct values 0 and 1
    assert "H_R1_mean" not in s[3]
    # States met by any checkpoint: 0 1 2 3 4 8 9 10 14 (the hole and goal end episodes).
    assert res.document["states_met"] == 9
    assert all(row["predicted_H_state"] == pytest.approx(math.log2(9)) for row in res.summary)
    assert s[1]["predicted_H_action"] == 0.0
    # to_goal over those 9 states: D at 0, 4, 10; R at the other 6.
    assert s[3]["predicted_H_action"] == pytest.approx(H(3, 6), abs=1e-12)

    # Effects (model §10): identical runs, so every standard error over all runs is 0.
    e = res.effect("learning_H_state")
    assert e["value"] == pytest.approx(math.log2(6) - H(1, 1, 1, 9), abs=1e-12)
    assert e["se"] == 0.0
    assert res.effect("learning_total_reward")["value"] == 2.0
    assert res.effect("learning_H_R1") == {
        "effect": "learning_H_R1", "unit": "bits", "value": None, "se": None, "measured": False
    }
    # Cross-fitted: lowest H(S) on the even runs (0, 2) is checkpoint 1, measured on run 1;
    # one odd run, so no standard error.
    rb = res.effect("rebound_H_state")
    assert rb["value"] == pytest.approx(math.log2(6) - H(1, 1, 1, 9), abs=1e-12)
    assert rb["se"] is None
    assert res.effect("reward_dip")["value"] == 0.0  # the best policy is the final one
    # Findings: C2s holds (lowest H(S) at 1, higher later); C3 does not (reward peaks at the
    # end); C1 does not (H(A) of policy 1 is 0: nothing is lower).
    holds = {f["id"]: f["holds"] for f in res.findings}
    assert holds == {"C1": False, "C2s": True, "C2a": True, "C3": False, "C4": False}

    # The files, read back and validated.
    back = protocol.read(tmp_path / "r")
    assert back.summary == res.summary and back.effects == res.effects
    names = sorted(p.name for p in (tmp_path / "r").iterdir())
    assert names == ["checkpoints.csv", "effects.csv", "findings.json", "manifest.json", "runs.csv", "summary.csv"]
    manifest = json.loads((tmp_path / "r" / "manifest.json").read_text())
    assert manifest["kind"] == "checkpoints" and manifest["env"] == "FrozenLake-v1"
    with open(tmp_path / "r" / "runs.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 9 and rows[0]["H_R1"] == ""
    with open(tmp_path / "r" / "checkpoints.csv") as f:
        assert [r["step"] for r in csv.DictReader(f)] == ["0", "1", "2"]


def test_reward_binnings_override():
    res = protocol.evaluate(
        lake, [to_goal], runs=1, moves=12, reward_binnings={"R0": lambda r: 0, "R2": [0.5]}
    )
    assert res.summary[0]["H_R0_mean"] == 0.0  # one label for every reward
    assert res.summary[0]["H_R2_mean"] == pytest.approx(H(10, 2), abs=1e-12)  # edge 0.5


def test_r2_bins_many_values():
    # Rewards 0, 1, …, 19 (20 distinct > 16): 10 equal-width bins over [0, 19], two values each.
    class Counter(gym.Env):
        observation_space = gym.spaces.Discrete(1)
        action_space = gym.spaces.Discrete(1)

        def reset(self, *, seed=None, options=None):
            super().reset(seed=seed)
            self.t = 0
            return 0, {}

        def step(self, a):
            self.t += 1
            return 0, float(self.t - 1), False, False, {}

    res = protocol.evaluate(Counter, [lambda o: 0], runs=1, moves=20)
    assert res.summary[0]["H_R2_mean"] == pytest.approx(math.log2(10), abs=1e-12)
    assert res.summary[0]["H_R0_mean"] == pytest.approx(H(1, 19), abs=1e-12)  # 0 vs positive
    assert res.summary[0]["total_reward_mean"] == 190.0
    assert "10 equal-width bins" in res.document["binnings"]["R2"]


def test_slippery_lake_is_reproducible_and_seeded_per_checkpoint():
    slippery = lambda: gym.make("FrozenLake-v1")  # noqa: E731
    a = protocol.evaluate(slippery, [right, to_goal], runs=4, moves=50, seed=3)
    b = protocol.evaluate(slippery, [right, to_goal], runs=4, moves=50, seed=3)
    assert a.runs == b.runs
    c = protocol.evaluate(slippery, [right, to_goal], runs=4, moves=50, seed=4)
    assert a.runs != c.runs
    # Checkpoint 2's runs draw from the streams of (seed, 2, run) whatever came before it.
    d = protocol.evaluate(slippery, [down, to_goal], runs=4, moves=50, seed=3)
    assert [r for r in a.runs if r["checkpoint"] == 2] == [r for r in d.runs if r["checkpoint"] == 2]
    assert [r for r in a.runs if r["checkpoint"] == 1] != [r for r in d.runs if r["checkpoint"] == 1]


def test_batched_predict_is_called_once_per_move():
    calls = []

    class Predictor:
        def predict(self, obs, deterministic=False):
            calls.append((obs.shape, deterministic))
            return np.full(len(obs), R), None

    res = protocol.evaluate(lake, [Predictor()], runs=5, moves=7)
    assert len(calls) == 7 + 1  # every move, then once over the states met (the prediction)
    assert calls[0] == ((5,), True)
    assert res.summary[0]["H_state_mean"] == pytest.approx(H(1, 1, 1, 4), abs=1e-12)


def test_sampling_predict_is_reproducible_with_seed_policy():
    class Sampler:
        """A predict() that samples when not deterministic, from its own generator."""

        def __init__(self):
            self.rng = np.random.default_rng(12345)

        def predict(self, obs, deterministic=False):
            if deterministic:
                return np.full(len(obs), R), None
            return self.rng.integers(4, size=len(obs)), None

        def seed(self, s):
            self.rng = np.random.default_rng(s)

    p = Sampler()
    slippery = lambda: gym.make("FrozenLake-v1")  # noqa: E731
    fixed = protocol.evaluate(slippery, [p], runs=3, moves=40)
    assert fixed.summary[0]["H_action_mean"] == 0.0
    a = protocol.evaluate(slippery, [p], runs=3, moves=40, deterministic=False, seed_policy=p.seed)
    b = protocol.evaluate(slippery, [p], runs=3, moves=40, deterministic=False, seed_policy=p.seed)
    assert a.runs == b.runs and a.summary[0]["H_action_mean"] > 1.5
    with pytest.raises(TypeError, match="seed_policy"):
        protocol.evaluate(slippery, [p], runs=1, moves=2, seed_policy=3)


# --- a small tabular agent (numpy only), through the plain-Python agent interface ----------


class TabularQ:
    """Q-learning with an ε-greedy behaviour policy; snapshot() is its frozen greedy policy."""

    def __init__(self, n_states: int, n_actions: int, seed: int) -> None:
        self.q = np.zeros((n_states, n_actions))
        self.rng = np.random.default_rng(seed)

    def act(self, s: int, eps: float) -> int:
        if self.rng.random() < eps:
            return int(self.rng.integers(self.q.shape[1]))
        return int(np.argmax(self.q[s]))

    def update(self, s, a, r, s2, done, alpha=0.5, gamma=1.0):
        target = r + (0.0 if done else gamma * self.q[s2].max())
        self.q[s, a] += alpha * (target - self.q[s, a])

    def snapshot(self):
        table = self.q.argmax(axis=1)
        return lambda obs: int(table[int(obs)])


def train(agent, env, checkpointer, episodes, max_steps=200):
    step = 0
    checkpointer.maybe(step, agent)
    for ep in range(episodes):
        s, _ = env.reset(seed=ep)
        for _ in range(max_steps):
            a = agent.act(s, 0.1)
            s2, r, term, trunc, _ = env.step(a)
            agent.update(s, a, r, s2, term)
            step += 1
            checkpointer.maybe(step, agent)
            s = s2
            if term or trunc:
                break
    checkpointer.record(step, agent.snapshot())
    return step


def test_tabular_agent_on_cliff_walking(tmp_path):
    env = gym.make("CliffWalking-v1")
    agent = TabularQ(48, 4, seed=0)
    cp = Checkpointer("CliffWalking-v1", every=2000, runs=3, moves=26, seed=2)
    steps = train(agent, env, cp, episodes=300)
    res = cp.finish(tmp_path / "cliff")
    s = res.summary
    assert [row["step"] for row in s] == cp.steps and cp.steps[0] == 0 and cp.steps[-1] == steps
    # Untrained (all Q = 0, argmax = up): 36, 24, 12, then 0 for the other 23 moves.
    assert s[0]["H_state_mean"] == pytest.approx(H(1, 1, 1, 23), abs=1e-12)
    assert s[0]["H_action_mean"] == 0.0
    assert s[0]["total_reward_mean"] == -26.0
    # Learned: the optimal path along the cliff (up, 11 x right, down), 13 moves, twice.
    assert s[-1]["H_state_mean"] == pytest.approx(math.log2(13), abs=1e-12)
    assert s[-1]["H_action_mean"] == pytest.approx(H(1, 11, 1), abs=1e-12)
    assert s[-1]["total_reward_mean"] == -26.0
    assert s[-1]["H_R0_mean"] == 0.0
    e = res.effect("learning_H_state")
    assert e["value"] == pytest.approx(math.log2(13) - H(1, 1, 1, 23), abs=1e-12)
    assert e["se"] == 0.0
    assert protocol.read(tmp_path / "cliff").runs == res.runs


# --- the robot: entrobot Policy objects through the Rust kernel, equal to the CLI ----------


def test_robot_policies_equal_the_cli(tmp_path):
    exe = entrobot_binary()
    if exe is None:
        pytest.fail("no entrobot binary: set ENTROBOT_BIN or run cargo build -p entrobot-cli")
    conf = tmp_path / "c.toml"
    conf.write_text('[evaluation]\npolicies = "checkpoints"\n')
    out = tmp_path / "cli"
    subprocess.run(
        [exe, "reproduce", "--config", str(conf), "--seed", "7", "--runs", "4", "--out", str(out)],
        check=True,
        capture_output=True,
    )
    with open(out / "summary.csv") as f:
        cli_summary = list(csv.DictReader(f))
    with open(out / "runs.csv") as f:
        cli_runs = list(csv.DictReader(f))
    policies = [Policy(r["spec"]) for r in cli_summary]
    steps = [int(r["first_move"]) for r in cli_summary]
    res = protocol.evaluate(
        lambda: entrobot.RobotEnv(), policies, runs=4, moves=200, seed=7, steps=steps, out=tmp_path / "p"
    )
    assert len(res.runs) == len(cli_runs) == 4 * len(policies)
    for mine, theirs in zip(res.runs, cli_runs):
        assert mine["checkpoint"] == int(theirs["policy"]) and mine["run"] == int(theirs["run"])
        for m in protocol.MEASURES:
            assert mine[m] == float(theirs[m]), (m, mine, theirs)
    for mine, theirs in zip(res.summary, cli_summary):
        for m in protocol.MEASURES:
            assert mine[f"{m}_mean"] == float(theirs[f"{m}_mean"])
            assert mine[f"{m}_ci95"] == float(theirs[f"{m}_ci95"])
    back = protocol.read(tmp_path / "p")
    assert back.summary == res.summary and back.findings == res.findings
    assert [r["spec"] for r in back.summary] == [p.spec for p in policies]


@pytest.mark.parametrize("spec", ["rand", "none=F,FL=R,FR=A,FL+FR=A", "none=F,FL=R,FR=L,FL+FR=L"])
def test_robot_policy_equals_entrobot_evaluate(spec):
    exe = entrobot_binary()
    if exe is None:
        pytest.fail("no entrobot binary: set ENTROBOT_BIN or run cargo build -p entrobot-cli")
    policies = [Policy("rand"), Policy(spec)]
    res = protocol.evaluate(lambda: entrobot.RobotEnv(), policies, runs=5, moves=150, seed=3)
    for k, p in enumerate(policies, start=1):
        doc = json.loads(subprocess.run(
            [exe, "evaluate", "--policy", p.spec, "--checkpoint", str(k), "--seed", "3", "--runs", "5",
             "--moves", "150", "--json"], check=True, capture_output=True, text=True).stdout)
        row = res.summary[k - 1]
        assert doc["policy"] == row["spec"]
        for m in protocol.MEASURES:
            assert row[f"{m}_mean"] == doc["mean"][m], (k, m)
            assert row[f"{m}_ci95"] == doc["ci95"][m], (k, m)


def test_robot_policy_matches_evaluate_by_hand():
    # A robot that never moves: state `none` every move, one action, no reward.
    res = protocol.evaluate(lambda: entrobot.RobotEnv(), [Policy("none=N")], runs=2, moves=50)
    row = res.summary[0]
    assert (row["H_state_mean"], row["H_action_mean"], row["total_reward_mean"]) == (0.0, 0.0, 0.0)
    assert row["spec"] == Policy("none=N").spec
    assert res.document["states_met"] == 1 and row["predicted_H_action"] == 0.0


# --- bad input: a clear error naming the argument, nothing written -------------------------


@pytest.mark.parametrize(
    "kwargs, error, match",
    [
        (dict(env=lambda: gym.make("CartPole-v1"), policies=[lambda o: 0]), ValueError, "state_of"),
        (dict(policies=[lambda o: 7]), ValueError, r"policies\[0\].*action 7"),
        (dict(policies=[lambda o: 1.5]), ValueError, r"policies\[0\]"),
        (dict(policies=[right, "left"]), TypeError, r"policies\[1\]"),
        (dict(policies=[right], runs=0), ValueError, "runs = 0"),
        (dict(policies=[right], moves=0), ValueError, "moves = 0"),
        (dict(policies=[right], runs=2.5), TypeError, "runs"),
        (dict(policies=[]), ValueError, "policies"),
        (dict(policies=right), TypeError, "policies"),
        (dict(policies=[Policy("rand")]), TypeError, r"policies\[0\].*RobotEnv"),
        (dict(env=lake(), policies=[right]), TypeError, "env"),
        (dict(policies=[right], state_of=3), TypeError, "state_of"),
        (dict(policies=[right], reward_binnings={"R7": [1.0]}), ValueError, "reward_binnings"),
        (dict(policies=[right], steps=[1, 2]), ValueError, "steps"),
    ],
)
def test_bad_input(tmp_path, kwargs, error, match):
    kwargs.setdefault("env", lake)
    with pytest.raises(error, match=match):
        protocol.evaluate(runs=kwargs.pop("runs", 2), moves=kwargs.pop("moves", 5), out=tmp_path / "o", **kwargs)
    assert not (tmp_path / "o").exists()


def test_bad_robot_policy_spec():
    with pytest.raises(ValueError, match="Policy"):
        Policy("none=X")
    with pytest.raises(TypeError, match="spec"):
        Policy(3)


def test_read_validates(tmp_path):
    protocol.evaluate(lake, [right, to_goal], runs=2, moves=12, out=tmp_path / "r")
    summary = tmp_path / "r" / "summary.csv"
    text = summary.read_text()
    with open(summary) as f:
        rows = list(csv.reader(f))
    rows[2][rows[0].index("H_state_mean")] = "2.5"
    with open(summary, "w", newline="") as f:
        csv.writer(f, lineterminator="\n").writerows(rows)
    with pytest.raises(ValueError, match="summary.csv"):
        protocol.read(tmp_path / "r")
    summary.write_text(text)
    protocol.read(tmp_path / "r")
    runs = tmp_path / "r" / "runs.csv"
    runs.write_text(runs.read_text().replace("\n2,1,", "\n2,5,"))
    with pytest.raises(ValueError, match="runs.csv"):
        protocol.read(tmp_path / "r")
    m = tmp_path / "r" / "manifest.json"
    doc = json.loads(m.read_text())
    doc["kind"] = "reproduction"
    m.write_text(json.dumps(doc))
    with pytest.raises(ValueError, match="kind"):
        protocol.read(tmp_path / "r")


# --- the SB3 callback: importable without SB3 ----------------------------------------------


def test_sb3_callback_imports_without_sb3():
    from entrobot.sb3 import EntropyCheckpoints

    try:
        import stable_baselines3  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match="pip install stable-baselines3"):
            EntropyCheckpoints("entrobot/Robot-v0", every=100)
    else:
        cb = EntropyCheckpoints("entrobot/Robot-v0", every=100, runs=2, moves=20)
        assert hasattr(cb, "_on_step")


def test_sb3_callback_trains():
    sb3 = pytest.importorskip("stable_baselines3", reason="stable-baselines3 not installed: pip install stable-baselines3")
    from entrobot.sb3 import EntropyCheckpoints

    model = sb3.DQN("MlpPolicy", "entrobot/Robot-v0", learning_starts=50, seed=0)
    cb = EntropyCheckpoints("entrobot/Robot-v0", every=100, runs=2, moves=30)
    model.learn(300, callback=cb)
    assert [r["step"] for r in cb.result.summary] == [0, 100, 200, 300]
    # PPO, sampling its actions (torch seeded from the protocol's streams): reproducible.
    results = []
    for _ in range(2):
        model = sb3.PPO("MlpPolicy", "entrobot/Robot-v0", n_steps=64, batch_size=32, n_epochs=2, seed=0)
        cb = EntropyCheckpoints("entrobot/Robot-v0", every=64, runs=2, moves=30, deterministic=False)
        model.learn(128, callback=cb)
        results.append(cb.result)
    assert [r["step"] for r in results[0].summary] == [0, 64, 128]
    assert results[0].runs == results[1].runs
    assert results[0].summary[0]["H_action_mean"] > 1.0  # an untrained PPO policy samples widely


def test_cli_report_draws_a_checkpoints_result(tmp_path):
    exe = entrobot_binary()
    if exe is None:
        pytest.fail("no entrobot binary: set ENTROBOT_BIN or run cargo build -p entrobot-cli")
    protocol.evaluate(lake, [right, down, to_goal], runs=3, moves=12, steps=[0, 50, 100], out=tmp_path / "r")
    out = subprocess.run([exe, "report", str(tmp_path / "r")], check=True, capture_output=True, text=True)
    assert "checkpoints.html" in out.stdout
    for name in ["checkpoints_entropy.svg", "checkpoints_entropy.png", "checkpoints_reward.svg", "checkpoints_reward.png"]:
        assert (tmp_path / "r" / "figures" / name).stat().st_size > 0
    svg = (tmp_path / "r" / "figures" / "checkpoints_entropy.svg").read_text()
    assert "H(S)" in svg and "H(R1)" not in svg
    # The files the protocol wrote still read back: the report adds, never edits.
    protocol.read(tmp_path / "r")


# --- the examples stay runnable --------------------------------------------------------------

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples"


@pytest.mark.parametrize("script", ["protocol_frozenlake.py", "protocol_taxi.py", "protocol_cliffwalking.py"])
def test_tabular_examples_run(script):
    out = subprocess.run(
        [sys.executable, str(EXAMPLES / script), "--seeds", "2", "--episodes", "30", "--every", "500",
         "--runs", "2", "--moves", "20"],
        check=True, capture_output=True, text=True, cwd=EXAMPLES,
    ).stdout
    assert "learning_H_action" in out and "C2s  holds in" in out, out


def test_sb3_example_says_when_it_skips():
    try:
        import stable_baselines3  # noqa: F401
    except ImportError:
        out = subprocess.run([sys.executable, str(EXAMPLES / "protocol_sb3.py")], check=True,
                             capture_output=True, text=True).stdout
        assert out.startswith("skipped: stable-baselines3 is not installed")
    else:
        pytest.skip("stable-baselines3 is installed: examples/protocol_sb3.py trains for minutes, run it by hand")


def test_same_seed_same_files(tmp_path):
    slippery = lambda: gym.make("FrozenLake-v1")  # noqa: E731
    for d in ("a", "b"):
        protocol.evaluate(slippery, [right, to_goal], runs=3, moves=30, seed=9, steps=[0, 10], out=tmp_path / d)
    for name in ["checkpoints.csv", "runs.csv", "summary.csv", "effects.csv", "findings.json"]:
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name


def test_robot_checkpoints_too_large_for_memory_are_refused_before_anything_runs():
    # Two policies of 10^9 runs keep 2·10^9 runs' measures (over a terabyte): a ValueError
    # with the estimate, not an abort of the interpreter.
    with pytest.raises(ValueError, match=r"entrobot\.protocol\.evaluate: 2 policies × evaluation\.runs = 1000000000 would take about"):
        protocol.evaluate(lambda: entrobot.RobotEnv(), [Policy("rand"), Policy("none=F")], runs=10**9)
