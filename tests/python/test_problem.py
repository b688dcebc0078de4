"""Problems, edits and errors: as `--set`, with the command line's messages as ValueError."""
import pytest

import coopt
from conftest import without_timing


def test_problems_and_describe_are_the_command_lines(cli):
    names = coopt.problems()
    assert {"bat_perch", "mass_rail", "brachistochrone"} <= set(names)
    code, stdout, _ = cli("describe", "mass_rail")
    assert code == 0 and coopt.describe("mass_rail") == stdout


def test_edits_solve_what_set_solves(cli, tmp_path):
    p = coopt.problem("mass_rail").fix("mass", 1.5).duration(0.1, 10.0)
    assert p.settings == ["param.mass=1.5", "duration=0.1:10.0"]
    r = coopt.solve(p)
    code, _, err = cli("solve", "mass_rail", "--set", "param.mass=1.5", "--set", "duration=0.1:10.0", "--out", tmp_path)
    assert code == 0, err
    assert r.params["mass"] == 1.5
    assert without_timing(r.document) == without_timing((tmp_path / "solution.json").read_text())
    # Rest to rest over distance d with |F| <= F_max: t_f = 2 sqrt(d m / F_max), and the
    # reference is that at the lightest mass, the free optimum. The default 21 knots miss
    # the bang-bang switch by 0.2 %.
    m_lo = coopt.problem("mass_rail").param_bounds()["mass"][0]
    assert r.final_time == pytest.approx(r.document["reference"]["objective"] * (1.5 / m_lo) ** 0.5, rel=3e-3)
    assert "param.mass" in p.keys() and "mass [kg]  in [1.5, 1.5]" in p.describe()


@pytest.mark.parametrize("key,value", [("bounds.nonesuch", (0, 1)), ("param.mass", "heavy"),
                                       ("bounds.mass", (2.0, 1.0)), ("nonesuch", 3)])
def test_a_bad_edit_raises_the_command_lines_message(cli, key, value, tmp_path):
    p = coopt.problem("mass_rail")
    with pytest.raises(ValueError) as raised:
        p.set(key, value)
    assert p.settings == []  # unchanged
    text = coopt._options.setting_text(key, value)
    code, _, err = cli("solve", "mass_rail", "--set", f"{key}={text}", "--out", tmp_path)
    assert code == 2
    assert str(raised.value) in err


@pytest.mark.parametrize("options,named", [
    (dict(knots=1), "knots=1"), (dict(transcription="simpson"), "unknown transcription 'simpson'"),
    (dict(formulation="mixed"), "formulation='mixed'"), (dict(tol=-1.0), "tol=-1.0"),
    (dict(ipopt={"no_such_option": 3}), "no_such_option"), (dict(max_iter=2.5), "max_iter=2.5"),
    (dict(init="/nonexistent/solution.json"), "/nonexistent/solution.json"),
    (dict(settings={"final.nonesuch": 1.0}), "final.nonesuch")])
def test_bad_options_raise_value_error_naming_the_option(options, named):
    with pytest.raises(ValueError, match=None) as raised:
        coopt.solve("mass_rail", **options)
    assert named in str(raised.value)


def test_an_unknown_problem_is_a_value_error():
    with pytest.raises(ValueError, match="unknown problem 'nonesuch'"):
        coopt.solve("nonesuch")


def test_a_failed_solve_raises_solve_error_with_the_located_violations(cli, tmp_path):
    with pytest.raises(coopt.SolveError) as raised:
        coopt.solve("bat_perch", max_iter=3)
    e = raised.value
    assert e.status == "Maximum_Iterations_Exceeded" and "the solver failed" in str(e)
    assert e.violations and all(amount > 0 and what for amount, what in e.violations)
    assert e.result is not None and not e.result.good and e.result.iterations == 3
    # The same as the command line's failed.json, and save() keeps an earlier solution.json.
    code, _, _ = cli("solve", "bat_perch", "--max-iter", 3, "--out", tmp_path / "cli")
    assert code == 1
    assert without_timing(e.result.document) == without_timing((tmp_path / "cli" / "failed.json").read_text())
    coopt.solve("mass_rail").save(tmp_path / "mine")
    before = (tmp_path / "mine" / "solution.json").read_text()
    e.result.save(tmp_path / "mine")
    assert (tmp_path / "mine" / "failed.json").exists()
    assert (tmp_path / "mine" / "solution.json").read_text() == before
    # check=False returns it instead.
    r = coopt.solve("bat_perch", max_iter=3, check=False)
    assert r.status == "Maximum_Iterations_Exceeded"


def test_a_plugin_loads_and_solves(cli, example_plugin, tmp_path):
    coopt.load_plugin(example_plugin)
    coopt.load_plugin(example_plugin)  # a second time: nothing new, no error
    assert "pendulum_swing_up" in coopt.problems()
    r = coopt.solve("pendulum_swing_up")
    code, _, err = cli("solve", "--plugin", example_plugin, "pendulum_swing_up", "--out", tmp_path)
    assert code == 0, err
    assert r.good and without_timing(r.document) == without_timing((tmp_path / "solution.json").read_text())


def test_a_missing_plugin_is_a_value_error():
    with pytest.raises(ValueError, match="nonexistent.so"):
        coopt.load_plugin("/nonexistent.so")
