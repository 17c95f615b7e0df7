"""The paper's question asked of a tabular Q-learner on one of Gymnasium's toy-text
environments: does the entropy of behaviour fall as it learns, does it rebound, does reward
peak before the end? Shared by examples/protocol_{frozenlake,taxi,cliffwalking}.py.

The agent (numpy only) learns by one-step Q-learning with an ε-greedy behaviour policy. Its
frozen snapshot is the greedy policy with ties broken uniformly at random (so the untrained
agent, all Q = 0, is the uniformly random policy, as the paper's RAND policy 1), drawn from
the protocol's agent stream. Every `every` training steps a snapshot is kept
(entrobot.protocol.Checkpointer); after training each is run frozen `runs` times for `moves`
steps, and the effects and findings come from entrobot's Rust core. Repeated over `--seeds`
agent seeds, the effects are reported as mean ± 95% CI over seeds.
"""

from __future__ import annotations

import argparse
import math
import time

import gymnasium as gym
import numpy as np

from entrobot.protocol import Checkpointer, Stochastic


class TabularQ:
    def __init__(self, n_states: int, n_actions: int, seed: int, alpha: float, gamma: float, eps: float):
        self.q = np.zeros((n_states, n_actions))
        self.rng = np.random.default_rng(seed)
        self.alpha, self.gamma, self.eps = alpha, gamma, eps

    def _greedy(self, q_row: np.ndarray, rng: np.random.Generator) -> int:
        best = np.flatnonzero(q_row == q_row.max())
        return int(best[rng.integers(len(best))])

    def act(self, s: int) -> int:
        if self.rng.random() < self.eps:
            return int(self.rng.integers(self.q.shape[1]))
        return self._greedy(self.q[s], self.rng)

    def update(self, s: int, a: int, r: float, s2: int, done: bool) -> None:
        target = r + (0.0 if done else self.gamma * self.q[s2].max())
        self.q[s, a] += self.alpha * (target - self.q[s, a])

    def snapshot(self) -> Stochastic:
        table = self.q.copy()
        return Stochastic(lambda obs, rng: self._greedy(table[int(obs)], rng))


def one_seed(env_id: str, seed: int, a: argparse.Namespace):
    env = gym.make(env_id)
    agent = TabularQ(env.observation_space.n, env.action_space.n, seed, a.alpha, a.gamma, a.eps)
    cp = Checkpointer(env_id, every=a.every, runs=a.runs, moves=a.moves, seed=seed)
    step = 0
    cp.maybe(step, agent)
    for ep in range(a.episodes):
        s, _ = env.reset(seed=seed * 1_000_003 + ep)
        while True:
            act = agent.act(s)
            s2, r, term, trunc, _ = env.step(act)
            agent.update(s, act, float(r), s2, term)
            step += 1
            cp.maybe(step, agent)
            s = s2
            if term or trunc:
                break
    if cp.steps[-1] != step:
        cp.record(step, agent.snapshot())
    out = f"{a.out}/seed{seed}" if a.out else None
    return cp.finish(out)


def mean_ci(values: list[float]) -> str:
    v = np.asarray([x for x in values if x is not None], dtype=float)
    if len(v) < 2:
        return f"{v.mean():+.3f}" if len(v) else "-"
    return f"{v.mean():+.3f} ± {1.96 * v.std(ddof=1) / math.sqrt(len(v)):.3f}"


def main(env_id: str, *, episodes: int, every: int, alpha: float = 0.1, gamma: float = 0.99,
         eps: float = 0.1, moves: int = 200) -> None:
    p = argparse.ArgumentParser(description=f"entropy of behaviour of a tabular Q-learner on {env_id}")
    p.add_argument("--seeds", type=int, default=10)
    p.add_argument("--episodes", type=int, default=episodes)
    p.add_argument("--every", type=int, default=every)
    p.add_argument("--runs", type=int, default=20)
    p.add_argument("--moves", type=int, default=moves)
    p.add_argument("--alpha", type=float, default=alpha)
    p.add_argument("--gamma", type=float, default=gamma)
    p.add_argument("--eps", type=float, default=eps)
    p.add_argument("--out", default=None, help="write each seed's tidy files under DIR/seedN")
    a = p.parse_args()
    t0 = time.perf_counter()
    results = [one_seed(env_id, seed, a) for seed in range(1, a.seeds + 1)]
    print(f"{env_id}: tabular Q-learning, {a.episodes} episodes, a checkpoint every {a.every} steps, "
          f"{a.runs} frozen runs x {a.moves} moves per checkpoint, {a.seeds} seeds "
          f"({time.perf_counter() - t0:.0f} s)")
    first = [r.summary[0] for r in results]
    last = [r.summary[-1] for r in results]
    for m, label in [("H_state", "H(S)"), ("H_action", "H(A)"), ("H_R0", "H(R0)"), ("H_R2", "H(R2)"),
                     ("total_reward", "reward")]:
        print(f"  {label:7s} untrained {mean_ci([x[m + '_mean'] for x in first])}"
              f"   final {mean_ci([x[m + '_mean'] for x in last])}")
    for key in ["learning_H_state", "learning_H_action", "rebound_H_state", "rebound_H_action", "reward_dip"]:
        print(f"  {key:20s} {mean_ci([r.effect(key)['value'] for r in results])}  (mean ± 95% CI over seeds)")
    for fid in ["C1", "C2s", "C2a", "C3", "C4"]:
        n = sum(bool(r.finding(fid)["holds"]) for r in results)
        print(f"  {fid:4s} holds in {n}/{len(results)} seeds: {results[0].finding(fid)['claim']}")
