"""entrobot: the robot of *Does Learning Imply a Decrease in the Entropy of Behavior?* as a
Gymnasium environment, its information toolkit on numpy arrays, and the experiment, all from
the Rust crates of the entrobot workspace.

>>> import gymnasium, entrobot
>>> env = gymnasium.make("entrobot/Robot-v0")
>>> obs, info = env.reset(seed=1)
"""

from __future__ import annotations

import gymnasium as _gym

from . import info
from ._config import KEYS as CONFIG_KEYS
from ._entrobot import __version__, world_stream_seed
from .env import ACTIONS, RobotEnv, RobotVectorEnv
from .lab import evaluate, learn, reproduce

__all__ = [
    "ACTIONS",
    "CONFIG_KEYS",
    "RobotEnv",
    "RobotVectorEnv",
    "__version__",
    "evaluate",
    "info",
    "learn",
    "reproduce",
    "world_stream_seed",
]

ENV_ID = "entrobot/Robot-v0"
if ENV_ID not in _gym.registry:
    _gym.register(
        id=ENV_ID,
        entry_point="entrobot.env:RobotEnv",
        vector_entry_point="entrobot.env:RobotVectorEnv",
    )
