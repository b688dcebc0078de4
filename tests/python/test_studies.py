"""The studies against the command line's: the same table, column for column."""
import json

import numpy as np
import pytest

import coopt
from coopt._studies import table_array

# Columns that measure the machine, not the answer.
TIMING = {"wall_time"}


def assert_same_table(mine, theirs_text):
    theirs = table_array(theirs_text)
    assert mine.dtype.names == theirs.dtype.names and len(mine) == len(theirs)
    for name in mine.dtype.names:
        if name not in TIMING:
            assert np.array_equal(mine[name], theirs[name], equal_nan=mine[name].dtype.kind == "f"), name


def test_a_sweep_returns_the_command_lines_table(cli, tmp_path):
    s = coopt.sweep("mass_rail", "mass", 0.5, 2.0, 4, mode="lower")
    code, _, err = cli("sweep", "mass_rail", "--param", "mass", "--from", 0.5, "--to", 2.0, "--steps", 4, "--mode",
                       "lower", "--out", tmp_path)
    assert code == 0, err
    assert_same_table(s.table, (tmp_path / "sweep.csv").read_text())
    assert len(s.results) == 4 and all(r.good for r in s.results)
    # Minimum time at the mass's lower bound m: t_f = 2 sqrt(d m / F_max), so t_f / sqrt(m) is constant.
    ratio = s.table["objective"] / np.sqrt(s.table["value"])
    assert ratio == pytest.approx(np.full(4, ratio[0]), rel=1e-6)
    assert [r.params["mass"] for r in s.results] == pytest.approx(list(s.table["value"]), rel=1e-8)
    s.save(tmp_path / "mine")
    assert (tmp_path / "mine" / "sweep.csv").read_text() == s.csv
    assert (tmp_path / "mine" / "points" / "003" / "solution.json").exists()


def test_a_pareto_front_returns_the_command_lines_table(cli, tmp_path):
    f = coopt.pareto("mass_rail", "peak:force", 4)
    code, _, err = cli("pareto", "mass_rail", "--objectives", "t_f,peak:force", "--points", 4, "--out", tmp_path)
    assert code == 0, err
    assert_same_table(f.table, (tmp_path / "pareto.csv").read_text())
    assert f.table["on_front"].sum() == 4 and np.all(np.diff(f.table["f1"]) > 0)


def test_a_bad_study_is_a_value_error():
    with pytest.raises(ValueError, match="unknown measure 'peak:torque'"):
        coopt.pareto("mass_rail", "peak:torque", 4)
    with pytest.raises(ValueError, match="to = 2 is not below peak:force at the unconstrained optimum"):
        coopt.pareto("mass_rail", "peak:force", 3, to=2.0)
    with pytest.raises(ValueError, match="points=1: at least 2"):
        coopt.pareto("mass_rail", "peak:force", 1)
    with pytest.raises(ValueError, match="mode='sideways'"):
        coopt.sweep("mass_rail", "mass", 0.5, 2.0, 4, mode="sideways")
    with pytest.raises(ValueError, match="nonesuch"):
        coopt.sweep("mass_rail", "nonesuch", 0.5, 2.0, 4)


def test_a_multistart_finds_the_command_lines_optima(cli, tmp_path):
    m = coopt.multistart("mass_rail", 3, seed=7)
    code, _, err = cli("solve", "mass_rail", "--multistart", 3, "--seed", 7, "--jobs", 1, "--out", tmp_path)
    assert code == 0, err
    for i in range(3):
        outcome = json.loads((tmp_path / "starts" / f"{i:03d}" / "outcome.json").read_text())
        assert m.starts["seed"][i] == int(outcome["labels"]["seed"])
        assert m.starts["objective"][i] == outcome["objective"]
        assert m.starts["iterations"][i] == outcome["iterations"]
    assert m.best >= 0 and m.best_result.good and len(m.optima) >= 1
    # The closed form at the lightest mass, to the 21-knot mesh's 0.2 %.
    assert m.optima[0]["objective"] == pytest.approx(m.best_result.document["reference"]["objective"], rel=3e-3)
