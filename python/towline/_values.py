"""Python values as towline's ``KEY=VALUE`` overrides (the command line's ``--set``)."""

from __future__ import annotations

import json
import math
import numbers
import os
from typing import Any, Iterable, Mapping, Union

#: What ``set=`` takes: a mapping of dotted keys to values, or ``"KEY=VALUE"`` strings.
Overrides = Union[Mapping[str, Any], Iterable[str], None]


def toml_value(value: Any) -> str:
    """``value`` as a TOML value: bools, numbers, strings, paths, sequences (lists, tuples,
    numpy arrays) and mappings (inline tables, e.g. a tow point ``{station = 0.5,
    angle_deg = 20}``)."""
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):
        value = value.tolist()  # numpy arrays and scalars
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        x = float(value)
        if math.isnan(x):
            return "nan"
        if math.isinf(x):
            return "inf" if x > 0 else "-inf"
        return repr(x)
    if isinstance(value, os.PathLike):
        value = os.fspath(value)
    if isinstance(value, str):
        # A JSON string is a TOML basic string (the same escapes).
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, Mapping):
        return "{ " + ", ".join(f"{_key(k)} = {toml_value(v)}" for k, v in value.items()) + " }"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(toml_value(v) for v in value) + "]"
    raise TypeError(f"cannot write {value!r} ({type(value).__name__}) as a scenario value")


def _key(k: str) -> str:
    return k if k.replace("_", "").replace("-", "").isalnum() else json.dumps(k)


def overrides(set: Overrides) -> list[str]:
    """``set=`` as ``KEY=VALUE`` strings, in order."""
    if set is None:
        return []
    if isinstance(set, str):
        return [set]
    if isinstance(set, Mapping):
        return [f"{k}={toml_value(v)}" for k, v in set.items()]
    out = []
    for item in set:
        if not isinstance(item, str):
            raise TypeError(f"set= takes a dict or 'KEY=VALUE' strings, not {item!r}")
        out.append(item)
    return out


def vary_axes(vary: Union[Mapping[str, Iterable[Any]], Iterable[str], None]) -> list[str]:
    """``vary=`` as ``KEY=a,b,c`` strings (values with commas go in a study file)."""
    if vary is None:
        return []
    if isinstance(vary, str):
        return [vary]
    if isinstance(vary, Mapping):
        return [f"{k}=" + ",".join(toml_value(v) for v in values) for k, values in vary.items()]
    return [str(v) for v in vary]
