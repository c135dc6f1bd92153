#!/usr/bin/python3
"""Plots the speed-against-error report written by the `accuracy` benchmark.

Usage: accuracy_plot.py DIRECTORY
Reads DIRECTORY/accuracy_runs.csv, accuracy_run_length.csv, accuracy_exponents.csv and
accuracy_series.csv and
writes DIRECTORY/accuracy.png and accuracy.pdf (bench/accuracy.md explains the panels):
  (a) steady mu_b against the time step, with its statistical error;
  (b) deviation from the dt_0/2 reference in units of the combined statistical error, for
      mu_b, sigma_yy and N(6-Z) (the band is +-2);
  (c) core-seconds per unit strain (and particle-steps per second) against the time step;
  (d) relative error of mu_b against the strain of the run at dt_0, final 20% and 50% windows,
      with the fitted power laws;
  (e), (f) the recorded -sigma_xy/sigma_yy and N(6-Z) of the run at dt_0 against strain, with
      a moving average over 2% of the run and the final 20% of the sweep strain shaded
      (from accuracy_series.csv).
Runs of other kernel paths appear as open symbols at their time step; a time step whose run
blew up is marked by a cross on the axis.
Needs matplotlib and numpy (Debian: python3-matplotlib, python3-numpy for /usr/bin/python3).
"""

import csv
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

def read_csv(path):
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))


def number(text):
    return float(text) if text not in ("", None) else math.nan


def case_key(row):
    return (number(row["shear_rate"]), number(row["friction"]))


def case_label(key):
    return f"rate {key[0]:g}/s, $\\mu_p$ {key[1]:g}"


def by_case(rows):
    cases = {}
    for row in rows:
        cases.setdefault(case_key(row), []).append(row)
    return cases


def plot_steady_against_time_step(axis, runs, colours):
    for key, rows in by_case(runs).items():
        colour = colours[key]
        for path in sorted({r["path"] for r in rows}):
            ok = [r for r in rows if r["path"] == path and r["status"] == "ok" and r["mu_b"]]
            dt = [number(r["time_step"]) for r in ok]
            mu = [number(r["mu_b"]) for r in ok]
            err = [number(r["mu_b_error"]) for r in ok]
            exact = path == "exact"
            axis.errorbar(dt, mu, yerr=err, color=colour, marker="o" if exact else "s",
                          mfc=colour if exact else "none", linestyle="-" if exact else "none",
                          capsize=2, label=case_label(key) if exact else f"{path}")
        for r in rows:
            if r["status"] == "failed":
                axis.plot(number(r["time_step"]), 0, marker="x", color=colour, clip_on=False,
                          transform=axis.get_xaxis_transform(), markersize=8)
    axis.set_xlabel("time step dt [s]")
    axis.set_ylabel(r"steady $\mu_b$ (final 20%)")
    default = [number(r["time_step"]) for r in runs if number(r["time_step_multiplier"]) == 1.0]
    if default:
        axis.axvline(default[0], color="grey", linewidth=0.5, linestyle=":")
    axis.set_title("(a) stress ratio against time step")
    axis.legend(fontsize=7)


def plot_deviations(axis, runs, colours):
    observables = [("mu_b_deviation", "o", r"$\mu_b$"),
                   ("sigma_yy_deviation", "^", r"$\sigma_{yy}$"),
                   ("coordination_deficit_deviation", "v", r"$N(6-Z)$")]
    axis.axhspan(-2, 2, color="0.9")
    for key, rows in by_case(runs).items():
        for column, marker, name in observables:
            ok = [r for r in rows if r["status"] == "ok" and r[column] and r["is_reference"] == "0"]
            for path in sorted({r["path"] for r in ok}):
                sel = [r for r in ok if r["path"] == path]
                exact = path == "exact"
                axis.plot([number(r["time_step"]) for r in sel], [number(r[column]) for r in sel],
                          marker=marker, color=colours[key], mfc=colours[key] if exact else "none",
                          linestyle="-" if exact else "none", linewidth=0.7)
    for column, marker, name in observables:  # legend of the symbols only
        axis.plot([], [], marker=marker, color="black", linestyle="none", label=name)
    axis.axhline(0, color="black", linewidth=0.5)
    axis.set_yscale("symlog", linthresh=2.0)  # linear within the +-2 band, log beyond
    axis.set_xlabel("time step dt [s]")
    axis.set_ylabel(r"$(x - x_{\rm ref}) / \sqrt{\epsilon^2 + \epsilon_{\rm ref}^2}$")
    axis.set_title("(b) deviation from dt$_0$/2 in statistical errors (band: $\\pm$2)")
    axis.legend(fontsize=7)


def plot_speed(axis, runs, colours):
    twin = axis.twinx()
    for key, rows in by_case(runs).items():
        for path in sorted({r["path"] for r in rows}):
            ok = [r for r in rows if r["path"] == path and r["status"] == "ok"]
            exact = path == "exact"
            dt = [number(r["time_step"]) for r in ok]
            axis.plot(dt, [number(r["core_seconds_per_strain"]) for r in ok], color=colours[key],
                      marker="o" if exact else "s", mfc=colours[key] if exact else "none",
                      linestyle="-" if exact else "none", label=case_label(key) if exact else None)
            twin.plot(dt, [number(r["particle_steps_per_second"]) for r in ok],
                      color=colours[key], marker=".", linestyle="--" if exact else "none",
                      linewidth=0.7)
    axis.set_xscale("log")
    axis.set_yscale("log")
    axis.set_xlabel("time step dt [s]")
    axis.set_ylabel("core-seconds per unit strain (solid)")
    twin.set_ylabel("particle-steps per second (dashed)")
    twin.set_ylim(bottom=0)
    axis.set_title("(c) cost against time step")
    axis.legend(fontsize=7)


