"""coopt.solve against `coopt solve`: the same options give the same numbers, to the bit."""
import json
import os

import numpy as np
import pytest

import coopt
from conftest import without_timing


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


@pytest.fixture(scope="module")
def bat(tmp_path_factory, cli):
    """The bat perch solved by both front ends with the defaults."""
    out = tmp_path_factory.mktemp("bat_cli")
    code, stdout, _ = cli("solve", "bat_perch", "--out", out)
    assert code == 0, stdout
    return coopt.solve("bat_perch"), out


def test_the_bat_perch_reaches_the_thesis_optimum(bat):
    r, _ = bat
    assert r.good and r.status == "Solve_Succeeded"
    # Thesis §4.3: 266 ms with masses (10, 10, 30) g; coopt's figure is 265.795 ms in 40 iterations.
    assert r.final_time == pytest.approx(0.2657953, abs=1e-6)
    assert r.iterations == 40
    assert r.params == pytest.approx({"alpha_fl": 0.010, "alpha_t": 0.010, "alpha_m": 0.030}, abs=1e-7)
    assert r.x.shape == (len(r.t), len(r.state_names)) and r.u.shape == (len(r.t), len(r.input_names))
    assert r.verification["passed"] and r.verification["headline_error"] < 1e-4
    assert len(r.residual_error) == r.collocation["knots"] - 1
    assert "t_f" in r.summary()


def test_the_result_equals_the_command_lines_solution_json(bat, tmp_path):
    r, out = bat
    saved = json.loads(read(out / "solution.json"))
    assert r.document["timing"]["wall_time"] > 0
    assert without_timing(r.document) == without_timing(saved)
    # The numbers themselves, compared as doubles: equal, not close.
    assert np.array_equal(r.t, np.array(saved["t"])) and np.array_equal(r.x, np.array(saved["x"]))
    assert np.array_equal(r.u, np.array(saved["u"]))
    assert r.objective == saved["objective"] and list(r.params.values()) == saved["params"]
    # save() writes the command line's files: byte for byte but the wall time.
    r.save(tmp_path)
    strip = lambda text: [line for line in text.splitlines() if '"wall_time"' not in line]
    assert strip(read(tmp_path / "solution.json")) == strip(read(out / "solution.json"))
    assert read(tmp_path / "trajectory.csv") == read(out / "trajectory.csv")
    assert json.loads(read(tmp_path / "outcome.json"))["exit_code"] == 0


def test_options_mean_what_the_flags_mean(cli, tmp_path):
    options = dict(knots=21, transcription="lgl4", formulation="augmented", settings={"bounds.drop": (0.2, 1.5)}, tol=1e-9,
                   ipopt={"mu_strategy": "adaptive"})
    r = coopt.solve("brachistochrone", **options)
    code, _, err = cli("solve", "brachistochrone", "--knots", 21, "--transcription", "lgl4", "--formulation", "augmented",
                       "--set", "bounds.drop=0.2:1.5", "--tol", 1e-9, "--ipopt", "mu_strategy=adaptive", "--out", tmp_path)
    assert code == 0, err
    assert without_timing(r.document) == without_timing(read(tmp_path / "solution.json"))
    assert r.collocation["transcription"] == "lgl4" and r.collocation["formulation"] == "augmented"


def test_threads_change_nothing_but_the_time(cli, tmp_path):
    one = coopt.solve("bat_perch", threads=1)
    two = coopt.solve("bat_perch", threads=2)
    assert without_timing(one.document) == without_timing(two.document)
    code, _, err = cli("solve", "bat_perch", "--threads", 3, "--out", tmp_path)
    assert code == 0, err
    assert without_timing(one.document) == without_timing(read(tmp_path / "solution.json"))
    for bad in (-1, 1.5, True):
        with pytest.raises(ValueError, match="threads="):
            coopt.solve("bat_perch", threads=bad)


