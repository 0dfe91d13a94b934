"""towline.sample_flow and towline.flow_forces: the numbers of ``towline flow sample`` and
``towline flow forces``."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest

import towline

POINTS = np.array(
    [
        [-3.0, 0.0, 0.30],  # above the hull, aft of the sail
        [-1.0, 0.35, 0.10],  # beside the hull
        [-2.0, 0.0, 0.00],  # inside the hull
        [-5.0, 0.0, 0.05],  # in the wake
        [1.0, 0.0, 0.0],  # ahead of the bow
    ]
)


def test_samples_are_those_of_flow_sample(cli, tmp_path, repo):
    default = repo / "scenarios" / "default.toml"
    points = tmp_path / "p.csv"
    points.write_text("x,y,z\n" + "".join(f"{x!r},{y!r},{z!r}\n" for x, y, z in POINTS.tolist()))
    p = cli("flow", "sample", str(default), "--points", str(points), "--out", str(tmp_path / "v.csv"))
    assert p.returncode == 0, p.stderr
    with open(tmp_path / "v.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    expected = np.array([[float(r[k]) for k in ("u", "v", "w")] for r in rows])
    cp = np.array([float(r["cp"]) for r in rows])

    v = towline.sample_flow(default, POINTS)
    assert v.shape == (len(POINTS), 3)
    np.testing.assert_allclose(v, expected, rtol=1e-9, atol=1e-12)
    full = towline.sample_flow(default, POINTS, full=True)
    np.testing.assert_allclose(full.cp, cp, rtol=1e-9, atol=1e-12)
    assert full.inside.tolist() == [False, False, True, False, False]
    # Inside the vehicle the water moves with it: zero velocity relative to the body.
    assert (v[2] == 0).all()
    # Far ahead the onset flow is the tow speed against x.
    assert v[4, 0] == pytest.approx(-4.0, rel=0.05)


def test_a_scenario_and_overrides_select_the_vehicle_state():
    slow = towline.sample_flow(None, POINTS[:1], set={"vehicle.speed": 2.0})
    fast = towline.sample_flow(towline.Scenario(), POINTS[:1])
    # Potential flow and a thin boundary layer outside it: the velocity scales with the speed.
    assert slow[0, 0] == pytest.approx(fast[0, 0] / 2, rel=0.02)


def test_bad_points_are_input_errors():
    with pytest.raises(towline.InputError, match="must be \\(n, 3\\)"):
        towline.sample_flow(None, [[1.0, 2.0]])
    with pytest.raises(towline.InputError, match="points\\[1\\]: y = NaN"):
        towline.sample_flow(None, [[0.0, 0.0, 1.0], [0.0, float("nan"), 1.0]])


def test_forces_are_those_of_flow_forces(cli, repo):
    p = cli("flow", "forces", str(repo / "scenarios" / "default.toml"))
    assert p.returncode == 0, p.stderr
    expected = json.loads(p.stdout)
    got = towline.flow_forces()
    assert got["resistance"] == pytest.approx(expected["resistance"], rel=1e-12)
    assert got["thrust"] == pytest.approx(expected["thrust"], rel=1e-12)
    assert got["resistance"] == pytest.approx(got["friction"] + got["pressure"], rel=1e-12)


def test_lines_behind_the_sail_are_those_of_flow_lines(cli, tmp_path, repo):
    default = repo / "scenarios" / "default.toml"
    p = cli("flow", "lines", str(default), "--out", str(tmp_path / "l.csv"), "--heights", "0.03,0.1", "--points", "20")
    assert p.returncode == 0, p.stderr
    with open(tmp_path / "l.csv", newline="") as f:
        rows = list(csv.reader(f))
    lines = towline.flow_lines(default, heights=[0.03, 0.1], points=20)
    assert lines.columns == rows[0]
    np.testing.assert_allclose(lines.data, np.array(rows[1:], dtype=float), rtol=1e-9, atol=1e-12)
    with pytest.raises(towline.InputError, match="heights"):
        towline.flow_lines(default, heights=[])


def test_exported_grid_and_geometry_are_the_command_lines_files(cli, tmp_path, repo):
    default = repo / "scenarios" / "default.toml"
    assert cli("flow", "export", str(default), "--out", str(tmp_path / "cli.vti"), "--spacing", "0.2").returncode == 0
    towline.flow_export(default, tmp_path / "py.vti", spacing=0.2)
    assert (tmp_path / "py.vti").read_bytes() == (tmp_path / "cli.vti").read_bytes()
    assert cli("geometry", "suboff-aff1", "--stl", str(tmp_path / "cli.stl"), "--resolution", "32").returncode == 0
    info = towline.geometry("suboff-aff1", tmp_path / "py.stl", resolution=32)
    assert (tmp_path / "py.stl").read_bytes() == (tmp_path / "cli.stl").read_bytes()
    assert info["triangles"] > 0 and info["volume"] > 0
    with pytest.raises(towline.InputError, match="suboff-aff9"):
        towline.geometry("suboff-aff9", tmp_path / "x.stl")
    (tmp_path / "mine.vti").write_text("not towline's")
    with pytest.raises(towline.InputError, match="mine.vti"):
        towline.flow_export(default, tmp_path / "mine.vti", spacing=0.2)
    assert (tmp_path / "mine.vti").read_text() == "not towline's"
