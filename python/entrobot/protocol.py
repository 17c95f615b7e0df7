"""The paper's question for any agent on any environment with discrete states and actions:
does the entropy of behaviour fall as the agent learns, does it rebound, does reward peak
before the end?

:func:`evaluate` runs each of a sequence of frozen policies (checkpoint 1 is the untrained
policy, at training step 0) for ``runs`` runs of exactly ``moves`` steps on environments made
by a factory. An episode that ends early (terminated or truncated) is reset with the next
seed of the run's stream and the run goes on. Run ``r`` of checkpoint ``c`` draws its episode
seeds from the stream of ``(seed, trial, c, r)`` (docs/model.md §8), so the numbers are reproducible
and do not depend on how the policies were produced.

Per run: the plug-in entropies (bits, from :mod:`entrobot.info`) of the states, the actions
and the binned rewards (``R0``: the reward's sign −, 0, +; ``R2``: the distinct reward values
when there are at most 16, else 10 equal-width bins over the observed range; both
overridable), and the total reward. Per checkpoint: the uniform-state prediction of ``H(A)``
over the states met by any checkpoint's runs (docs/model.md §7). Over the checkpoints, from the Rust
core (``entrobot-lab``): the effects of docs/model.md §10 (learning effect, cross-fitted rebound,
reward dip) and the generalised findings C1–C4 of docs/model.md §9, decided by its "higher" rule.

An entrobot :class:`Policy` on :class:`~entrobot.RobotEnv` is evaluated by the Rust kernel:
its runs are exactly those ``entrobot reproduce`` makes with
``evaluation.policies = "checkpoints"`` (the robot's own binnings R0, R1, R2).

>>> import gymnasium as gym
>>> from entrobot import protocol
>>> result = protocol.evaluate(lambda: gym.make("FrozenLake-v1"), [lambda obs: 0], runs=2, moves=20)
>>> result.summary[0]["checkpoint"]
1
"""

from __future__ import annotations

import json
import math
import operator
import sys
import time
from collections.abc import Callable, Sequence
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from . import _entrobot
from . import info as _info

__all__ = ["Checkpointer", "Policy", "Result", "Stochastic", "evaluate", "read"]

MEASURES = ("total_reward", "H_state", "H_action", "H_R0", "H_R1", "H_R2")
#: Reward values at or below this many distinct values are their own R2 labels.
R2_MAX_DISTINCT = 16
#: Otherwise R2 has this many equal-width bins over the observed range.
R2_BINS = 10


class Policy:
    """A robot policy (docs/model.md §5) as ``entrobot evaluate --policy`` takes it:
    ``"none=F,FL=R,FR=A"`` (unlisted states are RAND; ``"rand"`` is all-RAND). Frozen runs
    of it on :class:`~entrobot.RobotEnv` go through the Rust evaluation kernel."""

    def __init__(self, spec: str) -> None:
        if not isinstance(spec, str):
            raise TypeError(f"Policy: spec must be a str such as 'none=F,FL=R', not {type(spec).__name__}")
        self.spec = _entrobot.protocol_policy_spec(spec)

    def __repr__(self) -> str:
        return f"Policy({self.spec!r})"

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Policy) and other.spec == self.spec

    def __hash__(self) -> int:
        return hash(self.spec)


class Stochastic:
    """A frozen policy that draws: ``Stochastic(fn)`` with ``fn(obs, rng) -> action``, ``rng``
    a ``numpy.random.Generator`` seeded from the agent stream of the run's
    ``(seed, trial, checkpoint, run)`` (docs/model.md §8), so its draws are reproducible and independent
    of the environment's. (The uniform-state prediction makes one draw per state.)"""

    def __init__(self, fn: Callable[[Any, np.random.Generator], Any]) -> None:
        if not callable(fn):
            raise TypeError(f"Stochastic: fn must be a callable (obs, rng) -> action, not {type(fn).__name__}")
        self.fn = fn

    def __call__(self, obs: Any, rng: np.random.Generator) -> Any:
        return self.fn(obs, rng)


