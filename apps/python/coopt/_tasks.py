"""Problems of several tasks sharing a design, and of phases joined by links, as
`coopt solve NAME` solves them (docs/tasks-and-phases.md): one shared solve, each task's
share of it a coopt.Result."""
from . import _coopt
from ._options import solve_request
from ._result import Result, SolveError

# What a multi-task solve takes, as the command line's refusals (apps/coopt/tasks_command.cpp):
# the collocation options are per task, given as settings ("knots", "task.NAME.knots").
_TAKEN = ("settings", "tol", "max_iter", "hessian", "scaling", "print_level", "ipopt", "threads")
# coopt.solve of such a problem takes a saved solution.json to start from, and --refine's options, too.
_SOLVE_TAKEN = _TAKEN + ("init", "refine", "refine_max_iter", "refine_max_intervals")


class TasksResult:
    """One shared solve: ``combination`` ('weighted' or 'worst-case'), ``status``,
    ``converged``, ``verified`` (every task re-simulated within its tolerances, every link
    through the re-simulation, every later phase replayed through the links), ``objective`` (the combined one), ``params`` {name: SI value},
    ``iterations``, ``wall_time``; ``tasks`` {name: Result} in the problem's order (a phased
    problem's phases in time order), ``weights`` and ``resolved_at_design`` {name: ...};
    ``phased``; ``links`` [(name, residual, tolerance, passed)]; ``chain`` [(phase, deviation,
    tolerance, passed)], each phase after the first replayed from the earlier one's replay."""

    def __init__(self, native):
        self._native = native
        self.name = native.name
        self.combination = native.combination
        self.status = native.status
        self.message = native.message
        self.converged = native.converged
        self.verified = native.verified
        self.objective = native.objective
        self.iterations = native.iterations
        self.wall_time = native.wall_time
        self.params = dict(zip(native.param_names, native.params.tolist()))
        self.phased = native.phased
        rows = native.tasks
        # A task the solver never reached has no trajectory: None, as coopt.solve's check=False.
        self.tasks = {name: (Result(r.document, r) if r.has_iterate else None)
                      for (name, _, _), r in zip(rows, native.results)}
        self.weights = {name: w for name, w, _ in rows}
        self.resolved_at_design = {name: again for name, _, again in rows}
        self.links = [tuple(link) for link in native.links]
        self.chain = [tuple(replay) for replay in native.chain]

    @property
    def good(self):
        return self.converged and self.verified

    def price_of_sharing(self):
        """Each task solved alone (from its own guess, with this solve's settings and
        options): {task: {"shared": J_k here, "own": J_k alone, "own_params": {name: value},
        "own_good": converged and verified alone, "price": shared - own}}. Not for a phased
        problem (ValueError): its phases are one trajectory."""
        names = list(self.params)
        prices = {}
        for row in _coopt.price_of_sharing(self._native):
            prices[row["task"]] = {"shared": row["shared"], "own": row["own"],
                                   "own_params": dict(zip(names, row["own_params"].tolist())),
                                   "own_good": row["own_good"], "price": row["shared"] - row["own"]}
        return prices

    def __repr__(self):
        return (f"<coopt.TasksResult {self.name} {self.combination} {self.status}: objective {self.objective:.9g}, "
                f"{len(self.tasks)} {'phases' if self.phased else 'tasks'}, {self.iterations} iterations, "
                f"{'verified' if self.verified else 'not verified'}>")


def _failure(r):
    if not r.converged:
        return f"the shared solve failed ({r.status}): {r.message}"
    bad = [name for name, t in r.tasks.items() if t is None or not t.verified]
    bad += [f"link {name} (residual {residual:.3g} > {tolerance:.3g})" for name, residual, tolerance, ok in r.links
            if not ok]
    bad += [f"{phase} replayed through the links (deviation {deviation:.3g} > {tolerance:.3g})"
            for phase, deviation, tolerance, ok in r.chain if not ok]
    return "not verified: " + ", ".join(bad)


class TaskFront:
    """Task ``task``'s front against the others (`coopt pareto NAME --objectives A,B`,
    docs/tasks-and-phases.md): ``points``, a list of dicts in epsilon's order, each with
    ``epsilon`` (the bound on J_B; inf at the first point), ``constrained`` (J_B),
    ``others`` (the other tasks' weighted sum) and ``result`` (the point's TasksResult; at
    the last point the design is B's own best)."""

    def __init__(self, task, rows):
        self.task = task
        self.points = [{"epsilon": r.epsilon, "constrained": r.constrained, "others": r.others,
                        "result": TasksResult(r.result)} for r in rows]

    @property
    def good(self):
        return all(p["result"].good for p in self.points)

    def __repr__(self):
        return f"<coopt.TaskFront {self.task}: {len(self.points)} points, {'all' if self.good else 'not all'} verified>"


def _refuse_untaken(name, options, taken=_TAKEN):
    refused = sorted(set(options) - set(taken))
    if refused:
        raise ValueError(f"{name} is a problem of several tasks: not supported for it: {', '.join(refused)} "
                         f"(settings set the collocation options: 'knots', 'task.NAME.knots', ...)")
    if not isinstance(name, str):
        raise ValueError(f"name: expected the name of a problem of several tasks, not {name!r}")


def task_front(name, task, points=9, *, continuation=True, **options):
    """Task ``task``'s Pareto front against the other tasks of ``name`` by the
    epsilon-constraint (coopt/study/task_front.h): the first point leaves J_task free, the
    last is the task's own best design, and between them each point starts from the one
    before (continuation=False: from the guesses). Takes the options coopt.solve takes for such a problem.
    Returns a TaskFront; a point that fails or is not verified is in it as it ended
    (its result's ``good`` says so). Bad input (an unknown task, points < 2, a phased
    problem) raises ValueError."""
    _refuse_untaken(name, options)
    if not isinstance(points, int) or isinstance(points, bool) or points < 2:
        raise ValueError(f"points={points!r}: expected an integer of at least 2")
    request = solve_request(name, **options)
    return TaskFront(task, _coopt.task_front(request, task, points, bool(continuation)))


def solve_program(name, *, combination="weighted", check=True, **options):
    """coopt.solve of a problem of several tasks or phases (coopt.co_design_problems()), as
    `coopt solve NAME`:
    settings ({KEY: VALUE} as --set; ``task.NAME.KEY`` edits one task, ``KEY`` every task,
    the design's keys and ``ipopt.*`` only unprefixed), threads, init (a saved solution.json
    of the problem, or its folder), refine (and its limits) as --refine, and Ipopt's options as
    coopt.solve takes them (tol, max_iter, hessian, scaling, print_level, ipopt). Returns a
    TasksResult; with check=True a failed or unverified solve raises SolveError (its
    .result the TasksResult)."""
    if combination not in ("weighted", "worst-case"):
        raise ValueError(f"combination={combination!r}: expected weighted or worst-case")
    _refuse_untaken(name, options, _SOLVE_TAKEN)
    request = solve_request(name, **options)
    try:
        native = _coopt.solve_program(request, combination)
    except KeyboardInterrupt as e:  # .result: the interrupted solve, as coopt.solve's
        native = getattr(e, "result", None)
        e.result = TasksResult(native) if native is not None else None
        raise
    result = TasksResult(native)
    if check and not result.good:
        raise SolveError(f"coopt: {name} ({combination}): {_failure(result)}", result, result.status)
    return result