def test_a_warm_start_from_a_result_is_the_command_lines_init(cli, tmp_path):
    first = coopt.solve("brachistochrone", knots=11)
    first.save(tmp_path / "first")
    from_memory = coopt.solve("brachistochrone", knots=41, init=first)
    from_file = coopt.solve("brachistochrone", knots=41, init=tmp_path / "first")
    code, _, err = cli("solve", "brachistochrone", "--knots", 41, "--init", tmp_path / "first" / "solution.json",
                       "--out", tmp_path / "second")
    assert code == 0, err
    expected = without_timing(read(tmp_path / "second" / "solution.json"))
    assert without_timing(from_memory.document) == expected and without_timing(from_file.document) == expected
    # 11 knots' multipliers do not index the 41-knot NLP: they are carried to its mesh.
    # They belong to another mesh's optimum, which misses this mesh's defects: a moved start.
    assert from_memory.start == {"warm": True, "near_optimum": True, "with_multipliers": True,
                                 "multipliers_mapped": True, "moved": True, "multipliers_unused": False,
                                 "fell_back": False}
    assert first.start == {"warm": False, "near_optimum": False, "with_multipliers": False,
                           "multipliers_mapped": False, "moved": False, "multipliers_unused": False,
                           "fell_back": False}


def test_load_reads_back_the_same_bits(tmp_path):
    r = coopt.solve("mass_rail")
    r.save(tmp_path)
    back = coopt.load(tmp_path)
    assert back.good and back.problem == "mass_rail"
    for name in ("t", "x", "u", "residual_error"):
        assert np.array_equal(getattr(back, name), getattr(r, name)), name
    assert back.params == r.params and back.objective == r.objective and back.stats == r.stats
    copy = back.save(tmp_path / "copy")
    assert read(os.path.join(copy, "solution.json")) == read(tmp_path / "solution.json")


def test_plot_makes_the_command_lines_figures(tmp_path):
    r = coopt.solve("mass_rail")
    r.plot(tmp_path)
    assert (tmp_path / "report.html").exists()
    assert any(name.endswith(".png") for name in os.listdir(tmp_path))


def test_a_mesh_is_the_command_lines_mesh_file(cli, tmp_path):
    mesh = [0.0, 0.2, 0.45, 0.5, 0.55, 0.8, 1.0]
    r = coopt.solve("mass_rail", mesh=mesh)
    (tmp_path / "mesh.txt").write_text("\n".join(repr(v) for v in mesh) + "\n")
    code, _, err = cli("solve", "mass_rail", "--mesh", tmp_path / "mesh.txt", "--out", tmp_path / "cli")
    assert code == 0, err
    assert without_timing(r.document) == without_timing(read(tmp_path / "cli" / "solution.json"))
    assert r.collocation["mesh"] == mesh and r.collocation["knots"] == 7
    assert coopt.solve("mass_rail", mesh=tmp_path / "mesh.txt").objective == r.objective
    with pytest.raises(ValueError, match="a mesh ends at 1"):
        coopt.solve("mass_rail", mesh=[0.0, 0.5])


def test_refine_is_the_command_lines_refine(cli, tmp_path):
    r = coopt.solve("brachistochrone", knots=6, refine=1e-9)
    code, _, err = cli("solve", "brachistochrone", "--knots", 6, "--refine", 1e-9, "--out", tmp_path)
    assert code == 0, err
    assert without_timing(r.document) == without_timing(read(tmp_path / "solution.json"))
    assert [p["intervals"] for p in r.refinement] == [5, 20, 80, 160]
    assert r.refinement[-1]["worst_estimate"] <= 1e-9 and max(r.residual_error) <= 1e-9
    with pytest.raises(coopt.SolveError, match="the refinement stopped at its limit"):
        coopt.solve("brachistochrone", refine=1e-15, refine_max_iter=2)
    with pytest.raises(ValueError, match="refine=0"):
        coopt.solve("brachistochrone", refine=0)
