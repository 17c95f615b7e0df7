"""RobotVectorEnv (robots stepped in the lane kernel) against one RobotEnv per robot (the
scalar kernel), driven by the same seeds and actions: every observation, reward, truncation
and pose equal, exactly, autoresets included."""

import numpy as np
import pytest

from entrobot import RobotEnv, RobotVectorEnv

CONFIGS = [
    {},
    # Turn noise above the series bound (libm's sin_cos per lane), both-sensor stop, a
    # narrower arena and a start off the centre.
    {"world_turn_noise_max": 0.9, "world_forward_stop": "both", "world_arena_width": 70.0,
     "world_start_x": 20.0, "world_start_heading": 1.0},
]


@pytest.mark.parametrize("config", CONFIGS)
@pytest.mark.parametrize("n", [1, 16, 37])
def test_vector_equals_scalar_envs(config, n):
    moves, steps = 9, 60
    envs = [RobotEnv(max_moves=moves, **config) for _ in range(n)]
    vec = RobotVectorEnv(n, max_moves=moves, **config)
    seeds = [1000 + 7 * i for i in range(n)]
    obs, info = vec.reset(seed=seeds)
    for i, env in enumerate(envs):
        o, inf = env.reset(seed=seeds[i])
        assert obs[i] == o
        assert (info["x"][i], info["y"][i], info["heading"][i]) == (inf["x"], inf["y"], inf["heading"])
    rng = np.random.default_rng(n)
    ended = [False] * n
    resets = 0
    for t in range(steps):
        actions = rng.integers(0, 5, n)
        obs, rew, term, trunc, info = vec.step(actions)
        for i, env in enumerate(envs):
            if ended[i]:
                # NEXT_STEP autoreset: the robot is reset (its own seed stream), action ignored.
                o, inf = env.reset()
                resets += 1
                want = (o, 0.0, False, False, inf)
            else:
                want = env.step(int(actions[i]))
            where = f"step {t} robot {i}"
            assert obs[i] == want[0], where
            assert rew[i] == want[1], where
            assert term[i] == want[2] and trunc[i] == want[3], where
            inf = want[4]
            assert info["x"][i] == inf["x"], where
            assert info["y"][i] == inf["y"], where
            assert info["heading"][i] == inf["heading"], where
            assert info["t"][i] == inf["t"], where
            ended[i] = bool(want[2] or want[3])
    assert resets == n * (steps // (moves + 1))  # every robot autoreset, several times


def test_a_vector_env_too_large_for_memory_is_refused_before_any_robot_is_made():
    # 10^12 robots are more than a petabyte: a ValueError with the estimate, not an abort of
    # the interpreter when the lanes are allocated.
    with pytest.raises(ValueError, match=r"entrobot\.RobotVectorEnv: num_envs = 1000000000000 would take about"):
        RobotVectorEnv(num_envs=10**12)
    # Past 64 bits: a ValueError too, not the extension's OverflowError.
    for n in (2**64, 10**30):
        with pytest.raises(ValueError, match=rf"num_envs = {n}: more robots than any memory holds"):
            RobotVectorEnv(num_envs=n)
    # A modest one is still made.
    assert RobotVectorEnv(num_envs=1000).num_envs == 1000