#: The run index of the agent stream the uniform-state prediction of a Stochastic policy uses.
PREDICTION_RUN = 2**64 - 1
#: The run index of the agent stream that seeds a sampling ``predict`` (``seed_policy``) before
#: a checkpoint's runs.
SAMPLING_RUN = 2**64 - 2


def _agent_rng(seed: int, trial: int, checkpoint: int, run: int) -> np.random.Generator:
    return np.random.default_rng(_entrobot.protocol_agent_seed(seed, trial, checkpoint, run))


def _count(name: str, value: Any, least: int) -> int:
    if isinstance(value, bool) or not hasattr(value, "__index__"):
        raise TypeError(f"{name} must be an integer, not {type(value).__name__}")
    value = int(value)
    if value < least:
        raise ValueError(f"{name} = {value}: must be at least {least}")
    return value


def _factory(env: Any) -> Callable[[], gym.Env]:
    if isinstance(env, str):
        env_id = env
        return lambda: gym.make(env_id)
    if isinstance(env, gym.Env):
        raise TypeError(
            "env: pass a factory (a callable returning a new environment, such as "
            "lambda: gymnasium.make('FrozenLake-v1')) or an environment id, not an environment: "
            "the protocol needs one environment per run"
        )
    if not callable(env):
        raise TypeError(f"env must be an environment id or a callable returning an environment, not {type(env).__name__}")
    return env


def _env_name(e: gym.Env) -> str:
    spec = getattr(e, "spec", None)
    if spec is not None and getattr(spec, "id", None):
        return str(spec.id)
    return type(e.unwrapped).__name__


def _is_robot(e: gym.Env) -> bool:
    from .env import RobotEnv

    return isinstance(e.unwrapped, RobotEnv)


def _default_state_of(space: gym.Space) -> Callable[[Any], Any] | None:
    if isinstance(space, spaces.Discrete):
        return lambda obs: int(obs)
    if isinstance(space, (spaces.MultiDiscrete, spaces.MultiBinary)):
        return lambda obs: tuple(int(x) for x in np.asarray(obs).ravel())
    if isinstance(space, spaces.Tuple) and all(isinstance(s, spaces.Discrete) for s in space.spaces):
        return lambda obs: tuple(int(x) for x in obs)
    return None


class _Actor:
    """Calls one frozen policy on a batch of observations, checking every action."""

    def __init__(self, policy: Any, index: int, action_space: spaces.Discrete, deterministic: bool = True) -> None:
        self.index = index
        self.deterministic = deterministic
        self.space = action_space
        self.stochastic = isinstance(policy, Stochastic)
        if self.stochastic:
            self.batched = False
            self.fn = policy
        elif callable(getattr(policy, "predict", None)):
            self.batched = True
            self.fn = policy.predict
        elif callable(policy):
            self.batched = False
            self.fn = policy
        else:
            raise TypeError(
                f"policies[{index}] must be a callable obs -> action, an object with "
                f"predict(obs, deterministic=True), or an entrobot Policy, not {type(policy).__name__}"
            )

    def _check(self, a: Any, obs: Any) -> int:
        try:
            i = None if isinstance(a, (bool, np.bool_)) else operator.index(a)
        except TypeError:
            i = None
        if i is None or not self.space.contains(np.int64(i)):
            raise ValueError(
                f"policies[{self.index}] returned the action {a!r} for the observation {obs!r}: "
                f"not an action of the environment's action space {self.space}"
            )
        return i - int(self.space.start)

    def __call__(self, observations: list[Any], rngs: list[np.random.Generator]) -> list[int]:
        if self.stochastic:
            actions = [self.fn(o, g) for o, g in zip(observations, rngs)]
        elif self.batched:
            out = self.fn(np.asarray(observations), deterministic=self.deterministic)
            if isinstance(out, tuple):
                out = out[0]
            out = np.asarray(out).reshape(-1)
            if len(out) != len(observations):
                raise ValueError(
                    f"policies[{self.index}].predict returned {len(out)} actions for {len(observations)} observations"
                )
            actions = list(out)
        else:
            actions = [self.fn(o) for o in observations]
        return [self._check(a, o) for a, o in zip(actions, observations)]


