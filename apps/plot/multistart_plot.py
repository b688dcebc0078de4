#!/usr/bin/env python3
"""multistart_plot: the distribution of a coopt multi-start's local optima.

Usage:
    /usr/bin/python3 apps/plot/multistart_plot.py DIR

Reads DIR/multistart.json (written by `coopt solve NAME --multistart N --out DIR` or by
`coopt merge`) and writes DIR/multistart.png: every start's final objective, in the
problem's display unit, ranked, coloured by how it ended, with a line at each distinct
optimum labelled with how many starts reached it. Exit status: 0 written; 2 bad input
(multistart.json missing, not JSON, or without its fields, named on stderr); 1 any other
failure. Needs Debian's python3-matplotlib.
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = {"solved": "tab:green", "unverified": "tab:orange", "failed": "tab:red"}


def read(directory):
    path = os.path.join(directory, "multistart.json")
    try:
        with open(path) as f:
            data = json.load(f)
        return data, [(s["objective"], s["exit_code"]) for s in data["starts"]], data["optima"]
    except (OSError, ValueError) as e:
        sys.exit(print(f"multistart_plot: {path}: {e}", file=sys.stderr) or 2)
    except (KeyError, TypeError) as e:
        sys.exit(print(f"multistart_plot: {path}: missing or malformed field {e}", file=sys.stderr) or 2)


def outcome(exit_code):
    return {0: "solved", 3: "unverified"}.get(exit_code, "failed")


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    directory = sys.argv[1]
    data, starts, optima = read(directory)
    scale = data.get("objective_display_scale", 1.0)
    unit = data.get("objective_display_unit", "")
    ranked = sorted((o * scale, outcome(c)) for o, c in starts if o is not None and math.isfinite(o))
    fig, ax = plt.subplots(figsize=(7, 4))
    for kind, colour in COLOURS.items():
        points = [(i + 1, v) for i, (v, k) in enumerate(ranked) if k == kind]
        if points:
            ax.scatter(*zip(*points), color=colour, label=f"{kind} ({len(points)})", zorder=3)
    for number, opt in enumerate(optima, start=1):
        value = opt["objective"] * scale
        ax.axhline(value, color="grey", linewidth=0.6, linestyle="--", zorder=1)
        ax.annotate(f"optimum {number}: {value:.6g}, {len(opt['starts'])} starts", (0.5, value), fontsize=8,
                    va="bottom", color="dimgrey")
    ax.set_xlabel("start, ranked by final objective")
    ax.set_ylabel(f"objective [{unit}]" if unit else "objective")
    ax.set_title(f"{data['problem']}: {len(starts)} starts, {len(optima)} distinct local optima")
    ax.legend(loc="center right", fontsize=8)
    fig.tight_layout()
    target = os.path.join(directory, "multistart.png")
    temporary = os.path.join(directory, f".multistart.png.tmp{os.getpid()}.png")
    fig.savefig(temporary, dpi=120)
    os.replace(temporary, target)
    return 0


if __name__ == "__main__":
    sys.exit(main())
