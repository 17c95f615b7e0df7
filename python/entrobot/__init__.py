"""entrobot: the robot of *Does Learning Imply a Decrease in the Entropy of Behavior?* as a
Gymnasium environment, its information toolkit on numpy arrays, and the experiment, all from
the Rust crates of the entrobot workspace.

>>> import gymnasium, entrobot
>>> env = gymnasium.make("entrobot/Robot-v0")
>>> obs, info = env.reset(seed=1)
"""

from __future__ import annotations

import zlib as _zlib
from pathlib import Path as _Path


def _build_id() -> str:
    """The checksum of this package's Python files that crates/py/build.rs embeds in the
    extension (file contents, never file times: they mean nothing in a wheel)."""
    root = _Path(__file__).parent
    files = sorted(
        (p.relative_to(root).as_posix(), p)
        for p in root.rglob("*.py")
        if "__pycache__" not in p.parts
    )
    data = b"".join(rel.encode() + b"\0" + p.read_bytes() + b"\0" for rel, p in files)
    return f"{_zlib.crc32(data):08x}{_zlib.adler32(data):08x}"


# The extension must exist and be built beside these very Python files.
try:
    from . import _entrobot
except ImportError as _e:
    raise ImportError(
        f"entrobot: the Rust extension entrobot._entrobot is missing from {__path__[0]} "
        f"({_e}): build it with `pip install .` (or `maturin develop`) at the repository root"
    ) from _e
if getattr(_entrobot, "BUILD_ID", "").partition("+")[2] != _build_id():
    raise ImportError(
        f"entrobot: the Rust extension {_entrobot.__file__} was built from other sources "
        f"(build {getattr(_entrobot, 'BUILD_ID', 'unknown')}) than these Python files "
        f"(build {_entrobot.__version__}+{_build_id()}): rebuild it with `pip install .` "
        "(or `maturin develop`) at the repository root"
    )

import gymnasium as _gym  # noqa: E402

from . import compat, info, protocol  # noqa: E402
from ._config import KEYS as CONFIG_KEYS  # noqa: E402
from ._entrobot import __version__, world_stream_seed  # noqa: E402
from .env import ACTIONS, RobotEnv, RobotVectorEnv  # noqa: E402
from .lab import evaluate, learn, reproduce  # noqa: E402

__all__ = [
    "ACTIONS",
    "CONFIG_KEYS",
    "RobotEnv",
    "RobotVectorEnv",
    "__version__",
    "compat",
    "evaluate",
    "info",
    "protocol",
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
