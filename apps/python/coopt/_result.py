"""One solve's result, read from the very text of its solution.json.

A result in memory and the same result saved and read back by coopt.load hold the same
numbers to the last bit: both are parsed from the document the C++ writer produces
(coopt/io/solution_files.h), whose numbers read back exactly.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

from ._locations import PLOT_DIR


class SolveError(RuntimeError):
    """A solve that failed, or converged to a point the re-simulation or the bound checks
    refuse. ``result`` is the last point's Result (None if the solver never iterated),
    ``status`` Ipopt's status, ``violations`` the largest [(amount, what)] at that point."""

    def __init__(self, message, result=None, status="", violations=()):
        super().__init__(message)
        self.result = result
        self.status = status
        self.violations = list(violations)


def _rows(values, columns):
    a = np.array(values, dtype=float)
    return a.reshape(len(values), columns)


class Result:
    """A solve, in SI units: ``t`` (K,), ``x`` (K, states), ``u`` (K, inputs) as numpy
    arrays with ``state_names`` and ``input_names``; ``params`` {name: value};
    ``objective``, ``final_time``, ``status``; ``sensitivities``, ``constraints``,
    ``verification``, ``residual_error`` (per interval), ``stats`` (the solver's counts and
    wall time); ``document``, the whole solution.json as a dict."""

    def __init__(self, document_text, native=None, source=None):
        self._native = native
        self.document_text = document_text
        self.source = source
        d = json.loads(document_text) if document_text else {}
        self.document = d
        self.problem = d.get("problem", "")
        self.status = d.get("status", native.status if native is not None else "")
        self.objective = d.get("objective", float("nan"))
        self.final_time = d.get("final_time", float("nan"))
        self.state_names = list(d.get("state_names", []))
        self.input_names = list(d.get("input_names", []))
        self.param_names = list(d.get("param_names", []))
        self.params = dict(zip(self.param_names, d.get("params", [])))
        self.t = np.array(d.get("t", []), dtype=float)
        self.x = _rows(d.get("x", []), len(self.state_names))
        self.u = _rows(d.get("u", []), len(self.input_names))
        self.sensitivities = d.get("sensitivities", [])
        self.constraints = d.get("constraints", [])
        self.cost_terms = d.get("cost_terms", [])
        self.verification = d.get("verification", {})
        residual = d.get("residual_error", {})
        self.residual_error = np.array(residual.get("per_interval", []), dtype=float)
        self.stats = dict(d.get("solver", {}), **d.get("timing", {}))
        self.collocation = d.get("collocation", {})
        self.failure = d.get("failure")
        self.refinement = d.get("refinement", [])
        self.start = d.get("start", {})

    @property
    def iterations(self):
        return self.stats.get("iterations", 0)

    @property
    def converged(self):
        return self.status in ("Solve_Succeeded", "Solved_To_Acceptable_Level")

    @property
    def verified(self):
        return bool(self.verification.get("passed", False))

    @property
    def good(self):
        """Converged and verified: a result to keep."""
        return self.converged and self.verified

    def state(self, name):
        """The column of x of one state, by name."""
        return self.x[:, self.state_names.index(name)]

    def input(self, name):
        return self.u[:, self.input_names.index(name)]

    def summary(self):
        """The lines `coopt solve` prints."""
        if self._native is not None:
            return self._native.summary()
        return f"{self.problem}: {self.status}, objective {self.objective!r}, final time {self.final_time!r} s\n"

    def save(self, directory):
        """The files `coopt solve --out DIR` writes: solution.json and trajectory.csv for a
        good result, else failed.json (an earlier solution.json is kept); outcome.json
        either way. Each file is replaced whole, never half-written."""
        directory = os.fspath(directory)
        if self._native is not None:
            self._native.save(directory)
            return directory
        if self.source is None:
            raise ValueError("this result has no files to save")
        os.makedirs(directory, exist_ok=True)
        here = os.path.dirname(self.source)
        for name in ("solution.json", "trajectory.csv", "outcome.json"):
            if os.path.exists(os.path.join(here, name)) and os.path.abspath(here) != os.path.abspath(directory):
                _copy_atomically(os.path.join(here, name), os.path.join(directory, name))
        return directory

    def plot(self, directory):
        """save(directory), then the figures, the animation and report.html, as
        `coopt solve --plot` (apps/plot/coopt_plot.py, run with this Python; it needs
        matplotlib)."""
        if not self.good:
            raise ValueError(f"only a converged and verified result is plotted; this one is {self.status}")
        self.save(directory)
        script = os.path.join(PLOT_DIR, "coopt_plot.py")
        done = subprocess.run([sys.executable, script, os.fspath(directory)], capture_output=True, text=True)
        if done.returncode != 0:
            raise RuntimeError(f"the figures could not be made ({script}):\n{done.stderr}")
        return directory

    def __repr__(self):
        return (f"<coopt.Result {self.problem} {self.status}: objective {self.objective:.9g}, "
                f"t_f {self.final_time:.9g} s, {self.iterations} iterations, "
                f"{'verified' if self.verified else 'not verified'}>")


def _copy_atomically(source, target):
    handle, temporary = tempfile.mkstemp(dir=os.path.dirname(target), prefix=".tmp-")
    os.close(handle)
    try:
        shutil.copyfile(source, temporary)
        os.replace(temporary, target)
    except BaseException:
        os.unlink(temporary)
        raise


def load(path):
    """A saved result: DIR (its solution.json) or the path of a solution.json or failed.json."""
    path = os.fspath(path)
    if os.path.isdir(path):
        path = os.path.join(path, "solution.json")
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise ValueError(f"cannot read {path}: {e.strerror}") from None
    try:
        json.loads(text)
    except json.JSONDecodeError as e:
        raise ValueError(f"{path} is not JSON: {e}") from None
    return Result(text, source=path)
