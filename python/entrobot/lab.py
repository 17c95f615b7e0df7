"""The lab's commands as functions returning plain dicts and lists of records (so that
``pandas.DataFrame(records)`` just works), mirroring the CLI's JSON."""

from __future__ import annotations

import json
from typing import Any

from . import _entrobot
from ._config import config_json


def learn(*, trial: int = 0, **config: Any) -> dict[str, Any]:
    """One learning trial, as ``entrobot learn --json`` (``seed``, ``moves``,
    ``visited_states``, ``policies``) plus ``steps``: every move, the rows of learning.csv
    (``t, x, y, heading, state, state_name, explore, action, reward, policy``)."""
    return json.loads(_entrobot.learn(config_json("learn", config), int(trial)))


def evaluate(policy: str, **config: Any) -> dict[str, Any]:
    """Frozen runs of ``policy`` (a robot policy spec such as ``"none=F,FL=R,FR=A"`` as
    ``entrobot evaluate --policy``), as ``entrobot evaluate --json`` plus ``run_measures``."""
    return json.loads(_entrobot.evaluate(str(policy), config_json("evaluate", config)))


def reproduce(*, trial: int = 0, **config: Any) -> dict[str, Any]:
    """The paper's experiment: ``config``, ``policies`` (Table 1), ``summary`` (records like
    summary.csv), ``runs`` (like runs.csv), ``learning`` (like learning.csv), ``findings``."""
    return json.loads(_entrobot.reproduce_json(config_json("reproduce", config), int(trial)))
