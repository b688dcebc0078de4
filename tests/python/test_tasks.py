"""coopt.solve of problems of several tasks or phases against closed forms and `coopt solve`: hopper_jump's two phases (0.1 s),
bat_perch_robust's three tasks sharing the bat's masses (one weighted solve and its price of
sharing, about 16 s); cart_sprint_cruise's front of tasks against its closed forms (0.5 s)."""
import json
import math

import numpy as np
import pytest

import coopt
from conftest import without_timing

# hopper_jump/hopper_jump.h: body M, foot m_f, force per motor kilogram c, stroke d, crouch y_0.
M, M_FOOT, C, D, Y0, G = 0.5, 0.05, 200.0, 0.1, 0.2, 9.81


def apex(m):
    v_before = math.sqrt(2 * D * (C * m / M - G))
    v_after = M * v_before / (M + M_FOOT + m)
    return Y0 + D + v_after ** 2 / (2 * G)


@pytest.fixture(scope="module")
def hopper():
    return coopt.solve("hopper_jump")


def test_the_co_design_problems_are_listed_apart():
    tasks = coopt.co_design_problems()
    assert {"hopper_jump", "bat_perch_robust"} <= set(tasks)
    assert not set(tasks) & set(coopt.problems())  # coopt.solve takes every name of problems()
    with pytest.raises(ValueError, match="only tasks combine"):
        coopt.solve("mass_rail", combination="weighted")
    assert "lift_off" in coopt.describe("hopper_jump")


def test_the_hopper_jumps_to_its_closed_form(hopper):
    r = hopper
    assert r.good and r.phased and r.combination == "weighted" and r.status == "Solve_Succeeded"
    best = M + M_FOOT + 2 * G * M / C
    assert best == pytest.approx(0.59905, abs=1e-12)
    # The motor to 1e-5 relative (the apex is flat there), the apex to 1e-7 m.
    assert r.params["motor_mass"] == pytest.approx(best, rel=1e-5)
    assert -r.objective == pytest.approx(apex(best), abs=1e-7)
    assert list(r.tasks) == ["push", "flight"]
    flight = r.tasks["flight"]
    assert flight.state("y")[-1] == pytest.approx(apex(best), abs=1e-7) and abs(flight.state("v")[-1]) < 1e-7
    assert r.tasks["push"].state("y")[0] == pytest.approx(Y0) and flight.t[0] == 0.0
    assert r.objective == pytest.approx(sum(t.objective for t in r.tasks.values()), abs=1e-12)
    [(name, residual, tolerance, passed)] = r.links
    assert name == "lift_off" and passed and residual <= tolerance
    [(phase, deviation, tolerance, passed)] = r.chain  # the flight replayed from the push's replay
    assert phase == "flight" and passed and deviation < 1e-12
    with pytest.raises(ValueError, match="phased"):
        r.price_of_sharing()


def test_each_phase_is_the_command_lines_solution_json(hopper, cli, tmp_path):
    code, stdout, _ = cli("solve", "hopper_jump", "--out", tmp_path)
    assert code == 0, stdout
    for phase, result in hopper.tasks.items():
        with open(tmp_path / phase / "solution.json", encoding="utf-8") as f:
            saved = json.load(f)
        assert without_timing(result.document) == without_timing(saved)
        assert np.array_equal(result.x, np.array(saved["x"])) and result.final_time == saved["final_time"]


def test_settings_are_the_command_lines_set(cli, tmp_path):
    settings = {"task.flight.knots": 21, "ipopt.tol": 1e-10}
    r = coopt.solve("hopper_jump", settings=settings, threads=1)
    code, _, err = cli("solve", "hopper_jump", "--set", "task.flight.knots=21", "--set", "ipopt.tol=1e-10",
                       "--threads", 1, "--out", tmp_path)
    assert code == 0, err
    assert r.tasks["flight"].collocation["knots"] == 21 and r.tasks["push"].collocation["knots"] == 11
    with open(tmp_path / "flight" / "solution.json", encoding="utf-8") as f:
        assert without_timing(r.tasks["flight"].document) == without_timing(json.load(f))


def test_bad_input_raises_value_error_naming_it():
    with pytest.raises(ValueError, match="landing"):
        coopt.solve("hopper_jump", settings={"task.landing.knots": 21})
    with pytest.raises(ValueError, match="task.push.bounds.motor_mass"):  # the design is shared
        coopt.solve("hopper_jump", settings={"task.push.bounds.motor_mass": (0.1, 1.0)})
    with pytest.raises(ValueError, match="worst case"):  # phases add up
        coopt.solve("hopper_jump", combination="worst-case")
    with pytest.raises(ValueError, match="combination"):
        coopt.solve("hopper_jump", combination="sum")
    with pytest.raises(ValueError, match="knots"):  # per task, as settings
        coopt.solve("hopper_jump", knots=21)


def test_a_failed_solve_raises_solve_error_with_its_result():
    with pytest.raises(coopt.SolveError) as raised:
        coopt.solve("hopper_jump", max_iter=3)
    r = raised.value.result
    assert r.status == "Maximum_Iterations_Exceeded" and r.iterations == 3 and not r.good
    assert coopt.solve("hopper_jump", max_iter=3, check=False).iterations == 3


