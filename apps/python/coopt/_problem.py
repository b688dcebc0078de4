"""An editable problem: a name and its settings, each checked as `--set KEY=VALUE` is."""
import numpy as np

from . import _coopt
from ._options import setting_text


class Problem:
    """A problem of the registry with edits: bounds, fixed parameters, boundary values,
    constraint bounds and cost weights, by name (the keys of ``keys()``; ``describe()`` lists
    them). Each edit is checked at once: a bad one raises ValueError with the command line's
    message and leaves the problem unchanged. Values are SI.

        p = coopt.problem("bat_perch").bounds("alpha_m", 0.010, 0.050).final("q_y", -3.0)
        r = coopt.solve(p, knots=41)
    """

    def __init__(self, name):
        self._native = _coopt.EditableProblem(name)
        self._identity = self._native.identity()

    @property
    def name(self):
        return self._native.name

    @property
    def settings(self):
        """The edits so far, as KEY=VALUE in order (what --set would be given)."""
        return list(self._native.settings)

    def set(self, key, value=None):
        """set(KEY, VALUE), or set({KEY: VALUE, ...}); returns the problem."""
        items = key.items() if isinstance(key, dict) else [(key, value)]
        for k, v in items:
            self._native.set(k, setting_text(k, v))
        self._identity = self._native.identity()
        return self

    def bounds(self, name, lower, upper):
        """A state's, input's or parameter's bounds."""
        return self.set(f"bounds.{name}", (lower, upper))

    def fix(self, param, value):
        """A design parameter held at one value."""
        return self.set(f"param.{param}", value)

    def initial(self, state, value):
        """The state's initial value; 'free' drops its condition."""
        return self.set(f"initial.{state}", value)

    def final(self, state, value):
        """The state's final value; 'free' drops its condition."""
        return self.set(f"final.{state}", value)

    def duration(self, lower, upper):
        return self.set("duration", (lower, upper))

    def constraint(self, name, lower, upper):
        """A named path, boundary, integral or design constraint's bounds."""
        return self.set(f"constraint.{name}", (lower, upper))

    def weight(self, cost, value):
        """A named cost term's weight."""
        return self.set(f"cost.{cost}_weight", value)

    def copy(self):
        other = Problem(self.name)
        for text in self.settings:
            key, _, value = text.partition("=")
            other._native.set(key, value)
        other._identity = other._native.identity()
        return other

    def keys(self):
        """Every key set() accepts (ipopt.* stands for any Ipopt option)."""
        return list(self._native.keys())

    def describe(self):
        """What `coopt describe NAME` prints, for the problem as edited."""
        return self._native.describe()

    @property
    def state_names(self):
        return list(self._identity["state_names"])

    @property
    def input_names(self):
        return list(self._identity["input_names"])

    @property
    def param_names(self):
        return list(self._identity["param_names"])

    @property
    def knots(self):
        return self._identity["knots"]

    def param_bounds(self):
        """{name: (lower, upper)} of the design parameters, SI."""
        lower, upper = self._identity["param_bounds"]
        return {n: (float(lo), float(hi)) for n, lo, hi in zip(self.param_names, np.ravel(lower), np.ravel(upper))}

    def __repr__(self):
        edits = "".join(f" --set {s}" for s in self.settings)
        return f"<coopt.Problem {self.name} ({self._native.sizes()}){edits}>"
