#!/usr/bin/env python3
"""coopt_study_plot: the figure of a design sweep or a Pareto front, from its CSV.

Usage:
    /usr/bin/python3 apps/plot/coopt_study_plot.py sweep DIR    (DIR/sweep.csv -> DIR/sweep.png)
    /usr/bin/python3 apps/plot/coopt_study_plot.py pareto DIR   (DIR/pareto.csv -> DIR/pareto.png)

The CSVs are written by `coopt sweep` and `coopt pareto` (apps/coopt/study_table.h); every row
carries its names and units, so rows merged from several runs plot the same way. Only the
points whose re-simulation was verified are drawn as results. The objective is shown in the
problem's display unit (objective_display_unit, e.g. ms). Exit status: 0 done; 2 bad input
(the CSV missing, empty, or without a column it needs, named on stderr); 1 any other failure.
The PNG goes to a temporary name and is renamed into place. Needs Debian's python3-matplotlib.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {"axes.grid": True, "grid.alpha": 0.3, "axes.spines.top": False, "axes.spines.right": False,
         "font.size": 10, "legend.fontsize": 8, "legend.frameon": False}
SWEEP_COLUMNS = ["index", "param", "mode", "value", "value_display", "display_unit", "display_scale", "status",
                 "verified", "objective_name", "objective", "t_f", "iterations", "wall_time", "fd_slope",
                 "sensitivity"]
PARETO_COLUMNS = ["index", "epsilon", "verified", "dominated", "on_front", "f1_name", "f1", "f2_name", "f2",
                  "f2_display", "f2_display_unit", "display_unit", "display_scale", "t_f"]


class InputError(Exception):
    """The CSV is missing, empty, or lacks a column (exit 2)."""


def read_rows(path, required):
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            rows = list(reader)
            header = reader.fieldnames or []
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}") from None
    missing = [c for c in required if c not in header]
    if missing:
        raise InputError(f"{path}: no column {', '.join(missing)}")
    if not rows:
        raise InputError(f"{path}: no rows")
    return header, rows


def num(text):
    try:
        return float(text) if text not in ("", None) else math.nan
    except ValueError:
        return math.nan


def objective_axis(row, name_column):
    """(label, scale, unit) of the objective, in the problem's display unit (SI if it has none)."""
    name, unit, scale = row[name_column], row.get("objective_display_unit", ""), num(row.get("objective_display_scale"))
    if math.isnan(scale):
        scale = 1.0
    return (f"{name} [{unit}]" if unit else name), scale, (unit or name)


def plain_ticks(ax):
    """Values as they are: a parameter held at its bound to 1e-8 is not '1e-5 + 1e1'."""
    ax.ticklabel_format(axis="y", useOffset=False, style="plain")
    lo, hi = ax.get_ylim()
    if hi - lo < 1e-3 * max(abs(lo), abs(hi), 1e-12):  # flat: show it flat, not magnified noise
        mid, half = (lo + hi) / 2, max(abs(lo), abs(hi), 1e-12) * 0.05
        ax.set_ylim(mid - half, mid + half)


def save(fig, path):
    root, ext = os.path.splitext(path)
    tmp = f"{root}.tmp{os.getpid()}{ext}"
    try:
        fig.savefig(tmp, dpi=130, bbox_inches="tight")
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    plt.close(fig)
    return path


def param_columns(header):
    """The parameter columns: those between t_f and iterations."""
    return header[header.index("t_f") + 1:header.index("iterations")] if "iterations" in header else []


