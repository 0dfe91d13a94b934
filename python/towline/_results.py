"""Results in memory: a run's (:class:`RunResult`) and a study's (:class:`StudyResult`)."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any, Optional, Union

import numpy as np

from . import _towline


def _array(table: tuple[list[str], bytes, int]) -> tuple[list[str], np.ndarray]:
    columns, data, rows = table
    return columns, np.frombuffer(data, dtype="<f8").reshape(rows, len(columns)).copy()


def _pandas():
    try:
        import pandas
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("to_pandas() needs pandas: pip install pandas") from e
    return pandas


class RunResult:
    """What one run produced, in memory (docs/outputs.md describes every field).

    Attributes:
        summary: summary.json as a dict (tow tension in N, positions in m, the regime,
            the energy budget in J, the version and the overrides).
        final_shape: the cable at the end, one row per node; columns
            :attr:`final_shape_columns` (those of final_shape.csv: node, s, x, y, z, xb, yb,
            zb, tension).
        timeseries: one row per output time; columns :attr:`timeseries_columns` (those of
            timeseries.csv).
        error: why the run stopped early (then the results are partial), or None.
        notes: what the command line would print as notes.
    """

    def __init__(self, native: "_towline.RunOutcome"):
        self._native = native
        self.summary: dict[str, Any] = json.loads(native.summary_json())
        self.final_shape_columns, self.final_shape = _array(native.final_shape())
        self.timeseries_columns, self.timeseries = _array(native.timeseries())
        self.error: Optional[str] = native.error()
        self.notes: list[str] = native.notes()

    @property
    def partial(self) -> bool:
        """Whether the run stopped early."""
        return self.error is not None

    @property
    def resolved(self) -> str:
        """The scenario as run, every default and override applied (scenario.resolved.toml)."""
        return self._native.resolved()

    def column(self, name: str) -> np.ndarray:
        """One column of :attr:`timeseries` or :attr:`final_shape` by its CSV name."""
        if name in self.timeseries_columns:
            return self.timeseries[:, self.timeseries_columns.index(name)]
        if name in self.final_shape_columns:
            return self.final_shape[:, self.final_shape_columns.index(name)]
        raise KeyError(f"no column {name!r} in timeseries or final_shape")

    def to_pandas(self, table: str = "timeseries"):
        """``timeseries`` (default) or ``final_shape`` as a pandas DataFrame (needs pandas)."""
        pd = _pandas()
        if table == "timeseries":
            return pd.DataFrame(self.timeseries, columns=self.timeseries_columns)
        if table == "final_shape":
            frame = pd.DataFrame(self.final_shape, columns=self.final_shape_columns)
            frame["node"] = frame["node"].astype(int)
            return frame
        raise ValueError(f"table must be 'timeseries' or 'final_shape', not {table!r}")

    def write(self, out: Union[str, os.PathLike, None] = None, force: bool = False) -> Path:
        """Writes the files of ``towline run`` (summary.json, the CSVs, plots, VTK) into
        ``out`` (default ``out/<name>``), atomically and under the results policy
        (docs/outputs.md); returns the folder."""
        return Path(self._native.write(None if out is None else os.fspath(out), force))

    def __repr__(self) -> str:
        s = self.summary
        state = f"partial: {self.error}" if self.error else f"regime {s.get('regime')}"
        return f"<towline.RunResult tow_tension={s['tow_tension']:.3f} N, {state}>"


class StudyResult:
    """A study's rows in memory (one per run, the columns of study.csv) and, if it was
    written, its folder.

    Attributes:
        rows: one dict per run, in plan order (docs/study.md lists the keys).
        dir: the results folder, or None when nothing was written.
        times: where the wall time went (s): planning, flow fields, runs, writing.
    """

    def __init__(self, rows: list[dict[str, Any]], dir: Optional[str], times: dict[str, Any]):
        self.rows = rows
        self.dir = None if dir is None else Path(dir)
        self.times = times

    @property
    def failed(self) -> list[dict[str, Any]]:
        """The rows of runs that stopped early."""
        return [r for r in self.rows if r.get("error")]

    def count(self, regime: str) -> int:
        """How many runs ended in ``regime`` ('free', 'transition', 'attached')."""
        return sum(1 for r in self.rows if not r.get("error") and r.get("regime") == regime)

    def to_pandas(self):
        """The rows as a pandas DataFrame (needs pandas); tow_point_body as xb, yb, zb."""
        pd = _pandas()
        frame = pd.DataFrame(self.rows)
        if "tow_point_body" in frame:
            frame[["xb", "yb", "zb"]] = pd.DataFrame(frame.pop("tow_point_body").tolist(), index=frame.index)
        return frame

    def __len__(self) -> int:
        return len(self.rows)

    def __repr__(self) -> str:
        counts = ", ".join(f"{self.count(r)} {r}" for r in ("free", "transition", "attached"))
        return f"<towline.StudyResult {len(self.rows)} runs: {counts}, {len(self.failed)} failed>"
