#!/usr/bin/env python3
"""Plot the wall time to reach a re-simulation error, uniform meshes against refinement.

Reads the CSV written by the time-to-accuracy benchmark (coopt_time_to_accuracy, one row
per problem, target and method) and draws one panel per problem: wall time against the
target re-simulation error, on log axes with the target decreasing to the right, one line
for the uniform meshes and one for mesh refinement, each marker labelled with its node
count. Targets a method did not reach (column reached = 0) are left out of its line and
listed in the panel.

Usage:
    python3 benchmarks/plot_time_to_accuracy.py CSV OUTDIR

Writes OUTDIR/time_to_accuracy.png and OUTDIR/time_to_accuracy.svg, and prints the paths
written.
"""
import math
import os
import sys

import benchmark_csv

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter, NullLocator  # noqa: E402

REQUIRED = ["problem", "transcription", "target", "method", "reached", "tolerance",
            "intervals", "nodes", "passes", "resim_error", "wall_time_s", "objective"]
METHODS = [("uniform", "uniform meshes", "o"), ("refined", "mesh refinement", "s")]
ABOVE, BELOW = (0, 7), (0, -11)  # node-count label offsets, in points


def sci(v):
    """1e-06 -> 1e-6, 2.5e-07 -> 2.5e-7."""
    mantissa, exponent = f"{v:e}".split("e")
    return f"{mantissa.rstrip('0').rstrip('.')}e{int(exponent)}"


def label_offsets(points):
    """Where each method's node-count label goes: at a target both methods reached, the
    slower one's above its marker and the faster one's below, so the two never overlap;
    elsewhere uniform below, refined above."""
    offsets = {}
    by_target = {}
    for method, pts in points.items():
        for target, seconds, _ in pts:
            by_target.setdefault(target, []).append((seconds, method))
    for target, entries in by_target.items():
        if len(entries) == 1:
            method = entries[0][1]
            offsets[(method, target)] = BELOW if method == "uniform" else ABOVE
        else:
            entries.sort()
            for i, (_, method) in enumerate(entries):
                offsets[(method, target)] = BELOW if i == 0 else ABOVE
    return offsets


def convert(r):
    if r["method"] not in {m for m, _, _ in METHODS}:
        raise ValueError(f"unknown method '{r['method']}' (uniform or refined)")
    r["reached"] = int(r["reached"]) != 0
    r["nodes"] = int(r["nodes"])
    for column in ("target", "wall_time_s"):
        r[column] = float(r[column])  # accepts "nan" and "inf"
    if not (math.isfinite(r["target"]) and r["target"] > 0):
        raise ValueError("target must be positive and finite")


def read_rows(path):
    return benchmark_csv.read_rows(path, REQUIRED, convert, "reached, nodes, target or wall time")


def draw_problem(ax, rows, problem, style):
    """Draw one problem's panel: a line per method, the unreached targets noted."""
    transcriptions = " / ".join(dict.fromkeys(r["transcription"] for r in rows))
    targets = sorted({r["target"] for r in rows}, reverse=True)
    notes = []
    points = {method: sorted(((r["target"], r["wall_time_s"], r["nodes"]) for r in rows
                              if r["method"] == method and r["reached"]
                              and math.isfinite(r["wall_time_s"]) and r["wall_time_s"] > 0),
                             reverse=True)
              for method, _, _ in METHODS}
    offsets = label_offsets(points)
    for method, label, marker in METHODS:
        colour = style[method]
        pts = points[method]
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], color=colour, marker=marker,
                    markersize=5, label=label)
            for target, seconds, nodes in pts:
                ax.annotate(str(nodes), (target, seconds), textcoords="offset points",
                            xytext=offsets[(method, target)], ha="center", fontsize="x-small",
                            color=colour)
        missed = sorted({r["target"] for r in rows if r["method"] == method and not r["reached"]},
                        reverse=True)
        if missed:
            notes.append(f"{method}: {', '.join(sci(t) for t in missed)} not reached")
        untimed = sorted({r["target"] for r in rows if r["method"] == method and r["reached"]}
                         - {p[0] for p in pts}, reverse=True)
        if untimed:
            notes.append(f"{method}: {', '.join(sci(t) for t in untimed)} no positive wall time")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(targets[0] * 3, targets[-1] / 3)  # inverted: finer targets to the right
    ax.set_xticks(targets, [sci(t) for t in targets])
    ax.xaxis.set_minor_locator(NullLocator())
    ax.yaxis.set_major_locator(LogLocator(subs=(1, 2, 5)))
    ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.yaxis.set_minor_formatter(NullFormatter())
    if ax.lines:
        lo, hi = ax.get_ylim()
        ax.set_ylim(lo / 1.6, hi * 1.6)  # room for the labels above and below the markers
        ax.legend(fontsize="small", loc="upper left")
    else:
        ax.text(0.5, 0.5, "no target reached", ha="center", va="center",
                transform=ax.transAxes, color="grey")
        ax.tick_params(axis="y", which="both", left=False, labelleft=False)
    if notes:
        ax.text(0.98, 0.03, "\n".join(notes), ha="right", va="bottom", fontsize="small",
                transform=ax.transAxes, color="grey")
    ax.set_title(f"{problem} ({transcriptions})")
    ax.set_xlabel("target re-simulation error (scaled)")
    ax.set_ylabel("wall time [s]")
    ax.grid(True, which="major", alpha=0.3)


def main(argv):
    if len(argv) != 3:
        sys.exit("usage: plot_time_to_accuracy.py CSV OUTDIR")
    rows = read_rows(argv[1])
    outdir = argv[2]
    os.makedirs(outdir, exist_ok=True)
    problems = list(dict.fromkeys(r["problem"] for r in rows))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    style = {m: colours[i % len(colours)] for i, (m, _, _) in enumerate(METHODS)}
    cols = 1 if len(problems) == 1 else 2
    nrows = math.ceil(len(problems) / cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(6.5 * cols, 4.5 * nrows),
                             constrained_layout=True, squeeze=False)
    flat = axes.flatten()
    for ax, problem in zip(flat, problems):
        draw_problem(ax, [r for r in rows if r["problem"] == problem], problem, style)
    for ax in flat[len(problems):]:
        ax.set_visible(False)
    fig.suptitle("Wall time to a verified re-simulation error"
                 + ("\n" if cols == 1 else " ") + "(labels: nodes of the mesh that reached it)")
    plt.rcParams["svg.hashsalt"] = "time_to_accuracy"  # the same SVG for the same CSV
    for ext, metadata in (("png", None), ("svg", {"Date": None})):
        path = os.path.join(outdir, f"time_to_accuracy.{ext}")
        fig.savefig(path, dpi=120, metadata=metadata)
        print(path)
    plt.close(fig)

if __name__ == "__main__":
    main(sys.argv)
