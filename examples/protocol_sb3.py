"""DQN and PPO (Stable-Baselines3) on entrobot/Robot-v0, asked the paper's question: the
entropy of behaviour of checkpoints taken every `--every` training steps, each run frozen
(deterministic predict) for `--runs` runs of 200 moves, over `--seeds` seeds; the paper's own
learner (entrobot reproduce with evaluation.policies = "checkpoints") beside them.

Needs stable-baselines3 (and so torch): pip install stable-baselines3. Without it this prints
a skip line and exits 0. Run:
python examples/protocol_sb3.py --algo dqn --steps 50000 --every 5000 --seeds 3
"""

from __future__ import annotations

import argparse
import math
import sys

import numpy as np

import entrobot


def mean_ci(v):
    v = np.asarray([x for x in v if x is not None], dtype=float)
    if len(v) < 2:
        return f"{v.mean():.3f}" if len(v) else "-"
    return f"{v.mean():.3f} ± {1.96 * v.std(ddof=1) / math.sqrt(len(v)):.3f}"


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--algo", choices=["dqn", "ppo"], default="dqn")
    p.add_argument("--steps", type=int, default=50_000)
    p.add_argument("--every", type=int, default=5_000)
    p.add_argument("--runs", type=int, default=20)
    p.add_argument("--seeds", type=int, default=3)
    p.add_argument("--out", default=None)
    p.add_argument("--stochastic", action="store_true",
                   help="sample actions from the policy (predict(deterministic=False), torch seeded per checkpoint)")
    a = p.parse_args()
    try:
        import stable_baselines3 as sb3
    except ImportError:
        print("skipped: stable-baselines3 is not installed (pip install stable-baselines3)")
        return 0
    from entrobot.sb3 import EntropyCheckpoints

    results = []
    for seed in range(1, a.seeds + 1):
        algo = sb3.DQN if a.algo == "dqn" else sb3.PPO
        model = algo("MlpPolicy", "entrobot/Robot-v0", seed=seed, verbose=0)
        out = f"{a.out}/{a.algo}-seed{seed}" if a.out else None
        cb = EntropyCheckpoints("entrobot/Robot-v0", every=a.every, runs=a.runs, moves=200, seed=seed, out=out,
                                deterministic=not a.stochastic)
        model.learn(a.steps, callback=cb)
        results.append(cb.result)
        print(f"seed {seed}: " + ", ".join(
            f"step {r['step']}: H(S) {r['H_state_mean']:.2f} H(A) {r['H_action_mean']:.2f} "
            f"reward {r['total_reward_mean']:.0f}" for r in cb.result.summary), flush=True)

    # The paper's learner, its checkpoints every 10 moves of its 502-move trial.
    paper = [entrobot.reproduce(seed=s, evaluation_runs=a.runs, evaluation_policies="checkpoints")
             for s in range(1, a.seeds + 1)]
    how = "sampled" if a.stochastic else "deterministic"
    print(f"{a.algo.upper()} on entrobot/Robot-v0, {a.steps} steps, {a.seeds} seeds, {a.runs} frozen runs per checkpoint, "
          f"{how} actions")
    for m, label in [("H_state", "H(S)"), ("H_action", "H(A)"), ("total_reward", "reward")]:
        first = [r.summary[0][m + "_mean"] for r in results]
        last = [r.summary[-1][m + "_mean"] for r in results]
        pf = [d["summary"][0][m + "_mean"] for d in paper]
        pl = [d["summary"][-1][m + "_mean"] for d in paper]
        print(f"  {label:7s} {a.algo}: untrained {mean_ci(first)} final {mean_ci(last)}   "
              f"paper's learner: untrained {mean_ci(pf)} final {mean_ci(pl)}")
    for key in ["learning_H_state", "learning_H_action", "rebound_H_state", "rebound_H_action", "reward_dip"]:
        print(f"  {key:20s} {mean_ci([r.effect(key)['value'] for r in results])}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
