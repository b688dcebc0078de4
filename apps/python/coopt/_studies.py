"""The studies: a design sweep, a Pareto front and a multi-start, run in this process one
solve after the other (MUMPS is not thread-safe), each returning its table and every
point's Result."""
import csv
import io
import math
import os
import tempfile

import numpy as np

from ._result import Result


def _column(values):
    """A table column as numpy: whole numbers, else floats (an empty field is NaN), else text."""
    filled = [v for v in values if v != ""]
    try:
        if filled and len(filled) == len(values):
            return np.array([int(v) for v in values], dtype=np.int64)
    except ValueError:
        pass
    try:
        return np.array([float(v) if v != "" else math.nan for v in values], dtype=float)
    except ValueError:
        return np.array(values, dtype=str)


def table_array(text):
    """A CSV table (the command line's sweep.csv or pareto.csv) as a numpy structured array,
    one field per column, named as its header."""
    rows = list(csv.reader(io.StringIO(text)))
    if not rows:
        return np.zeros(0)
    header, body = rows[0], rows[1:]
    columns = [_column([r[i] for r in body]) for i in range(len(header))]
    table = np.zeros(len(body), dtype=[(name, c.dtype) for name, c in zip(header, columns)])
    for name, c in zip(header, columns):
        table[name] = c
    return table


def _result(native):
    return None if native is None or not native.has_iterate else Result(native.document, native)


def _write_atomically(path, text):
    handle, temporary = tempfile.mkstemp(dir=os.path.dirname(path) or ".", prefix=".tmp-")
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.unlink(temporary)
        raise


class StudyResult:
    """A sweep or a Pareto front: ``table`` (numpy structured array, the columns of the
    command line's CSV), ``csv`` (that CSV's text), ``results`` (each point's Result, None
    where a point never ran), ``notes`` (what the command line would warn of)."""

    def __init__(self, kind, outcome):
        self.kind = kind
        self.csv = outcome.table
        self.table = table_array(outcome.table)
        self.results = [_result(n) for n in outcome.results]
        self.notes = list(outcome.notes)

    def rows(self):
        """The table as a list of dicts."""
        return [dict(zip(self.table.dtype.names, row.tolist())) for row in self.table]

    def save(self, directory):
        """DIR/sweep.csv (or pareto.csv) and DIR/points/NNN/ for each point, as the command
        line writes them."""
        directory = os.fspath(directory)
        os.makedirs(directory, exist_ok=True)
        for i, r in enumerate(self.results):
            if r is not None:
                r.save(os.path.join(directory, "points", f"{i:03d}"))
        _write_atomically(os.path.join(directory, f"{self.kind}.csv"), self.csv)
        return directory

    def __repr__(self):
        good = sum(1 for r in self.results if r is not None and r.good)
        return f"<coopt.StudyResult {self.kind}: {len(self.table)} points, {good} verified>"


class MultistartResult:
    """``starts`` (a structured array: index, seed, status, verified, objective, iterations,
    optimum), ``optima`` (dicts: objective, params, members, verified, best_verified; lowest
    objective first), ``best`` (the best verified start's index, -1 if none), ``results``
    (each start's Result) and ``best_result``."""

    def __init__(self, rows, optima, best, natives, param_names):
        self.results = [_result(n) for n in natives]
        self.best = best
        self.best_result = self.results[best] if best >= 0 else None
        self.optima = []
        member_of = {}
        for k, o in enumerate(optima):
            o = dict(o)
            o["params"] = dict(zip(param_names, np.ravel(o["params"]).tolist()))
            self.optima.append(o)
            for m in o["members"]:
                member_of[m] = k
        self.starts = np.zeros(len(rows), dtype=[("index", np.int64), ("seed", np.uint64), ("status", "U40"),
                                                 ("verified", bool), ("objective", float), ("iterations", np.int64),
                                                 ("optimum", np.int64)])
        for i, (row, r) in enumerate(zip(rows, self.results)):
            self.starts[i] = (row["index"], row["seed"], r.status if r else "Not_Solved", bool(r and r.good),
                              r.objective if r else math.nan, r.iterations if r else 0, member_of.get(i, -1))
        self.errors = {row["index"]: row["error"] for row in rows if row["error"]}

    def __repr__(self):
        return f"<coopt.MultistartResult {len(self.starts)} starts, {len(self.optima)} optima, best {self.best}>"
