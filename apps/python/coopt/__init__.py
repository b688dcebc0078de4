"""coopt from Python: design and trajectory co-optimisation by direct collocation.

    import coopt
    r = coopt.solve("bat_perch")             # the thesis' perch: 81 knots, Ipopt, verified
    print(r.final_time, r.params)            # SI: seconds, kilograms
    p = coopt.problem("bat_perch").fix("alpha_m", 0.020)
    r20 = coopt.solve(p, init=r)             # warm-started from r
    s = coopt.sweep("bat_perch", "alpha_m", 0.030, 0.010, 9)   # s.table, s.results

Every function here is the command line's, with the same words: ``coopt.solve(name,
knots=41, settings={"bounds.alpha_m": (0.01, 0.05)}, ipopt={"max_iter": 500})`` solves what
``coopt solve NAME --knots 41 --set bounds.alpha_m=0.01:0.05 --ipopt max_iter=500`` solves,
to the same bits. Values are SI. Bad input raises ValueError with the command line's
message; a failed or unverified solve raises SolveError carrying its result; Ctrl-C stops
a solve at the solver's next iteration and raises KeyboardInterrupt (its .result is the
last iterate), nothing written.
Solves release the GIL but run one at a time (Ipopt's MUMPS is not thread-safe).
"""
try:
    import numpy  # noqa: F401  the results' arrays
    from . import _coopt
except ImportError as e:  # say which Python this is and what it needs, not only what is missing
    import sys
    raise ImportError(f"coopt needs numpy and its compiled core built for this Python ({sys.executable}, "
                      f"{sys.version.split()[0]}); the build uses Debian's /usr/bin/python3 with python3-numpy: "
                      f"{e}") from e
from ._options import solve_request
from ._problem import Problem
from ._result import Result, SolveError, load
from ._studies import MultistartResult, StudyResult
from ._tasks import TaskFront, TasksResult, solve_program, task_front

__all__ = ["problems", "describe", "load_plugin", "problem", "Problem", "solve", "Result", "SolveError", "load",
           "sweep", "pareto", "multistart", "StudyResult", "MultistartResult",
           "co_design_problems", "TasksResult", "task_front", "TaskFront"]


def problems():
    """{name: one-line summary} of every problem coopt.solve solves: the built-in ones and the
    plugins loaded. The problems of several tasks are coopt.co_design_problems()'."""
    return dict(_coopt.problems())


def co_design_problems():
    """{name: one-line summary} of the problems of several tasks sharing a design, or of
    phases joined by links (`coopt list` shows both kinds): coopt.solve solves them too."""
    return dict(_coopt.co_design_problems())


def load_plugin(path):
    """Loads a plugin's problems (a shared library built with COOPT_PLUGIN, as --plugin)."""
    _coopt.load_plugin(str(path))


def problem(name):
    """An editable copy of a problem (see Problem)."""
    return Problem(name)


def describe(name_or_problem):
    """What `coopt describe NAME` prints: variables, bounds, conditions, defaults, keys."""
    if isinstance(name_or_problem, str) and name_or_problem in co_design_problems():
        return _coopt.describe_tasks(name_or_problem)  # the tasks, the shared design and the links
    p = name_or_problem if isinstance(name_or_problem, Problem) else Problem(name_or_problem)
    return p.describe()


def _checked(native, check):
    result = Result(native.document, native) if native.has_iterate else None
    if check and native.exit_code != 0:
        raise SolveError(f"coopt: {native.failure()}", result, native.status, native.violations)
    return result


def solve(problem, *, check=True, **options):
    """Solves a problem (a name or a Problem) and verifies it by re-simulation.

    Options (each as the command line's flag of the same name): knots, transcription
    ('trapezoid', 'hermite-simpson', 'lgl3', 'lgl4', 'lgl5'), formulation ('shared',
    'augmented'), time_steps ('equal', 'free'), quadrature, mesh (the knots' places as
    fractions of t_f, 0 to 1, or a mesh file, as --mesh), refine (a tolerance on every
    interval's error estimate, as --refine; refine_max_iter, refine_max_intervals its
    limits), bound_midpoints, settings
    ({KEY: VALUE} as --set), config (a JSON settings file), init (a Result, or a
    solution.json or its folder, to start from), tol, max_iter, hessian, scaling,
    print_level, ipopt ({NAME: VALUE}, any Ipopt option), check_derivatives, threads
    (evaluation threads, 0 or None: the hardware's; the results are the same for any).

    Returns a Result. With check=True (the default) a solve that fails, or converges to a
    point the verification refuses, raises SolveError (its .result is that point); with
    check=False it is returned (None if the solver never iterated).

    A problem of several tasks or phases (coopt.co_design_problems()) is solved as one
    program and returns a TasksResult: it takes settings (``task.NAME.KEY`` edits one task,
    ``KEY`` every task), threads, Ipopt's options, and combination ('weighted' or
    'worst-case', tasks only).
    """
    if isinstance(problem, str) and problem in co_design_problems():
        return solve_program(problem, check=check, **options)
    if "combination" in options:
        raise ValueError(f"combination: {_name(problem)} is a single problem; only tasks combine")
    request = solve_request(problem, **options)
    try:
        native = _coopt.solve(request)
    except KeyboardInterrupt as e:  # .result: the interrupted solve's last iterate, if any
        native = getattr(e, "result", None)
        e.result = Result(native.document, native) if native is not None and native.has_iterate else None
        raise
    return _checked(native, check)


def _name(problem):
    return problem.name if isinstance(problem, Problem) else problem


def sweep(problem, param, start, stop, steps, *, mode="fix", **options):
    """`coopt sweep`: the design parameter `param` at `steps` values from `start` to `stop`
    (SI), each point solved from the last verified one. mode 'fix' holds it there, 'upper'
    or 'lower' moves that bound. Returns a StudyResult (table as sweep.csv)."""
    if mode not in ("fix", "upper", "lower"):
        raise ValueError(f"mode={mode!r}: expected fix, upper or lower")
    outcome = _coopt.sweep(solve_request(problem, **options), param, float(start), float(stop), int(steps), mode)
    return StudyResult("sweep", outcome)


def pareto(problem, measure, points, *, to=None, **options):
    """`coopt pareto --objectives F1,measure`: the problem's objective against `measure` (a
    parameter, peak:<input> or a named constraint) by epsilon constraints, from the
    unconstrained optimum down to `to` (default as the command line's). Returns a
    StudyResult (table as pareto.csv); raises SolveError if the unconstrained optimum fails."""
    outcome = _coopt.pareto(solve_request(problem, **options), measure, int(points),
                            None if to is None else float(to))
    if outcome.failure:
        anchor = outcome.results[0]
        raise SolveError(f"coopt: {outcome.failure}", _checked(anchor, False), anchor.status, anchor.violations)
    return StudyResult("pareto", outcome)


def multistart(problem, starts, *, seed=1, max_iter=None, **options):
    """`coopt solve --multistart N --seed S`: the solve from N random guesses, here one
    after the other; each start has max_iter 500 unless given. Returns a MultistartResult."""
    if max_iter is None:
        max_iter = _coopt.multistart_max_iter
    request = solve_request(problem, max_iter=max_iter, **options)
    rows, optima, best, natives = _coopt.multistart(request, int(starts), int(seed))
    names = problem.param_names if isinstance(problem, Problem) else Problem(problem).param_names
    return MultistartResult(rows, optima, best, natives, names)
