"""``towline.Scenario``: a scenario built and edited in code."""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any, Optional, Union

from . import _towline
from ._values import Overrides, overrides, toml_value

_ORIGIN = "<scenario built in Python>"


class Scenario:
    """A scenario: the bundled default, a TOML file, or TOML text, with overrides.

    Every change is checked at once with the rules the command line applies (an
    :class:`towline.InputError` names the key, the value and the rule, and leaves the
    scenario as it was). Keys are the dotted keys of docs/scenario.md::

        s = towline.Scenario()                      # the bundled default
        s["cable.segments"] = 40
        s.update({"simulation.integrator": "rk4", "simulation.duration": 10})
        s["vehicle.tow_point"] = {"station": 0.5, "angle_deg": 20}
        s["cable.length"]                           # 6.0 (m), every default applied
        result = towline.run(s)
    """

    def __init__(self, path: Union[str, os.PathLike, None] = None, *, text: Optional[str] = None, set: Overrides = None):
        """The scenario in file ``path``, or TOML ``text``, or the bundled default, with
        ``set`` overrides (a dict of dotted keys, or ``"KEY=VALUE"`` strings)."""
        if path is not None and text is not None:
            raise TypeError("give a scenario file or its text, not both")
        self._path: Optional[str] = None if path is None else os.fspath(path)
        self._text = text
        self._set: list[str] = []
        self._resolved: dict[str, Any] = {}
        self._toml = ""
        self.notes: list[str] = []
        """Notes about the scenario as read (e.g. a tow point lifted onto the sail)."""
        self._apply(overrides(set))

    @classmethod
    def load(cls, path: Union[str, os.PathLike], set: Overrides = None) -> "Scenario":
        """The scenario in TOML file ``path`` (relative paths in it are from its folder)."""
        return cls(path, set=set)

    @classmethod
    def from_toml(cls, text: str, set: Overrides = None) -> "Scenario":
        """The scenario in TOML ``text`` (relative paths in it are from the working folder)."""
        return cls(text=text, set=set)

    def _source(self) -> dict[str, Any]:
        return {"path": self._path, "text": self._text, "origin": _ORIGIN}

    def _apply(self, more: list[str]) -> None:
        candidate = self._set + more
        toml_text, resolved, notes = _towline.resolve(set=candidate, **self._source())
        self._set, self._toml, self._resolved, self.notes = candidate, toml_text, json.loads(resolved), notes

    def set(self, key: str, value: Any) -> "Scenario":
        """Sets dotted ``key`` to ``value`` (checked now); returns the scenario, to chain."""
        self._apply([f"{key}={toml_value(value)}"])
        return self

    def update(self, values: Overrides) -> "Scenario":
        """Sets several keys at once, checked together (for keys that must change together)."""
        self._apply(overrides(values))
        return self

    def __setitem__(self, key: str, value: Any) -> None:
        self.set(key, value)

    def __getitem__(self, key: str) -> Any:
        """The value of dotted ``key`` as towline reads it, every default applied."""
        node: Any = self._resolved
        for part in key.split("."):
            if not isinstance(node, dict) or part not in node:
                raise KeyError(key)
            node = node[part]
        return node

    def get(self, key: str, default: Any = None) -> Any:
        """The value of dotted ``key``, or ``default`` where the scenario has none."""
        try:
            return self[key]
        except KeyError:
            return default

    @property
    def name(self) -> str:
        """The scenario's name (it names the results folder ``out/<name>``)."""
        return self["name"]

    @property
    def overrides(self) -> list[str]:
        """The overrides applied, as ``KEY=VALUE`` (what ``--set`` would take)."""
        return list(self._set)

    def to_dict(self) -> dict[str, Any]:
        """Every key as towline reads it, defaults applied (a deep copy)."""
        return json.loads(json.dumps(self._resolved))

    def to_toml(self) -> str:
        """The scenario as TOML, every default and override applied (scenario.resolved.toml);
        ``towline run`` on it runs this scenario."""
        return self._toml

    def save(self, path: Union[str, os.PathLike]) -> Path:
        """Writes :meth:`to_toml` to ``path`` atomically (a temporary file, then a rename)."""
        target = Path(path)
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent or ".")
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as f:
                f.write(self._toml)
            os.replace(tmp, target)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
        return target

    def copy(self) -> "Scenario":
        """An independent copy."""
        other = object.__new__(Scenario)
        other.__dict__.update(self.__dict__)
        other._set = list(self._set)
        other._resolved = self.to_dict()
        other.notes = list(self.notes)
        return other

    def __repr__(self) -> str:
        source = repr(self._path) if self._path else ("text" if self._text else "default")
        return f"towline.Scenario({source}, name={self.name!r}, overrides={self._set!r})"


def source_of(scenario: Union["Scenario", str, os.PathLike, None], set: Overrides) -> dict[str, Any]:
    """The native module's arguments for ``scenario`` with ``set`` on top."""
    extra = overrides(set)
    if scenario is None:
        return {"path": None, "text": None, "origin": _ORIGIN, "set": extra}
    if isinstance(scenario, Scenario):
        return {**scenario._source(), "set": scenario._set + extra}
    if isinstance(scenario, (str, os.PathLike)):
        return {"path": os.fspath(scenario), "text": None, "origin": _ORIGIN, "set": extra}
    raise TypeError(f"scenario must be a towline.Scenario, a path or None, not {type(scenario).__name__}")
