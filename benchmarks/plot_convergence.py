#!/usr/bin/env python3
"""Plot convergence of the transcriptions against the number of intervals N.

Reads the CSV written by the convergence benchmark (one row per problem,
transcription and N) and draws, on log-log axes, the objective error, the scaled
re-simulation error and the largest integrated residual against N, one line per
transcription. Failed solves, and solves that left the default mesh's branch of
local optima (column on_branch = 0), are hollow markers and are not joined; values that
are zero, negative, nan or inf are skipped. Dashed lines of slope -order in the
first panel show each transcription's theoretical rate.

Usage:
    python3 benchmarks/plot_convergence.py CSV OUTDIR

Writes OUTDIR/convergence_<problem>.png for each problem and OUTDIR/convergence.png
with one row per problem, and prints the paths written.
"""
import math
import os
import sys

import benchmark_csv

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.ticker import NullLocator  # noqa: E402

REQUIRED = ["problem", "transcription", "order", "intervals", "status", "reference_kind",
            "objective_error", "resim_error", "max_interval_error"]
PANELS = [("objective_error", None), ("resim_error", "re-simulation error (scaled)"),
          ("max_interval_error", "largest integrated residual")]
SUCCESS = {"Solve_Succeeded", "Solved_To_Acceptable_Level"}


def usable(r):
    """Converged, and (when the CSV says) on the branch of the default mesh's optimum."""
    return r["status"] in SUCCESS and r.get("on_branch", "1") == "1"

MARKERS = "os^Dv<>ph*"


def convert(r):
    r["order"], r["intervals"] = int(r["order"]), int(r["intervals"])
    for column, _ in PANELS:
        r[column] = float(r[column])  # accepts "nan" and "inf"


def read_rows(path):
    return benchmark_csv.read_rows(path, REQUIRED, convert, "order, intervals or error value")


def draw_problem(axes, rows, problem, style):
    """Draw the three panels of one problem into the three axes given."""
    kinds = sorted({r["reference_kind"] for r in rows})
    first = " / ".join("|J - J*|" if k == "exact" else "|J - J_finest|" for k in kinds)
    orders = {r["transcription"]: r["order"] for r in rows}  # first-seen name order
    names = list(orders)
    ns = sorted({r["intervals"] for r in rows})
    for ax, (column, title) in zip(axes, PANELS):
        guides = []
        for name in names:
            colour, marker = style[name]
            pts = sorted((r["intervals"], r[column], usable(r))
                         for r in rows if r["transcription"] == name)
            pts = [p for p in pts if math.isfinite(p[1]) and p[1] > 0]
            good = [p for p in pts if p[2]]
            for sel, kw in ((good, {"markersize": 5}), ([p for p in pts if not p[2]], {
                    "linestyle": "none", "markersize": 6, "markerfacecolor": "none"})):
                if sel:
                    ax.plot([p[0] for p in sel], [p[1] for p in sel], color=colour,
                            marker=marker, **kw)
            if column == "objective_error" and pts:
                x0, y0, _ = (good or pts)[0]
                guides.append((colour, x0, y0, orders[name], pts[-1][0]))
        ax.set_xscale("log")
        ax.set_yscale("log")
        if guides:  # guides must not stretch the axis: clip them to the data's range
            ylim = ax.get_ylim()
            for colour, x0, y0, order, x1 in guides:
                xs = [x0, max(x1, 2 * x0)]
                ax.plot(xs, [y0 * (x / x0) ** -order for x in xs], color=colour,
                        linestyle="--", linewidth=1, alpha=0.5)
            ax.set_ylim(ylim)
        if not ax.lines:
            ax.text(0.5, 0.5, "no positive finite values", ha="center", va="center",
                    transform=ax.transAxes, color="grey")
            ax.tick_params(axis="y", which="both", left=False, labelleft=False)
        ax.set_xlim(ns[0] / 1.25, ns[-1] * 1.25)
        ax.set_xticks(ns, [str(n) for n in ns])
        ax.xaxis.set_minor_locator(NullLocator())
        ax.set_title(title or first)
        ax.set_xlabel("intervals N")
        ax.grid(True, which="major", alpha=0.3)
    axes[0].set_ylabel(problem, fontweight="bold")
    handles = [Line2D([], [], color=style[n][0], marker=style[n][1],
                      label=f"{n} (order {orders[n]})")
               for n in names]
    if not all(usable(r) for r in rows):
        handles.append(Line2D([], [], color="grey", marker="o", linestyle="none",
                              markerfacecolor="none", label="failed or off-branch solve"))
    axes[-1].legend(handles=handles, fontsize="small", loc="upper left",
                    bbox_to_anchor=(1.02, 1))


def main(argv):
    if len(argv) != 3:
        sys.exit("usage: plot_convergence.py CSV OUTDIR")
    rows = read_rows(argv[1])
    outdir = argv[2]
    os.makedirs(outdir, exist_ok=True)
    problems = list(dict.fromkeys(r["problem"] for r in rows))
    names = list(dict.fromkeys(r["transcription"] for r in rows))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    style = {n: (colours[i % len(colours)], MARKERS[i % len(MARKERS)])
             for i, n in enumerate(names)}
    figures = [(f"convergence_{p}.png", [p]) for p in problems]
    for name, subset in figures + [("convergence.png", problems)]:
        fig, axes = plt.subplots(len(subset), 3, figsize=(15, 4.5 * len(subset)),
                                 constrained_layout=True, squeeze=False)
        for row, problem in zip(axes, subset):
            draw_problem(row, [r for r in rows if r["problem"] == problem], problem, style)
        path = os.path.join(outdir, name)
        fig.savefig(path, dpi=120)
        plt.close(fig)
        print(path)

if __name__ == "__main__":
    main(sys.argv)