class _Seeds:
    """The episode seeds of one run, drawn from its stream as needed."""

    def __init__(self, seed: int, trial: int, checkpoint: int, run: int) -> None:
        self.key = (seed, trial, checkpoint, run)
        self.seeds: list[int] = []
        self.used = 0

    def next(self) -> int:
        if self.used == len(self.seeds):
            self.seeds = _entrobot.protocol_episode_seeds(*self.key, max(8, 2 * len(self.seeds)))
        self.used += 1
        return int(self.seeds[self.used - 1])


def _codes(labels: Sequence[Any], table: dict[Any, int]) -> np.ndarray:
    return np.fromiter((table.setdefault(x, len(table)) for x in labels), dtype=np.int64, count=len(labels))


def _binning(name: str, spec: Any) -> Callable[[np.ndarray], list[Any]]:
    if callable(spec):
        return lambda r: [spec(float(x)) for x in r]
    try:
        edges = np.asarray(spec, dtype=np.float64)
    except (TypeError, ValueError):
        edges = None
    if edges is None or edges.ndim != 1 or edges.size == 0 or np.any(np.diff(edges) <= 0):
        raise TypeError(
            f"reward_binnings[{name!r}] must be a callable reward -> label or increasing bin edges, not {spec!r}"
        )
    return lambda r: list(np.digitize(r, edges))


def _default_r2(all_rewards: np.ndarray) -> tuple[Callable[[np.ndarray], list[Any]], str]:
    distinct = np.unique(all_rewards)
    if len(distinct) <= R2_MAX_DISTINCT:
        return (lambda r: list(np.asarray(r).tolist())), f"the distinct reward values {distinct.tolist()}"
    lo, hi = float(distinct[0]), float(distinct[-1])
    width = (hi - lo) / R2_BINS

    def bins(r: np.ndarray) -> list[Any]:
        return list(np.minimum(((np.asarray(r) - lo) / width).astype(np.int64), R2_BINS - 1))

    return bins, f"{R2_BINS} equal-width bins over the observed range [{lo!r}, {hi!r}]"


class Result:
    """A checkpoints result: ``summary`` (one record per checkpoint, like summary.csv),
    ``runs`` (one record per run, like runs.csv), ``effects`` (docs/model.md §10, with ``value`` and
    ``se``), ``findings`` (C1–C4), and the document the Rust core analysed (``document``)."""

    def __init__(self, document: dict[str, Any], analysis: dict[str, Any]) -> None:
        self.document = document
        self.summary: list[dict[str, Any]] = analysis["summary"]
        self.effects: list[dict[str, Any]] = analysis["effects"]
        self.findings: list[dict[str, Any]] = analysis["findings"]
        self.runs = [
            {"checkpoint": c["checkpoint"], "step": c["step"], "run": i, **dict(zip(MEASURES, r))}
            for c in document["checkpoints"]
            for i, r in enumerate(c["runs"])
        ]

    def effect(self, key: str) -> dict[str, Any]:
        """The effect named ``key`` (``learning_H_action``, ``rebound_H_state``, ``reward_dip``, …)."""
        for e in self.effects:
            if e["effect"] == key:
                return e
        raise KeyError(key)

    def finding(self, key: str) -> dict[str, Any]:
        """The finding ``C1``, ``C2s``, ``C2a``, ``C3`` or ``C4``."""
        for f in self.findings:
            if f["id"] == key:
                return f
        raise KeyError(key)

    def write(self, out: Any) -> None:
        """Writes the tidy files (checkpoints.csv, runs.csv, summary.csv, effects.csv,
        findings.json, manifest.json with kind "checkpoints") into ``out``, all or nothing."""
        _entrobot.protocol_write(str(out), json.dumps(self.document), list(sys.argv), 0.0)