def plot_sweep(directory):
    header, rows = read_rows(os.path.join(directory, "sweep.csv"), SWEEP_COLUMNS)
    rows.sort(key=lambda r: num(r["value"]))
    ok = [r for r in rows if r["verified"] == "1"]
    first = rows[0]
    param, unit, mode = first["param"], first["display_unit"], first["mode"]
    scale = num(first["display_scale"])
    ylabel, yscale, yunit = objective_axis(first, "objective_name")
    xlabel = f"{param} ({mode}) [{unit}]" if unit else f"{param} ({mode})"
    x = [num(r["value_display"]) for r in ok]
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2), constrained_layout=True)

    ax = axes[0]
    ax.plot(x, [num(r["objective"]) * yscale for r in ok], "o-", label="verified optimum")
    failed = [num(r["value_display"]) for r in rows if r["verified"] != "1"]
    if failed:
        ax.plot(failed, [ax.get_ylim()[0]] * len(failed), "rx", label="failed")
    ax.set(xlabel=xlabel, ylabel=ylabel, title="optimum against the design")
    ax.legend()

    ax = axes[1]
    for name in param_columns(header):
        if name == param and mode == "fix":
            continue  # fixed: its optimum is the swept value itself
        ax.plot(x, [num(r[name]) * scale for r in ok], "o-", label=name)
    ax.set(xlabel=xlabel, ylabel=f"optimal value [{unit}]" if unit else "optimal value",
           title="the other parameters' optima")
    if ax.lines:
        plain_ticks(ax)
        ax.legend()
    else:  # one parameter, fixed at each value: nothing else to show
        ax.text(0.5, 0.5, "no other parameters", transform=ax.transAxes, ha="center", va="center")

    ax = axes[2]
    per = f"{yunit} per {unit}" if unit else f"{yunit} per unit"
    slope_scale = yscale / scale  # dJ/dP in SI -> display units of both
    ax.plot(x, [num(r["fd_slope"]) * slope_scale for r in ok], "o-", label="slope of the curve (differences)")
    reported = [(xi, num(r["sensitivity"]) * slope_scale) for xi, r in zip(x, ok)
                if not math.isnan(num(r["sensitivity"]))]
    if reported:
        ax.plot(*zip(*reported), "s", mfc="none", ms=8, label="reported dJ*/dP (multipliers)")
    else:
        ax.plot([], [], "s", mfc="none", label="reported dJ*/dP: none in the CSV")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set(xlabel=xlabel, ylabel=f"dJ*/dP [{per}]", title="sensitivity, two ways")
    ax.legend()
    fig.suptitle(f"sweep of {param}: {len(ok)} of {len(rows)} points verified")
    return save(fig, os.path.join(directory, "sweep.png"))


def plot_pareto(directory):
    header, rows = read_rows(os.path.join(directory, "pareto.csv"), PARETO_COLUMNS)
    first = rows[0]
    ylabel, yscale, _ = objective_axis(first, "f1_name")
    unit = first["f2_display_unit"]
    xlabel = f"{first['f2_name']} [{unit}]" if unit else first["f2_name"]
    front = sorted((r for r in rows if r["on_front"] == "1"), key=lambda r: num(r["f2"]))
    dominated = [r for r in rows if r["verified"] == "1" and r["dominated"] == "1"]
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), constrained_layout=True)

    ax = axes[0]
    ax.plot([num(r["f2_display"]) for r in front], [num(r["f1"]) * yscale for r in front], "o-", label="front")
    if dominated:
        ax.plot([num(r["f2_display"]) for r in dominated], [num(r["f1"]) * yscale for r in dominated], "o",
                color="0.6", mfc="none", label="dominated (dropped)")
    ax.set(xlabel=xlabel, ylabel=ylabel, title="Pareto front (epsilon constraint)")
    ax.legend()

    ax = axes[1]
    param_unit, scale = first["display_unit"], num(first["display_scale"])
    for name in param_columns(header):
        ax.plot([num(r["f2_display"]) for r in front], [num(r[name]) * scale for r in front], "o-", label=name)
    ax.set(xlabel=xlabel, ylabel=f"optimal value [{param_unit}]" if param_unit else "optimal value",
           title="the design along the front")
    plain_ticks(ax)
    ax.legend()
    fig.suptitle(f"{first['f1_name']} against {first['f2_name']}: {len(front)} of {len(rows)} points on the front")
    return save(fig, os.path.join(directory, "pareto.png"))


def main(argv):
    kinds = {"sweep": plot_sweep, "pareto": plot_pareto}
    if len(argv) != 3 or argv[1] not in kinds:
        print("usage: coopt_study_plot.py sweep|pareto DIR", file=sys.stderr)
        return 2
    try:
        with plt.rc_context(STYLE):
            print(kinds[argv[1]](argv[2]))
    except InputError as e:
        print(f"coopt_study_plot: {e}", file=sys.stderr)
        return 2
    except Exception as e:  # noqa: BLE001 - anything but bad input is exit 1
        print(f"coopt_study_plot: failed: {type(e).__name__}: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