def plot_run_length(axis, run_length, exponents, colours):
    laws = {(case_key(r), number(r["window_fraction"])): r for r in exponents}
    plotted = []
    for key, rows in by_case(run_length).items():
        for fraction, style in ((0.2, "-"), (0.5, "--")):
            sel = [r for r in rows if abs(number(r["window_fraction"]) - fraction) < 1e-9]
            if not sel:
                continue
            strain = [number(r["run_strain"]) for r in sel]
            relative = [number(r["mu_b_error"]) / abs(number(r["mu_b"])) for r in sel]
            plotted.extend(zip(strain, relative))
            filled = [r["mu_b_reliable"] == "1" for r in sel]
            axis.plot(strain, relative, linestyle="none", color=colours[key], marker="o",
                      mfc="none")
            axis.plot([s for s, f in zip(strain, filled) if f],
                      [e for e, f in zip(relative, filled) if f], linestyle="none",
                      color=colours[key], marker="o")
            law = laws.get((key, fraction))
            if law and law["exponent"]:
                p, a = number(law["exponent"]), number(law["prefactor"])
                mean = abs(number(sel[-1]["mu_b"]))
                axis.plot(strain, [a * s**p / mean for s in strain], linestyle=style,
                          color=colours[key],
                          label=f"{case_label(key)}, {fraction:.0%}: p = {p:.2f}")
    points = [(s, e) for s, e in plotted if s > 0 and e > 0 and math.isfinite(e)]
    if points:  # a strain^-1/2 guide from the largest error at the shortest run
        xmin, xmax = min(s for s, _ in points), max(s for s, _ in points)
        start = max(e for s, e in points if s == xmin)
        axis.plot([xmin, xmax], [start, start * (xmax / xmin) ** -0.5], color="grey",
                  linewidth=0.8, linestyle=":", label=r"strain$^{-1/2}$")
    axis.set_xscale("log")
    axis.set_yscale("log")
    axis.set_xlabel("strain of the run at dt$_0$")
    axis.set_ylabel(r"relative error of $\mu_b$ (filled: reliable)")
    axis.set_title("(d) error against run length (solid 20%, dashed 50%)")
    axis.legend(fontsize=6)


def sweep_window(runs):
    """(start, end) strain of the final 20% window of the sweep runs, from the reference row."""
    for r in runs:
        if r["is_reference"] == "1" and r["status"] == "ok" and r["window_strain"]:
            end = number(r["run_strain"])
            return end - number(r["window_strain"]), end
    return None


def plot_series(axis, series, runs, colours, column, label, title):
    window = sweep_window(runs)
    if window:
        axis.axvspan(*window, color="0.9", label="final 20% of a sweep run")
    for key, rows in by_case(series).items():
        strain = [number(r["strain"]) for r in rows]
        values = [number(r[column]) for r in rows]
        axis.plot(strain, values, color=colours[key], linewidth=0.4, alpha=0.5)
        # Moving average over 2% of the run: the slow part of the signal (transient, drift).
        width = max(1, len(values) // 50)
        cumulative = [0.0]
        for v in values:
            cumulative.append(cumulative[-1] + v)
        smooth = [(cumulative[i + 1] - cumulative[max(0, i + 1 - width)]) / min(i + 1, width)
                  for i in range(len(values))]
        axis.plot(strain, smooth, color=colours[key], linewidth=1.2, label=case_label(key))
    axis.set_xlabel("strain (run at dt$_0$)")
    axis.set_ylabel(label)
    axis.set_title(title)
    axis.legend(fontsize=6)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: accuracy_plot.py DIRECTORY (holding accuracy_runs.csv etc.)")
    directory = Path(sys.argv[1])
    runs = read_csv(directory / "accuracy_runs.csv")
    run_length = read_csv(directory / "accuracy_run_length.csv")
    exponents = read_csv(directory / "accuracy_exponents.csv")
    series = read_csv(directory / "accuracy_series.csv")
    keys = sorted(by_case(runs))
    palette = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    colours = {key: palette[i % len(palette)] for i, key in enumerate(keys)}

    figure, axes = plt.subplots(2, 3, figsize=(19, 10))
    plot_steady_against_time_step(axes[0][0], runs, colours)
    plot_deviations(axes[0][1], runs, colours)
    plot_speed(axes[1][0], runs, colours)
    if run_length:
        plot_run_length(axes[1][1], run_length, exponents, colours)
    else:
        axes[1][1].text(0.5, 0.5, "no run at dt$_0$ completed", ha="center",
                        transform=axes[1][1].transAxes)
    for axis, column, label, title in (
            (axes[0][2], "stress_ratio", r"$-\sigma_{xy}/\sigma_{yy}$ (thin) and moving average",
             "(e) stress ratio series"),
            (axes[1][2], "coordination_deficit", "N(6-Z) (thin) and moving average",
             "(f) contact deficit series")):
        if series:
            plot_series(axis, series, runs, colours, column, label, title)
        else:
            axis.text(0.5, 0.5, "no series recorded", ha="center", transform=axis.transAxes)
    figure.suptitle("Speed against error (bench/accuracy.md): reference bicrystal relaxed once at "
                    "dt$_0$/2, sheared at every dt")
    figure.tight_layout()
    for suffix in ("png", "pdf"):
        figure.savefig(directory / f"accuracy.{suffix}", dpi=130)


if __name__ == "__main__":
    main()
