"""The robot as a Gymnasium environment (:class:`RobotEnv`) and many robots stepped in Rust
in one call (:class:`RobotVectorEnv`)."""

from __future__ import annotations

from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from . import _entrobot
from ._config import config_json, validated

#: Action letters in index order.
ACTIONS = ("F", "L", "R", "A", "N")


def _max_moves(caller: str, max_moves: Any, kwargs: dict[str, Any]) -> int:
    if "seed" in kwargs:
        raise TypeError(f"{caller}() got an unexpected keyword argument 'seed': seed with reset(seed=...)")
    if max_moves is None:
        return int(validated(caller, kwargs)["evaluation"]["moves"])
    if isinstance(max_moves, bool) or not hasattr(max_moves, "__index__"):
        raise TypeError(f"{caller}: max_moves must be an integer, not {type(max_moves).__name__}")
    max_moves = int(max_moves)
    if max_moves < 1:
        raise ValueError(f"{caller}: max_moves = {max_moves}: must be at least 1")
    return max_moves


def _draw_seed(rng: np.random.Generator) -> int:
    # One raw 64-bit draw of the generator, halved to [0, 2**63): cheaper than
    # ``rng.integers`` (it matters at every autoreset of the vector env).
    return int(rng.bit_generator.random_raw()) >> 1


class RobotEnv(gym.Env):
    """The square robot with four floor sensors in its arena (docs/model.md §1–4).

    Observation: the sensor state, ``Discrete(16)`` (bitmask FL=1, FR=2, RL=4, RR=8).
    Action: ``Discrete(5)``, F L R A N in that order. Reward: the paper's points. Never
    terminates; truncated after ``max_moves`` moves (default: ``evaluation_moves``, 200).

    ``reset(seed=S)`` seeds the world's motion noise with the world stream of learning trial 0
    of master seed ``S`` (docs/model.md §8), so replaying a learning trial's actions reproduces it;
    ``reset()`` draws the master seed from ``self.np_random``.

    Every configuration key is a keyword argument ``section_key`` (``world_turn_noise_max=0``,
    ``world_robot_width=10.0``, ``evaluation_moves=500``, …); ``info`` has ``x``, ``y``,
    ``heading`` (the pose after the move), ``state_name`` and ``t``.
    """

    metadata = {"render_modes": ["rgb_array", "ansi"], "render_fps": 10}

    def __init__(
        self,
        render_mode: str | None = None,
        max_moves: int | None = None,
        render_scale: float = 3.0,
        **config: Any,
    ) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(
                f"RobotEnv: render_mode = {render_mode!r}: one of None, 'rgb_array', 'ansi'"
            )
        self.max_moves = _max_moves("RobotEnv", max_moves, config)
        self.render_mode = render_mode
        self.render_scale = float(render_scale)
        self.config = validated("RobotEnv", config)
        self._core = _entrobot.RobotCore(
            config_json("RobotEnv", config), self.max_moves, render_mode is not None
        )
        self.observation_space = spaces.Discrete(16)
        self.action_space = spaces.Discrete(5)
        self.master_seed: int | None = None

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[int, dict[str, Any]]:
        super().reset(seed=seed)
        master = seed if seed is not None else _draw_seed(self.np_random)
        self.master_seed = int(master) % 2**64
        return self._core.reset(self.master_seed)

    def step(self, action: Any) -> tuple[int, SupportsFloat, bool, bool, dict[str, Any]]:
        return self._core.step(action)

    @property
    def pose(self) -> tuple[float, float, float]:
        """The current pose ``(x, y, heading)``."""
        return self._core.pose

    def render(self) -> Any:
        if self.render_mode == "rgb_array":
            return self._core.render_rgb(self.render_scale)
        if self.render_mode == "ansi":
            return self._core.render_ansi()
        return None


