"""Bad input raises towline.InputError with the command line's message; towline.Scenario
builds and edits scenarios with the same checks."""

from __future__ import annotations

import pytest

import towline
from conftest import SHORT

BAD = [
    ["cable.segments=-3"],
    ["simulation.integrator=euler"],
    ["cable.lenght=6"],
    ["vehicle.tow_point=paper-99"],
]


def cli_message(p) -> str:
    assert p.returncode == 2, p.stderr
    prefix = "towline: bad input: "
    line = [l for l in p.stderr.splitlines() if l.startswith(prefix)]
    assert line, p.stderr
    return line[-1][len(prefix):]


@pytest.mark.parametrize("bad", BAD, ids=lambda b: b[0])
def test_bad_input_raises_the_command_lines_message(cli, tmp_path, bad):
    args = ["run", "--quiet", "--out", str(tmp_path / "o")]
    for b in bad:
        args += ["--set", b]
    expected = cli_message(cli(*args))
    with pytest.raises(towline.InputError) as caught:
        towline.run(set=bad)
    assert str(caught.value) == expected
    # Nothing was written by either.
    assert not (tmp_path / "o").exists()


def test_a_scenario_file_error_names_the_file_as_the_command_line_does(cli, tmp_path):
    f = tmp_path / "bad.toml"
    f.write_text('name = "x"\n[cable]\nlength = -1.0\n')
    expected = cli_message(cli("run", str(f), "--out", str(tmp_path / "o")))
    with pytest.raises(towline.InputError) as caught:
        towline.run(f)
    assert str(caught.value) == expected and str(f) in expected and "cable.length" in expected


def test_scenario_edits_are_checked_and_read_back_with_defaults():
    s = towline.Scenario()
    assert s["cable.length"] == 6.0 and s.name == "suboff-straight-paper6"
    s["cable.segments"] = 30
    s.update({"simulation.integrator": "rk4", "simulation.duration": 1.5})
    assert s["cable.segments"] == 30 and s["simulation.integrator"] == "rk4"
    with pytest.raises(towline.InputError, match="cable.segments"):
        s["cable.segments"] = 0
    assert s["cable.segments"] == 30, "a refused change leaves the scenario as it was"
    with pytest.raises(KeyError):
        s["cable.no_such_key"]
    s.set("vehicle.tow_point", {"station": 0.5, "angle_deg": 20})
    assert s.overrides[-1] == "vehicle.tow_point={ station = 0.5, angle_deg = 20 }"
    copy = s.copy().set("cable.segments", 20)
    assert s["cable.segments"] == 30 and copy["cable.segments"] == 20


def test_a_saved_scenario_runs_as_the_edited_one(tmp_path, cli):
    s = towline.Scenario(set=SHORT).set("cable.segments", 24).set("vehicle.tow_point", "paper-4")
    path = s.save(tmp_path / "edited.toml")
    assert towline.Scenario.load(path).to_dict() == s.to_dict()
    in_memory = towline.run(s)
    assert in_memory.summary["segments"] == 24
    p = cli("run", "--quiet", str(path), "--out", str(tmp_path / "o"))
    assert p.returncode == 0, p.stderr
    import json

    written = json.loads((tmp_path / "o" / "summary.json").read_text())
    assert written["tow_tension"] == pytest.approx(in_memory.summary["tow_tension"], rel=1e-9)
    assert written["tow_point_body"] == pytest.approx(in_memory.summary["tow_point_body"])


def test_scenario_text_and_values_of_every_kind():
    s = towline.Scenario.from_toml(towline.Scenario().to_toml())
    s.update({"environment.current": [0.1, 0.0, 0.0], "simulation.vtk": False, "name": 'with "quotes"'})
    assert s["environment.current"] == [0.1, 0.0, 0.0] and s["simulation.vtk"] is False
    assert s.name == 'with "quotes"'
    with pytest.raises(TypeError):
        s.set("cable.length", object())
