"""Keyword arguments and Python values as the command line's words.

Every option of coopt.solve and the studies becomes a field of one request, exactly as
`coopt solve NAME --knots 41 --set KEY=VALUE --ipopt NAME=VALUE ...` fills it, so that the
same words solve the same problem the same way from either front end.
"""
import math
import numbers
import os

from . import _coopt


def number_text(value):
    """A float as text that reads back to the same double ('inf' and '-inf' by name)."""
    value = float(value)
    if math.isinf(value):
        return "inf" if value > 0 else "-inf"
    return repr(value)


def setting_text(key, value):
    """The VALUE of --set KEY=VALUE for a Python value: a number, a (lo, hi) pair, a bool
    (yes/no) or text as the command line takes it ('0.01:0.05', 'free')."""
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        return number_text(value)
    if isinstance(value, str):
        return value
    if isinstance(value, (tuple, list)) and len(value) == 2:
        return number_text(value[0]) + ":" + number_text(value[1])
    raise ValueError(f"{key}: expected a number, a (lo, hi) pair or text, not {value!r}")


def _choice(name, value, allowed):
    if value is not None and value not in allowed:
        raise ValueError(f"{name}={value!r}: expected one of {', '.join(allowed)}")


def solve_request(problem, *, knots=None, transcription=None, formulation=None, time_steps=None,
                  quadrature=None, mesh=None, refine=None, refine_max_iter=None, refine_max_intervals=None,
                  bound_midpoints=False, settings=None, config=None, init=None,
                  tol=None, max_iter=None, hessian=None, scaling=None, print_level=None, ipopt=None,
                  check_derivatives=False, threads=None):
    """The request of one solve (see coopt.solve for the arguments)."""
    from ._problem import Problem  # noqa: import here: Problem uses this module's helpers
    request = _coopt.SolveRequest()
    if isinstance(problem, Problem):
        request.problem = problem.name
        given = list(problem.settings)
    elif isinstance(problem, str):
        request.problem = problem
        given = []
    else:
        raise ValueError(f"problem: expected a name or a coopt.Problem, not {problem!r}")
    for key, value in dict(settings or {}).items():
        given.append(f"{key}={setting_text(key, value)}")
    request.set = given
    if knots is not None:
        if isinstance(knots, bool) or not isinstance(knots, numbers.Integral) or not 2 <= knots <= 100000:
            raise ValueError(f"knots={knots!r}: expected a whole number from 2 to 100000 (intervals + 1)")
        request.knots = int(knots)
    _choice("formulation", formulation, ("shared", "augmented"))
    _choice("time_steps", time_steps, ("equal", "free"))
    _choice("quadrature", quadrature, ("trapezoid", "collocation"))
    _choice("hessian", hessian, ("auto", "exact", "limited-memory"))
    request.transcription = transcription or ""
    request.formulation = formulation or ""
    request.time_steps = time_steps or ""
    request.quadrature = quadrature or ""
    if isinstance(mesh, (str, os.PathLike)):
        request.mesh_file = os.fspath(mesh)
    elif mesh is not None:
        try:
            request.mesh = [float(v) for v in mesh]
        except (TypeError, ValueError):
            raise ValueError(f"mesh: expected the knots' fractions of t_f (numbers from 0 to 1) or a mesh file, "
                             f"not {mesh!r}") from None
    if refine is not None:
        if isinstance(refine, bool) or not isinstance(refine, numbers.Real) or not (0 < refine < math.inf):
            raise ValueError(f"refine={refine!r}: the tolerance must be a positive number")
        request.refine = float(refine)
    for name, value in (("refine_max_iter", refine_max_iter), ("refine_max_intervals", refine_max_intervals)):
        if value is not None:
            if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value < 1:
                raise ValueError(f"{name}={value!r}: expected a whole number, 1 or more")
    if refine_max_iter is not None:
        request.refine_max_passes = int(refine_max_iter)
    if refine_max_intervals is not None:
        request.refine_max_intervals = int(refine_max_intervals)
    request.bound_midpoints = bool(bound_midpoints)
    request.check_derivatives = bool(check_derivatives)
    if threads is not None:
        if isinstance(threads, bool) or not isinstance(threads, numbers.Integral) or threads < 0:
            raise ValueError(f"threads={threads!r}: expected a whole number, 0 (the hardware's) or more")
        request.threads = int(threads)
    if config is not None:
        request.config = os.fspath(config)
    options = request.ipopt
    if tol is not None:
        if not (isinstance(tol, numbers.Real) and tol > 0):
            raise ValueError(f"tol={tol!r}: expected a positive number")
        options.tolerance = float(tol)
    if max_iter is not None:
        if isinstance(max_iter, bool) or not isinstance(max_iter, numbers.Integral) or max_iter < 0:
            raise ValueError(f"max_iter={max_iter!r}: expected a whole number, 0 or more")
        options.max_iterations = int(max_iter)
    if hessian is not None:
        options.hessian_approximation = hessian
    if scaling is not None:
        options.scaling = str(scaling)
    if print_level is not None:
        if isinstance(print_level, bool) or not isinstance(print_level, numbers.Integral) or not 0 <= print_level <= 12:
            raise ValueError(f"print_level={print_level!r}: expected a whole number from 0 to 12")
        options.print_level = int(print_level)
    request.ipopt = options
    request.raw = [f"{name}={setting_text('ipopt.' + name, value)}" for name, value in dict(ipopt or {}).items()]
    _warm_start(request, init)
    return request


def _warm_start(request, init):
    from ._result import Result
    if init is None:
        return
    if isinstance(init, Result):
        if not init.document_text:
            raise ValueError("init: that result has no trajectory to start from (the solver stopped before iterating)")
        request.init_document = init.document_text
        return
    if isinstance(init, (str, os.PathLike)):
        path = os.fspath(init)
        request.init = os.path.join(path, "solution.json") if os.path.isdir(path) else path
        return
    raise ValueError(f"init: expected a coopt.Result, a solution.json or its folder, not {init!r}")