class RobotVectorEnv(VectorEnv):
    """``num_envs`` robots stepped inside Rust in one call, numpy arrays in and out.

    Gymnasium ≥ 1.0 ``VectorEnv`` with ``metadata["autoreset_mode"] = AutoresetMode.NEXT_STEP``
    (as ``SyncVectorEnv`` by default): the step after a robot's episode ends resets it (its
    action is ignored, reward 0). Step for step it equals ``SyncVectorEnv`` of ``RobotEnv`` with
    the same seeds. ``infos`` has ``x``, ``y``, ``heading`` and ``t`` (with ``_x``… masks).
    """

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def __init__(self, num_envs: int = 1, max_moves: int | None = None, **config: Any) -> None:
        if isinstance(num_envs, bool) or not hasattr(num_envs, "__index__") or int(num_envs) < 1:
            raise ValueError(f"RobotVectorEnv: num_envs = {num_envs!r}: must be an integer ≥ 1")
        if int(num_envs) >= 2**64:
            # Past what the extension can even count (it would raise OverflowError converting
            # it): more robots than any memory holds, refused as the sized ones are.
            raise ValueError(
                f"RobotVectorEnv: num_envs = {int(num_envs)}: more robots than any memory holds "
                "(at least 2**64)"
            )
        self.num_envs = int(num_envs)
        self.max_moves = _max_moves("RobotVectorEnv", max_moves, config)
        self.config = validated("RobotVectorEnv", config)
        self._core = _entrobot.VecCore(
            config_json("RobotVectorEnv", config), self.num_envs, self.max_moves
        )
        self.single_observation_space = spaces.Discrete(16)
        self.single_action_space = spaces.Discrete(5)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.render_mode = None
        n = self.num_envs
        self._rngs: list[np.random.Generator | None] = [None] * n
        self._pending = np.zeros(n, dtype=np.uint64)
        self._ones = np.ones(n, dtype=bool)
        self._ones.flags.writeable = False
        self._moves = np.zeros(n, dtype=np.int64)
        self._done = np.zeros(n, dtype=bool)

    def _rng(self, i: int) -> np.random.Generator:
        rng = self._rngs[i]
        if rng is None:
            rng, _ = gym.utils.seeding.np_random()
            self._rngs[i] = rng
        return rng

    def _infos(self, x: np.ndarray, y: np.ndarray, h: np.ndarray) -> dict[str, Any]:
        ones = self._ones  # read-only, shared by the masks
        return {"x": x, "_x": ones, "y": y, "_y": ones, "heading": h, "_heading": ones,
                "t": self._moves, "_t": ones}

    def reset(
        self, *, seed: int | list[int | None] | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        n = self.num_envs
        if seed is None:
            seeds: list[int | None] = [None] * n
        elif isinstance(seed, int):
            seeds = [seed + i for i in range(n)]
        else:
            seeds = list(seed)
            if len(seeds) != n:
                raise ValueError(f"RobotVectorEnv.reset: {len(seeds)} seeds for {n} robots")
        masters = np.empty(n, dtype=np.uint64)
        for i, s in enumerate(seeds):
            if s is not None:
                self._rngs[i], _ = gym.utils.seeding.np_random(s)
                masters[i] = int(s) % 2**64
            else:
                masters[i] = _draw_seed(self._rng(i))
        obs = np.empty(n, dtype=np.int64)
        x, y, h = np.empty((3, n))
        self._core.reset(masters, obs, x, y, h)
        self._moves = np.zeros(n, dtype=np.int64)
        self._done = np.zeros(n, dtype=bool)
        return obs, self._infos(x, y, h)

    def step(
        self, actions: Any
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        n = self.num_envs
        a = np.ascontiguousarray(actions, dtype=np.int64)
        if a.shape != (n,):
            raise ValueError(f"RobotVectorEnv.step: actions of shape {a.shape}, expected ({n},)")
        obs = np.empty(n, dtype=np.int64)
        trunc = np.empty(n, dtype=bool)
        rew, x, y, h = np.empty((4, n))
        count = self._core.step(a, self._pending, obs, rew, trunc, x, y, h)
        moves = self._moves + 1
        moves[self._done] = 0
        self._moves = moves
        self._done = trunc
        if count:
            for i in np.flatnonzero(trunc):
                self._pending[i] = _draw_seed(self._rng(int(i)))
        return obs, rew, np.zeros(n, dtype=bool), trunc.copy(), self._infos(x, y, h)
