import csv
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from gymnasium.vector import AutoresetMode, SyncVectorEnv

import entrobot
from entrobot import RobotEnv, RobotVectorEnv


def test_check_env():
    # Made through gym.make, the env has a spec, so check_env also re-makes and renders every
    # declared render mode (on a bare RobotEnv() it can only warn that it cannot).
    for mode in (None, "rgb_array", "ansi"):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            check_env(gym.make("entrobot/Robot-v0", render_mode=mode).unwrapped)
        # Gymnasium colours its warnings: show them escaped.
        assert not caught, [ascii(str(w.message)) for w in caught]


def test_a_bare_env_warns_and_the_warning_is_not_hidden():
    # The cause the check above avoids: check_env on an env without a spec warns that it
    # cannot re-make it. pytest's configuration turns such a warning into an error, so it
    # cannot come back as a summary line of raw colour codes.
    with pytest.raises(UserWarning, match="WARN"):
        check_env(RobotEnv())


def test_spaces_and_make():
    env = gym.make("entrobot/Robot-v0", world_turn_noise_max=0.0, max_moves=5)
    assert env.observation_space == gym.spaces.Discrete(16)
    assert env.action_space == gym.spaces.Discrete(5)
    obs, info = env.reset(seed=3)
    assert obs == 0 and info["state_name"] == "none"
    for t in range(5):
        obs, r, term, trunc, info = env.step(0)
        assert term is False and trunc == (t == 4)
        assert set(info) >= {"x", "y", "heading", "state_name", "t"}
    assert RobotEnv().max_moves == 200
    assert RobotEnv(evaluation_moves=50).max_moves == 50


def test_render():
    env = RobotEnv(render_mode="rgb_array")
    env.reset(seed=1)
    for a in [0, 1, 0, 2, 0]:
        env.step(a)
    img = env.render()
    assert img.dtype == np.uint8 and img.ndim == 3 and img.shape[2] == 3
    assert len(np.unique(img.reshape(-1, 3), axis=0)) >= 4  # arena, border, path, robot, sensors
    env = RobotEnv(render_mode="ansi")
    env.reset(seed=1)
    env.step(0)
    text = env.render()
    assert "state=FL+FR" in text and "t=1" in text


def run(env, seed, actions):
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for a in actions:
        o, r, _, _, info = env.step(a)
        out.append((o, r, info["x"], info["y"], info["heading"]))
    return out


def test_seeded_determinism():
    rng = np.random.default_rng(0)
    actions = rng.integers(0, 5, 300).tolist()
    a = run(RobotEnv(max_moves=1000), 42, actions)
    b = run(RobotEnv(max_moves=1000), 42, actions)
    c = run(RobotEnv(max_moves=1000), 43, actions)
    assert a == b and a != c
    # reset() without a seed after a seeded reset is deterministic too (Gymnasium's rule)
    e1, e2 = RobotEnv(), RobotEnv()
    e1.reset(seed=5), e2.reset(seed=5)
    assert run(e1, None, actions[:50]) == run(e2, None, actions[:50])


def test_replays_cli_learning_csv(learning_csv):
    rows = list(csv.DictReader(open(learning_csv)))
    assert len(rows) == 502
    env = RobotEnv(max_moves=len(rows))
    obs, info = env.reset(seed=7)
    for row in rows:
        assert obs == int(row["state"]) and info["state_name"] == row["state_name"]
        assert info["x"] == pytest.approx(float(row["x"]), abs=1e-9)
        assert info["heading"] == pytest.approx(float(row["heading"]), abs=1e-9)
        obs, reward, _, _, info = env.step(entrobot.ACTIONS.index(row["action"]))
        assert reward == pytest.approx(float(row["reward"]), abs=1e-9), row


def test_learn_matches_env():
    doc = entrobot.learn(seed=2, learning_moves=300)
    env = RobotEnv(max_moves=300)
    obs, _ = env.reset(seed=2)
    for s in doc["steps"]:
        assert obs == s["state"]
        obs, r, *_ = env.step(entrobot.ACTIONS.index(s["action"]))
        assert r == s["reward"]


