"""towline.study, plan_study and run_planned: the rows of ``towline study``; and the Dask
example, on a LocalCluster of two workers, gives the same rows."""

from __future__ import annotations

import csv
import json
import importlib.util

import pytest

import towline

KEYS = ("regime", "cable_angle_deg", "tow_tension", "min_clearance", "steady", "cable_length")


@pytest.fixture
def small(repo):
    return repo / "python" / "tests" / "data" / "two_points.toml"


def same_rows(a, b):
    assert [r["id"] for r in a] == [r["id"] for r in b]
    for x, y in zip(a, b):
        for k in KEYS:
            if isinstance(x[k], float):
                assert x[k] == pytest.approx(float(y[k]), rel=1e-9, abs=1e-12), (x["id"], k)
            else:
                assert str(x[k]).lower() == str(y[k]).lower(), (x["id"], k)


def test_study_in_memory_gives_the_rows_of_the_command_line(cli, small, tmp_path):
    p = cli("study", str(small), "--quiet", "--out", str(tmp_path / "cli"))
    assert p.returncode == 0, p.stderr
    with open(tmp_path / "cli" / "study.csv", newline="") as f:
        table = list(csv.DictReader(f))
    # study.json has the rows at full precision (study.csv rounds).
    expected = json.loads((tmp_path / "cli" / "study.json").read_text())["runs"]
    assert [r["id"] for r in table] == [r["id"] for r in expected]
    result = towline.study(small)
    assert len(result) == 4 and result.dir is None
    same_rows(result.rows, expected)
    frame = result.to_pandas()
    assert list(frame["id"]) == [r["id"] for r in expected]


def test_a_written_study_resumes_and_has_its_report(small, tmp_path):
    first = towline.study(small, out=tmp_path / "s", jobs=2)
    assert (first.dir / "study.csv").is_file() and (first.dir / "report.html").is_file()
    assert first.times["taken_over"] == 0
    again = towline.study(small, out=tmp_path / "s")
    assert again.times["taken_over"] == 4
    same_rows(again.rows, first.rows)


def test_planned_runs_run_one_by_one_give_the_studys_rows(small):
    planned = towline.plan_study(small)
    assert [p["id"] for p in planned] == [r["id"] for r in towline.study(small).rows]
    assert all("vehicle.tow_point=" + p["tow_point"] in p["set"] for p in planned)
    same_rows([towline.run_planned(p) for p in planned], towline.study(small).rows)


def test_bad_study_input_raises(tmp_path, small):
    with pytest.raises(towline.InputError, match="--vary"):
        towline.study(small, vary=["cable.segments"])
    bad = tmp_path / "bad.toml"
    bad.write_text("tow_points = []\n")
    with pytest.raises(towline.InputError, match="tow_points"):
        towline.plan_study(bad)
    with pytest.raises(towline.InputError, match="jobs"):
        towline.study(small, jobs=0)


def test_the_dask_example_runs_the_study_on_two_workers(repo, small):
    from dask import distributed  # python/test.sh installs it: required, never skipped

    spec = importlib.util.spec_from_file_location("dask_study", repo / "examples" / "dask_study.py")
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            rows = example.run_on_dask(client, str(small))
            ran_on = client.run(lambda: __import__("towline").__version__)
    assert len(ran_on) == 2
    same_rows(rows, towline.study(small).rows)