def read(out: Any) -> Result:
    """Reads a checkpoints result directory back, validated by the Rust core (the manifest's
    kind, every run, and summary.csv, effects.csv and findings.json against the runs)."""
    doc = json.loads(_entrobot.protocol_read(str(out)))
    return Result(doc, json.loads(_entrobot.protocol_analyse(json.dumps(doc))))


def _steps(steps: Any, k: int) -> list[int]:
    if steps is None:
        return list(range(k))
    steps = list(steps)
    if len(steps) != k:
        raise ValueError(f"steps: {len(steps)} steps for {k} policies")
    out = [_count(f"steps[{i}]", s, 0) for i, s in enumerate(steps)]
    if any(b < a for a, b in zip(out, out[1:])):
        raise ValueError(f"steps = {out}: must not decrease")
    return out


def evaluate(
    env: Any,
    policies: Sequence[Any],
    *,
    runs: int = 100,
    moves: int = 200,
    seed: int = 1,
    trial: int = 0,
    steps: Sequence[int] | None = None,
    state_of: Callable[[Any], Any] | None = None,
    reward_binnings: dict[str, Any] | None = None,
    deterministic: bool = True,
    seed_policy: Callable[[int], None] | None = None,
    out: Any = None,
) -> Result:
    """Evaluates frozen ``policies`` (checkpoints 1, 2, …; the first should be the untrained
    policy) on environments from ``env`` (a factory or a Gymnasium id) and analyses them.

    ``policies``: callables ``obs -> action``, objects with ``predict(obs, deterministic=True)``
    (Stable-Baselines3; called on the batch of every run's observation), or :class:`Policy`
    objects on ``RobotEnv``. ``steps``: each checkpoint's training step (default 0, 1, 2, …).
    ``state_of(obs)``: a hashable state (needed unless observations are discrete).
    ``reward_binnings``: ``{"R0": …, "R2": …}``, each a callable reward -> label or increasing
    bin edges. ``deterministic``: passed to ``predict`` (``False`` samples from an SB3 policy's
    own distribution, drawn from its own generator: pass ``seed_policy(seed)``, called with the
    agent-stream seed of each checkpoint before its runs and before its prediction, to make
    those draws reproducible, e.g. ``torch.manual_seed``). ``out``: a directory to write the tidy files into (all or nothing).
    Errors: ``TypeError``/``ValueError`` naming the argument, before anything runs or is written.
    """
    t0 = time.perf_counter()
    make = _factory(env)
    runs = _count("runs", runs, 1)
    moves = _count("moves", moves, 1)
    seed = _count("seed", seed, 0)
    trial = _count("trial", trial, 0)
    if isinstance(policies, (str, bytes)) or not isinstance(policies, Sequence):
        raise TypeError(f"policies must be a sequence of policies, not {type(policies).__name__}")
    policies = list(policies)
    if not policies:
        raise ValueError("policies is empty: give at least the untrained policy")
    step_list = _steps(steps, len(policies))
    if not isinstance(deterministic, bool):
        raise TypeError(f"deterministic must be True or False, not {type(deterministic).__name__}")
    if seed_policy is not None and not callable(seed_policy):
        raise TypeError(f"seed_policy must be a callable seed -> None, not {type(seed_policy).__name__}")
    if state_of is not None and not callable(state_of):
        raise TypeError(f"state_of must be a callable obs -> state, not {type(state_of).__name__}")
    binnings = dict(reward_binnings or {})
    for k in binnings:
        if k not in ("R0", "R2"):
            raise ValueError(f"reward_binnings: unknown binning {k!r} (use 'R0' and 'R2')")
    binners = {k: _binning(k, v) for k, v in binnings.items()}

    probe = make()
    if not isinstance(probe, gym.Env):
        raise TypeError(f"env: the factory returned {type(probe).__name__}, not a gymnasium.Env")
    name = _env_name(probe)
    robot_policies = [isinstance(p, Policy) for p in policies]
    if any(robot_policies):
        if not _is_robot(probe):
            i = robot_policies.index(True)
            raise TypeError(f"policies[{i}]: an entrobot Policy runs only on entrobot's RobotEnv, not {name}")
        if not all(robot_policies):
            i = robot_policies.index(False)
            raise TypeError(f"policies[{i}]: on RobotEnv either every policy is an entrobot Policy or none is")
        if state_of is not None or binnings:
            raise ValueError("state_of, reward_binnings: the robot's own states and binnings apply to entrobot Policy objects")
        # The environment's whole configuration (None: a key left at its default of none).
        config = {
            k: ({kk: vv for kk, vv in v.items() if vv is not None} if isinstance(v, dict) else v)
            for k, v in probe.unwrapped.config.items()
            if v is not None
        }
        config["seed"] = seed
        config["evaluation"] = {**config.get("evaluation", {}), "runs": runs, "moves": moves}
        probe.close()
        doc = json.loads(
            _entrobot.protocol_robot([p.spec for p in policies], step_list, json.dumps(config), trial, name)
        )
        return _finish(doc, out, t0)

    if not isinstance(probe.action_space, spaces.Discrete):
        raise ValueError(f"env: the action space {probe.action_space} is not Discrete")
    state_fn = state_of or _default_state_of(probe.observation_space)
    if state_fn is None:
        raise ValueError(
            f"state_of: the observation space {probe.observation_space} is not discrete; "
            "pass state_of(obs) -> a hashable state"
        )
    actors = [_Actor(p, i, probe.action_space, deterministic) for i, p in enumerate(policies)]
    envs = [probe] + [make() for _ in range(runs - 1)]

    states: list[list[list[Any]]] = []  # [checkpoint][run][move]
    actions = np.zeros((len(policies), runs, moves), dtype=np.int64)
    rewards = np.zeros((len(policies), runs, moves), dtype=np.float64)
    example: dict[Any, Any] = {}  # a first observation of every state met
    try:
        for c, actor in enumerate(actors):
            seeds = [_Seeds(seed, trial, c + 1, r) for r in range(runs)]
            rngs = [_agent_rng(seed, trial, c + 1, r) for r in range(runs)]
            if seed_policy is not None:
                seed_policy(_entrobot.protocol_agent_seed(seed, trial, c + 1, SAMPLING_RUN) >> 1)
            obs = [e.reset(seed=s.next())[0] for e, s in zip(envs, seeds)]
            run_states: list[list[Any]] = [[] for _ in range(runs)]
            for t in range(moves):
                for r, o in enumerate(obs):
                    s = state_fn(o)
                    run_states[r].append(s)
                    example.setdefault(s, o)
                acts = actor(obs, rngs)
                for r, (e, a) in enumerate(zip(envs, acts)):
                    o, reward, terminated, truncated, _ = e.step(a + int(probe.action_space.start))
                    actions[c, r, t] = a
                    rewards[c, r, t] = float(reward)
                    if terminated or truncated:
                        o, _ = e.reset(seed=seeds[r].next())
                    obs[r] = o
            states.append(run_states)
    finally:
        for e in envs:
            e.close()

    # The states met by any checkpoint, in order of first meeting, and each policy's action
    # there: the uniform-state prediction.
    met = list(example)
    state_table = {s: i for i, s in enumerate(met)}
    predicted = []
    for c, actor in enumerate(actors):
        g = _agent_rng(seed, trial, c + 1, PREDICTION_RUN)
        if seed_policy is not None:
            seed_policy(_entrobot.protocol_agent_seed(seed, trial, c + 1, PREDICTION_RUN) >> 1)
        acts = actor([example[s] for s in met], [g] * len(met))
        predicted.append(_info.entropy(np.asarray(acts, dtype=np.int64)))
    h_state = math.log2(len(met))

    r0 = binners.get("R0", lambda r: list(np.sign(r).astype(np.int64) + 1))
    if "R2" in binners:
        r2, r2_text = binners["R2"], "user-supplied"
    else:
        r2, r2_text = _default_r2(rewards.ravel())
    tables: dict[str, dict[Any, int]] = {"R0": {}, "R2": {}}
    checkpoints = []
    for c in range(len(policies)):
        run_rows = []
        for r in range(runs):
            s = _codes(states[c][r], state_table)
            rr = rewards[c, r]
            run_rows.append(
                [
                    float(rr.sum()),
                    _info.entropy(s),
                    _info.entropy(actions[c, r]),
                    _info.entropy(_codes(r0(rr), tables["R0"])),
                    None,
                    _info.entropy(_codes(r2(rr), tables["R2"])),
                ]
            )
        checkpoints.append(
            {
                "checkpoint": c + 1,
                "step": step_list[c],
                "spec": None,
                "predicted_h_action": predicted[c],
                "predicted_h_state": h_state,
                "runs": run_rows,
            }
        )
    doc = {
        "seed": seed,
        "trial": trial,
        "runs": runs,
        "moves": moves,
        "env": name,
        "binnings": {
            "state": "user-supplied state_of(obs)" if state_of else "the observation",
            "R0": "user-supplied" if "R0" in binners else "the sign of the reward: - | 0 | +",
            "R2": r2_text,
        },
        "states_met": len(met),
        "checkpoints": checkpoints,
    }
    return _finish(doc, out, t0)


