"""Configuration keywords: every key of the TOML file as ``section_key`` (``world_turn_noise_max``)."""

from __future__ import annotations

import json
from typing import Any

from . import _entrobot

_SECTIONS = ("world", "learning", "learner", "evaluation")
#: keyword name -> (section, key, kind)
KEYS: dict[str, tuple[str, str, str]] = {}
for _section, _key, _kind in _entrobot.config_keys():
    KEYS[f"{_section}_{_key}" if _section else _key] = (_section, _key, _kind)


def config_table(caller: str, kwargs: dict[str, Any], *, allow_seed: bool = True) -> dict[str, Any]:
    """The TOML tables of ``kwargs`` (keys ``section_key``); ``None`` values keep the default.

    Raises TypeError for an unknown keyword (as Python does for any function), ValueError for a
    value of the wrong type.
    """
    table: dict[str, Any] = {}
    for name, value in kwargs.items():
        spec = KEYS.get(name)
        if spec is None or (name == "seed" and not allow_seed):
            known = ", ".join(k for k in KEYS if allow_seed or k != "seed")
            raise TypeError(
                f"{caller}() got an unexpected keyword argument {name!r}; "
                f"configuration keywords are section_key, one of: {known}"
            )
        if value is None:
            continue
        section, key, kind = spec
        if kind in ("float", "float-or-none") and isinstance(value, int) and not isinstance(value, bool):
            value = float(value)
        elif kind == "int" and hasattr(value, "__index__") and not isinstance(value, bool):
            value = int(value)
        elif kind in ("float", "float-or-none") and hasattr(value, "item"):
            value = float(value)
        if not isinstance(value, (str, int, float, bool)):
            raise ValueError(f"{caller}: {name} = {value!r}: expected a {kind.replace('-or-none', '')}")
        if section:
            table.setdefault(section, {})[key] = value
        else:
            table[key] = value
    return table


def config_json(caller: str, kwargs: dict[str, Any], *, allow_seed: bool = True) -> str:
    return json.dumps(config_table(caller, kwargs, allow_seed=allow_seed))


def validated(caller: str, kwargs: dict[str, Any]) -> dict[str, Any]:
    """The whole validated configuration as nested dicts (defaults filled in)."""
    return json.loads(_entrobot.validate_config(config_json(caller, kwargs), caller))
