#!/usr/bin/env python3
"""The time-step audit table and figure (docs/time-step-audit.md) from the reduced CSV files
of campaigns/spin-audit/{study,stable,half}.yaml.

Usage: spin_audit_table.py DIR [--figure PATH]   (DIR holds spin-audit-<variant>.reduced.csv)
Prints a Markdown table: per cell, mu_b at the study's dt, at the stable policy's and at half of
it; the bias of the study's dt against the half step, in percent and in combined standard
errors; the verdict of each run. The half step is the reference: its dt is 0.45 dt_spin.
"""
import argparse
import csv
import math
import os

VARIANTS = ("study", "stable", "half")


def read(directory, variant):
    path = os.path.join(directory, f"spin-audit-{variant}.reduced.csv")
    with open(path) as handle:
        rows = list(csv.DictReader(handle))
    key = lambda r: (int(r["N_x"]), int(r["N_y"]), float(r["alpha"]), float(r["shear_rate"]),
                     float(r["friction"]))
    return {key(r): r for r in rows}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("directory")
    parser.add_argument("--figure", help="write the bias figure (PNG and PDF) here")
    arguments = parser.parse_args()
    tables = {v: read(arguments.directory, v) for v in VARIANTS}
    cells = sorted(set.intersection(*(set(t) for t in tables.values())))
    print("| size | alpha | rate | mu_p | dt/dt_spin (study) | mu_b study | mu_b stable | mu_b half "
          "| bias of study dt | in errors | study verdict | stable | half |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    points = []
    for cell in cells:
        s, t, h = (tables[v][cell] for v in VARIANTS)
        mu = {v: float(tables[v][cell]["mu_b"]) for v in VARIANTS}
        err = {v: float(tables[v][cell]["mu_b_error"]) for v in VARIANTS}
        bias = mu["study"] - mu["half"]
        combined = math.hypot(err["study"], err["half"])
        percent = 100.0 * bias / mu["half"]
        sigmas = bias / combined if combined > 0 else float("inf")
        verdict = lambda r: "valid" if r["numerically_valid"] == "1" else "**flagged**"
        reason = s["validity_reason"]
        measures = "measures" if ("wall traction" in reason or "asymmetry" in reason
                                  or "rotational" in reason) else "bound only"
        print(f"| ({cell[0]},{cell[1]}) | {cell[2]:g} | {cell[3]:g} | {cell[4]:g} "
              f"| {float(s['time_step_over_spin_bound']):.2f} "
              f"| {mu['study']:.4g} ± {err['study']:.1g} | {mu['stable']:.4g} ± {err['stable']:.1g} "
              f"| {mu['half']:.4g} ± {err['half']:.1g} | {percent:+.1f}% | {sigmas:+.0f} "
              f"| {verdict(s)} ({measures}) | {verdict(t)} | {verdict(h)} |")
        points.append((cell, percent, sigmas, measures))
    if arguments.figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        figure, axis = plt.subplots(figsize=(5.5, 3.6))
        colours = {0.05: "#1b9e77", 0.07: "#d95f02", 0.09: "#7570b3"}
        for (size, rows, alpha, rate, mu_p), percent, _, _ in points:
            marker = "o" if rate == 1 else "s"
            face = colours[alpha] if size == 50 else "none"
            axis.plot(mu_p, percent, marker, color=colours[alpha], markerfacecolor=face,
                      markersize=6 if size == 50 else 10)
        for alpha, colour in colours.items():
            axis.plot([], [], "o", color=colour, label=f"alpha {alpha:g}")
        axis.plot([], [], "o", color="grey", label="rate 1/s")
        axis.plot([], [], "s", color="grey", label="rate 3/s")
        axis.plot([], [], "o", color="grey", markerfacecolor="none", markersize=10,
                  label="(100,40)")
        axis.axhline(0.0, color="black", linewidth=0.8)
        axis.set_xscale("log")
        axis.set_xlabel(r"$\mu_p$")
        axis.set_ylabel(r"bias of $\mu_b$ at the study's dt (%)")
        axis.set_title(r"e = 0.2: $\mu_b$(8.9e-6 s) vs $\mu_b$(0.45 $dt_{spin}$)", fontsize=10)
        axis.legend(fontsize=7, frameon=False, ncol=2)
        figure.tight_layout()
        for extension in ("png", "pdf"):
            figure.savefig(f"{arguments.figure}.{extension}", dpi=200)


if __name__ == "__main__":
    main()