def _finish(doc: dict[str, Any], out: Any, t0: float) -> Result:
    text = json.dumps(doc)
    if out is None:
        analysis = _entrobot.protocol_analyse(text)
    else:
        analysis = _entrobot.protocol_write(str(out), text, list(sys.argv), time.perf_counter() - t0)
    return Result(doc, json.loads(analysis))


class Checkpointer:
    """Collects frozen snapshots of any agent during its training, then runs the protocol.

    ``record(step, policy)`` keeps a frozen policy (a callable ``obs -> action`` or an object
    with ``predict``); ``maybe(step, agent)`` calls ``agent.snapshot()`` (which must return a
    frozen callable) when ``step`` reaches the next multiple of ``every``; ``finish()`` runs
    :func:`evaluate` over the snapshots with their steps (and writes ``out`` if given).
    Record the untrained agent at step 0 first: it is checkpoint 1.
    """

    def __init__(self, env: Any, *, every: int, **protocol: Any) -> None:
        self.env = _factory(env)
        self.every = _count("every", every, 1)
        for k in protocol:
            if k in ("steps", "policies", "env"):
                raise TypeError(f"Checkpointer() got an unexpected keyword argument {k!r}")
        self.protocol = protocol
        self.policies: list[Any] = []
        self.steps: list[int] = []
        self.next_step = 0

    def record(self, step: int, policy: Any) -> None:
        step = _count("step", step, 0)
        if self.steps and step < self.steps[-1]:
            raise ValueError(f"step = {step}: before the last checkpoint's step {self.steps[-1]}")
        if not (callable(policy) or callable(getattr(policy, "predict", None)) or isinstance(policy, Policy)):
            raise TypeError(f"policy must be a frozen callable obs -> action, not {type(policy).__name__}")
        self.policies.append(policy)
        self.steps.append(step)
        self.next_step = (step // self.every + 1) * self.every

    def maybe(self, step: int, agent: Any) -> bool:
        """Snapshots ``agent`` if ``step`` has reached the next checkpoint; whether it did."""
        if self.steps and step < self.next_step:
            return False
        snapshot = getattr(agent, "snapshot", None)
        if not callable(snapshot):
            raise TypeError(f"agent must have a snapshot() method returning a frozen policy, not {type(agent).__name__}")
        self.record(step, snapshot())
        return True

    def finish(self, out: Any = None) -> Result:
        if not self.policies:
            raise ValueError("Checkpointer.finish: no checkpoint was recorded")
        kwargs = dict(self.protocol)
        if out is not None:
            kwargs["out"] = out
        return evaluate(self.env, self.policies, steps=self.steps, **kwargs)
