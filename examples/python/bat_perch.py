"""The thesis' bat perch from Python: solve it, compare it with the thesis, sweep the mass
shifter's mass and plot the minimum time against it.

    PYTHONPATH=build/python python3 examples/python/bat_perch.py [--out DIR]

Each `# %%` starts a cell: the same file runs as a script, or cell by cell in an editor
that knows the convention (VS Code, Spyder, Jupytext).
"""
# %% Solve the perch: 81 knots, Hermite-Simpson, the masses free within their bounds.
import argparse
import os

import matplotlib

matplotlib.use("Agg")  # files, no window
import matplotlib.pyplot as plt

import coopt

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", default="results/python", help="where the figure and the solution go")
out = parser.parse_args().out
os.makedirs(out, exist_ok=True)

r = coopt.solve("bat_perch")
grams = {name: 1e3 * value for name, value in r.params.items()}

# %% Beside the thesis (§4.3): 266 ms with masses (10, 10, 30) g.
print(f"{'':28s}{'thesis':>12s}{'coopt':>14s}")
print(f"{'minimum time t_f':28s}{'266 ms':>12s}{1e3 * r.final_time:>11.3f} ms")
for name, thesis in zip(r.param_names, (10, 10, 30)):
    print(f"{name:28s}{thesis:>10d} g{grams[name]:>12.4f} g")
print(f"{'re-simulated pitch error':28s}{'1.2e-5 rad':>12s}{r.verification['headline_error']:>10.2e} rad")
print(f"{'Ipopt iterations':28s}{'':>12s}{r.iterations:>14d}")
r.save(os.path.join(out, "bat_perch"))

# %% Sweep the mass shifter's mass alpha_m from 30 g down to 10 g, each point from the last.
sweep = coopt.sweep("bat_perch", "alpha_m", 0.030, 0.010, 9)
t = sweep.table
for row, res in zip(sweep.rows(), sweep.results):
    print(f"alpha_m = {1e3 * row['value']:5.1f} g   t_f = {1e3 * row['t_f']:8.3f} ms   "
          f"dt_f/dalpha_m = {row['sensitivity']:7.3f} s/kg   {row['iterations']:3d} iterations   {row['status']}"
          + ("" if row["verified"] else ", not verified"))
# A converged point can fail the verification: the tail rides its +-90 degree limit, and its
# cubic between the knots may cross it by more than the bat's 1e-4 tolerance.
verified = t["verified"] == 1
print(f"{verified.sum()} of {len(t)} points verified")

# %% Plot t_f against alpha_m, with the slope the solver reports at each point.
fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(1e3 * t["value"], 1e3 * t["t_f"], "-", color="tab:blue", lw=1)
ax.plot(1e3 * t["value"][verified], 1e3 * t["t_f"][verified], "o", color="tab:blue", label="verified")
ax.plot(1e3 * t["value"][~verified], 1e3 * t["t_f"][~verified], "o", mfc="none", color="tab:blue",
        label="converged, a bound crossed between knots")
dv = 0.0012  # each tangent spans 2.4 g
for value, t_f, slope in zip(t["value"], t["t_f"], t["sensitivity"]):
    ax.plot([1e3 * (value - dv), 1e3 * (value + dv)], [1e3 * (t_f - slope * dv), 1e3 * (t_f + slope * dv)],
            color="tab:red", lw=1)
ax.plot([], [], color="tab:red", lw=1, label="dt_f/dalpha_m from the multipliers")
ax.set_xlabel("mass shifter alpha_m [g]")
ax.set_ylabel("minimum time t_f [ms]")
ax.set_title("bat perch: minimum time against the shifter's mass")
ax.legend(fontsize=8)
fig.tight_layout()
figure = os.path.join(out, "tf_against_alpha_m.png")
fig.savefig(figure, dpi=120)
print(f"wrote {figure}")
# The example fails if the perch itself or any point of the sweep did not converge.
raise SystemExit(0 if r.good and all(res is not None and res.converged for res in sweep.results) else 1)
