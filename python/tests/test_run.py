"""towline.run: results in memory, the same as ``towline run`` writes."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest

import towline
from conftest import SHORT


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array(rows[1:], dtype=float)


def test_run_gives_the_results_the_command_line_writes(cli, tmp_path):
    out = tmp_path / "cli"
    p = cli("run", "--quiet", "--out", str(out), "--set", "simulation.duration=2")
    assert p.returncode == 0, p.stderr
    r = towline.run(set=SHORT)

    columns, shape = read_csv(out / "final_shape.csv")
    assert r.final_shape_columns == columns == ["node", "s", "x", "y", "z", "xb", "yb", "zb", "tension"]
    np.testing.assert_allclose(r.final_shape, shape, rtol=1e-9, atol=1e-12)
    columns, series = read_csv(out / "timeseries.csv")
    assert r.timeseries_columns == columns
    np.testing.assert_allclose(r.timeseries, series, rtol=1e-9, atol=1e-12)

    summary = json.loads((out / "summary.json").read_text())
    assert set(r.summary) == set(summary)
    for key in ("tow_tension", "cable_angle_deg", "min_clearance", "steps", "time_step"):
        assert r.summary[key] == pytest.approx(summary[key], rel=1e-9), key
    for key in ("regime", "integrator", "steady", "end_position_body"):
        assert r.summary[key] == summary[key], key
    assert r.summary["energy"]["tow_work"] == pytest.approx(summary["energy"]["tow_work"], rel=1e-9)
    # The overrides as each front end was given them (Python writes floats with their repr).
    assert summary["overrides"] == ["simulation.duration=2"]
    assert r.summary["overrides"] == ["simulation.duration=2.0"]


def test_result_columns_read_by_name_and_into_pandas():
    r = towline.run(set=SHORT)
    # The last output is the final state: the time series' last tension is the summary's.
    assert r.column("tow_tension")[-1] == pytest.approx(r.summary["tow_tension"], rel=1e-12)
    assert r.column("t")[-1] == pytest.approx(2.0)
    assert r.final_shape.shape == (r.summary["segments"] + 1, 9)
    import pandas as pd  # python/test.sh installs it: required, never skipped

    frame = r.to_pandas()
    assert list(frame.columns) == r.timeseries_columns
    assert frame["tow_tension"].iloc[-1] == r.summary["tow_tension"]
    shape = r.to_pandas("final_shape")
    assert shape["node"].dtype.kind == "i" and len(shape) == r.final_shape.shape[0]
    assert isinstance(frame, pd.DataFrame)


def test_written_results_are_those_of_the_command_line(tmp_path):
    r = towline.run(set=SHORT)
    folder = r.write(tmp_path / "py")
    for name in ("summary.json", "scenario.resolved.toml", "final_shape.csv", "timeseries.csv", "timeseries.svg", "cable.pvd"):
        assert (folder / name).is_file(), name
    assert json.loads((folder / "summary.json").read_text())["tow_tension"] == r.summary["tow_tension"]
    # The resolved scenario reproduces the run.
    again = towline.run(folder / "scenario.resolved.toml")
    np.testing.assert_allclose(again.final_shape, r.final_shape, rtol=1e-9, atol=1e-12)


def test_writing_over_a_users_files_is_refused_and_nothing_is_written(tmp_path):
    r = towline.run(set=SHORT)
    (tmp_path / "mine.txt").write_text("a user's file")
    with pytest.raises(towline.InputError, match="mine.txt"):
        r.write(tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["mine.txt"]


def test_a_diverging_run_raises_with_its_partial_results(cli, tmp_path):
    unstable = {"simulation.integrator": "rk4", "simulation.time_step": 5e-4}
    with pytest.raises(towline.DivergedError) as caught:
        towline.run(set=unstable)
    result = caught.value.result
    assert result.partial and result.summary["partial"] is True
    assert "t = " in str(caught.value) and "node" in str(caught.value)
    # The same message as the command line's, which exits 1.
    p = cli("run", "--quiet", "--out", str(tmp_path / "d"), "--set", "simulation.integrator=rk4", "--set", "simulation.time_step=0.0005")
    assert p.returncode == 1
    assert str(caught.value) in p.stderr
    assert isinstance(caught.value, towline.RunError) and isinstance(caught.value, towline.TowlineError)
    # check=False returns the partial results instead.
    partial = towline.run(set=unstable, check=False)
    assert partial.error == str(caught.value)
    assert partial.timeseries.shape[0] >= 1 and np.isfinite(partial.timeseries).all()