@pytest.mark.parametrize("seed", [0, [3, None, 5, 9]])
def test_vector_equals_sync(seed):
    n, moves = 4, 7
    sync = SyncVectorEnv([lambda: RobotEnv(max_moves=moves) for _ in range(n)],
                         autoreset_mode=AutoresetMode.NEXT_STEP)
    vec = RobotVectorEnv(n, max_moves=moves)
    assert vec.metadata["autoreset_mode"] == sync.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
    assert vec.observation_space == sync.observation_space
    assert vec.action_space == sync.action_space
    if isinstance(seed, list):
        seed = [s if s is not None else 11 for s in seed]  # None would draw OS entropy
    o1, i1 = sync.reset(seed=seed)
    o2, i2 = vec.reset(seed=seed)
    np.testing.assert_array_equal(o1, o2)
    rng = np.random.default_rng(1)
    for _ in range(40):
        a = rng.integers(0, 5, n)
        r1 = sync.step(a)
        r2 = vec.step(a)
        for u, v in zip(r1[:4], r2[:4]):
            np.testing.assert_array_equal(u, v)
            assert u.dtype == v.dtype
        for k in ("x", "y", "heading", "t"):
            np.testing.assert_array_equal(r1[4][k], r2[4][k])


def test_make_vec():
    env = gym.make_vec("entrobot/Robot-v0", num_envs=3, vectorization_mode="vector_entry_point")
    obs, _ = env.reset(seed=1)
    assert obs.shape == (3,)


def test_q_learning_learns_paper_policy():
    env = RobotEnv(max_moves=200)
    rng = np.random.default_rng(0)
    q = np.zeros((16, 5))
    alpha, gamma, eps = 0.1, 0.9, 0.1
    obs, _ = env.reset(seed=0)
    for _ in range(20_000):
        a = int(rng.integers(5)) if rng.random() < eps else int(np.argmax(q[obs]))
        nxt, r, term, trunc, _ = env.step(a)
        q[obs, a] += alpha * (r + gamma * q[nxt].max() - q[obs, a])
        obs = nxt
        if term or trunc:
            obs, _ = env.reset()
    greedy = q.argmax(axis=1)
    assert entrobot.ACTIONS[greedy[0]] == "F"
    assert entrobot.ACTIONS[greedy[1]] in ("R", "A"), q[1]   # FL
    assert entrobot.ACTIONS[greedy[2]] in ("L", "A"), q[2]   # FR


def test_bad_arguments():
    env = RobotEnv()
    env.reset(seed=1)
    with pytest.raises(ValueError, match="action 7 is not in Discrete"):
        env.step(7)
    with pytest.raises(ValueError, match="action -1"):
        env.step(-1)
    with pytest.raises(TypeError, match="action must be an integer"):
        env.step("F")
    with pytest.raises(ValueError, match="max_moves = -3: must be at least 1"):
        RobotEnv(max_moves=-3)
    with pytest.raises(TypeError, match="unexpected keyword argument 'bogus'"):
        RobotEnv(bogus=1)
    with pytest.raises(TypeError, match="unexpected keyword argument 'world_bogus'"):
        RobotEnv(world_bogus=1)
    with pytest.raises(ValueError, match="world.turn_noise_max"):
        RobotEnv(world_turn_noise_max=-0.5)
    with pytest.raises(ValueError, match="evaluation.moves"):
        RobotEnv(evaluation_moves=-1)
    with pytest.raises(ValueError, match="world.forward_stop"):
        RobotEnv(world_forward_stop="sideways")
    with pytest.raises(ValueError, match="render_mode"):
        RobotEnv(render_mode="human")
    vec = RobotVectorEnv(3)
    vec.reset(seed=0)
    with pytest.raises(ValueError, match=r"actions\[1\] = 7"):
        vec.step(np.array([0, 7, 0]))
    with pytest.raises(ValueError, match="shape"):
        vec.step(np.array([0, 1]))
    with pytest.raises(ValueError, match="unknown estimator"):
        entrobot.info.entropy([0, 1], "bogus")
    with pytest.raises(ValueError, match="policy"):
        entrobot.evaluate("XX=Q")
    env.step(0)  # still usable


def test_config_keywords_change_the_world():
    a = run(RobotEnv(world_turn_noise_max=0, world_forward_noise_max=0), 1, [0, 1, 0])
    b = run(RobotEnv(world_turn_noise_max=0, world_forward_noise_max=0), 2, [0, 1, 0])
    assert a == b  # no noise: the seed does not matter
    c = run(RobotEnv(world_robot_width=20), 1, [0])
    assert c[1][2] != run(RobotEnv(), 1, [0])[1][2]
