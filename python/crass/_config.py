"""How the `config` and `overrides` arguments become a validated configuration."""

import json
import os
from collections.abc import Mapping, Sequence
from typing import NamedTuple, Optional

from . import _core


class ConfigSource(NamedTuple):
    """A configuration as text that can travel to another process or machine: the
    YAML text (None: the built-in default), the name messages and the report give
    it, and the overrides as "stage.key=value" strings."""

    text: Optional[str]
    name: str
    sets: tuple

    def load(self) -> "_core.Config":
        """Parses and validates it (raises ConfigError)."""
        return _core.parse_config(self.text, self.name, list(self.sets))


def _is_path(config) -> bool:
    if isinstance(config, os.PathLike):
        return True
    return "\n" not in config and (config.endswith((".yaml", ".yml")) or os.path.isfile(config))


def _plain(value):
    """numpy scalars and arrays, paths and tuples in a dict configuration."""
    if hasattr(value, "tolist"):
        return value.tolist()
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    raise TypeError(f"config: {type(value).__name__} values cannot go into a configuration")


def override_strings(overrides) -> tuple:
    """The overrides as "stage.key=value" strings, like `crass fill --set`."""
    if overrides is None:
        return ()
    if isinstance(overrides, Mapping):
        sets = []
        for name, value in overrides.items():
            if not isinstance(name, str):
                raise TypeError(f"overrides: keys must be 'stage.key' strings, got {name!r}")
            text = value if isinstance(value, str) else json.dumps(value, default=_plain)
            sets.append(f"{name}={text}")
        return tuple(sets)
    if isinstance(overrides, str) or not isinstance(overrides, Sequence):
        raise TypeError("overrides must be a dict {'stage.key': value} or a list of 'stage.key=value' strings")
    for item in overrides:
        if not isinstance(item, str):
            raise TypeError(f"overrides: expected 'stage.key=value' strings, got {item!r}")
    return tuple(overrides)


def resolve(config=None, overrides=None):
    """(ConfigSource, validated configuration) for `config` (None, a YAML path, a YAML
    string or a dict) and `overrides`; raises ConfigError as `crass fill -c` would."""
    sets = override_strings(overrides)
    if config is None:
        source = ConfigSource(None, "built-in default", sets)
    elif isinstance(config, Mapping):
        source = ConfigSource(json.dumps(config, indent=1, default=_plain), "<dict>", sets)
    elif isinstance(config, (str, os.PathLike)) and _is_path(config):
        path = os.fspath(config)
        parsed = _core.load_config(path, list(sets))  # the CLI's messages, a missing file too
        with open(path, encoding="utf-8", errors="replace") as f:
            return ConfigSource(f.read(), path, sets), parsed
    elif isinstance(config, str):
        source = ConfigSource(config, "<string>", sets)
    else:
        raise TypeError(f"config must be None, a YAML path, a YAML string or a dict, got {type(config).__name__}")
    return source, source.load()


def load(config=None, overrides=None) -> "_core.Config":
    """The validated configuration for `config` and `overrides`."""
    return resolve(config, overrides)[1]
