"""Speed of the Python package: RobotEnv.step from Python (µs per call) and the vectorised
environment (robot-steps per second). Run: python benches/python_bench.py"""

import time

import numpy as np

import entrobot


def best(f, repeat=5):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


def bench_step(n=200_000):
    env = entrobot.RobotEnv(max_moves=10**12)
    env.reset(seed=1)
    actions = np.random.default_rng(0).integers(0, 5, n).tolist()
    step = env.step

    def run():
        for a in actions:
            step(a)

    return best(run) / n * 1e6


def bench_vector(num_envs=1024, steps=2_000):
    env = entrobot.RobotVectorEnv(num_envs)
    env.reset(seed=1)
    actions = np.random.default_rng(0).integers(0, 5, (steps, num_envs))

    def run():
        for a in actions:
            env.step(a)

    return num_envs * steps / best(run, 3)


if __name__ == "__main__":
    print(f"RobotEnv.step: {bench_step():.3f} µs per call")
    print(f"RobotVectorEnv(1024): {bench_vector() / 1e6:.1f} M robot-steps/s")