def test_the_robust_bat_keeps_the_thesis_masses_and_prices_them():
    # The slow one (about 16 s): the weighted solve, then each task alone.
    r = coopt.solve("bat_perch_robust")
    assert r.good and not r.phased and r.links == [] and list(r.tasks) == ["thesis", "steep", "backspin"]
    assert r.tasks["thesis"].final_time == pytest.approx(0.2657959, abs=1e-6)
    assert r.params == pytest.approx({"alpha_fl": 0.010, "alpha_t": 0.010, "alpha_m": 0.030}, abs=1e-6)
    assert r.objective == pytest.approx(sum(r.weights[k] * t.objective for k, t in r.tasks.items()), rel=1e-9)
    prices = r.price_of_sharing()
    assert list(prices) == list(r.tasks) and all(p["own_good"] for p in prices.values())
    for name, p in prices.items():
        assert p["shared"] == r.tasks[name].objective
        assert p["price"] > -1e-6  # no task gains by sharing, up to Ipopt's tolerance
    # backspin's own wings are heavier (docs/tasks-and-phases.md: alpha_fl 10.76 g), and it pays.
    assert prices["backspin"]["own_params"]["alpha_fl"] > 0.0105 and prices["backspin"]["price"] > 1e-4


# cart_sprint_cruise/cart_sprint_cruise_plant.h: cart m_0, force per motor kilogram c, distance
# d, the cruise's duration T; 21 knots. The closed forms of cart_sprint_cruise.h: the sprint's
# bang-bang time t(s) (times the first-order hold's ramp on N = 20 intervals, as
# tests/study/task_front_test.cpp), the cruise's effort E(s) and the motor s(eps) where E = eps.
M0, C_FORCE, DISTANCE, T_CRUISE, INTERVALS = 1.0, 10.0, 1.0, 4.0, 20


def sprint_time(s):
    return 2 * math.sqrt(DISTANCE * (M0 + s) / (C_FORCE * s)) / math.sqrt(1 - 4 / (3 * INTERVALS ** 2))


def cruise_effort(s):
    return 12 * DISTANCE ** 2 * (M0 + s) ** 2 / T_CRUISE ** 3


def motor_for_effort(eps):
    return math.sqrt(eps * T_CRUISE ** 3 / 12) / DISTANCE - M0


def test_a_front_of_tasks_follows_the_closed_form():
    front = coopt.task_front("cart_sprint_cruise", "cruise", 5)
    assert front.task == "cruise" and front.good and len(front.points) == 5
    first, last = front.points[0], front.points[-1]
    assert math.isinf(first["epsilon"])
    assert first["result"].params["motor_mass"] == pytest.approx(2.0, abs=1e-6)  # the sprint's best: the upper bound
    assert last["result"].params["motor_mass"] == pytest.approx(0.1, abs=1e-6)   # the cruise's: the lower
    for i, p in enumerate(front.points):
        s = p["result"].params["motor_mass"]
        assert p["constrained"] == pytest.approx(cruise_effort(s), abs=1e-6), i
        assert p["others"] == pytest.approx(sprint_time(s), abs=1e-6), i
        assert p["others"] == pytest.approx(p["result"].tasks["sprint"].objective, abs=1e-12), i
        if 0 < i < len(front.points) - 1:  # the bound is active at its closed form
            assert s == pytest.approx(motor_for_effort(p["epsilon"]), abs=1e-6), i
    others = [p["others"] for p in front.points]
    assert others == sorted(others), "the sprint slows as the cruise's effort is bounded"
    # From the guesses every point lands on the same motor, in more iterations between the ends.
    cold = coopt.task_front("cart_sprint_cruise", "cruise", 5, continuation=False)
    for p, q in zip(front.points, cold.points):
        assert q["result"].params["motor_mass"] == pytest.approx(p["result"].params["motor_mass"], abs=1e-6)
    inner = slice(1, -1)
    assert (sum(p["result"].iterations for p in front.points[inner])
            < sum(q["result"].iterations for q in cold.points[inner]))


def test_a_front_of_tasks_refuses_bad_input_naming_it():
    with pytest.raises(ValueError, match="no task 'nosuch'"):
        coopt.task_front("cart_sprint_cruise", "nosuch", 3)
    with pytest.raises(ValueError, match="points=1"):
        coopt.task_front("cart_sprint_cruise", "cruise", 1)
    with pytest.raises(ValueError, match="needs tasks, not phases"):
        coopt.task_front("hopper_jump", "flight", 3)
    with pytest.raises(ValueError, match="not supported for it: knots"):
        coopt.task_front("cart_sprint_cruise", "cruise", 3, knots=11)


def test_init_from_a_saved_solution_starts_at_its_optimum(cli, tmp_path):
    # The command line's solution.json of the phases: every phase's trajectory and
    # multipliers and the link's start the program at its optimum (0 iterations, as
    # `coopt solve hopper_jump --init`), on the same design and jump.
    code, _, err = cli("solve", "hopper_jump", "--out", tmp_path)
    assert code == 0, err
    r = coopt.solve("hopper_jump", init=tmp_path / "solution.json")
    assert r.good and r.iterations <= 1
    assert r.params["motor_mass"] == pytest.approx(0.59905, abs=1e-5)
    assert r.tasks["flight"].state("y")[-1] == pytest.approx(0.743569874, abs=1e-9)
    assert coopt.solve("hopper_jump", refine=1e-6).good  # each phase's own mesh, exact already
    with pytest.raises(ValueError, match="not supported for it yet: --init with --refine"):
        coopt.solve("hopper_jump", init=tmp_path / "solution.json", refine=1e-6)
    with pytest.raises(ValueError, match="not of 'hopper_jump'|is not a solution of 'hopper_jump'"):
        coopt.solve("hopper_jump", init=tmp_path / "push" / "solution.json")
