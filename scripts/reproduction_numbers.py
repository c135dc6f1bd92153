#!/usr/bin/env python3
"""The numbers of docs/reproduction.md from the reduced paper slice.

Usage: reproduction_numbers.py SLICE.h5 SLICE.reduced.csv SLICE.report.txt [FULL.reduced.csv]
Prints, claim by claim, the slice's numbers (Markdown) that the report quotes: the plateau and
the range of I, the collapse qualities, the damping scaling, the rise towards v_d ~ v_s, the
friction slope, the adaptive-against-full comparison and the cost actually spent.
"""
import csv
import math
import sys

import h5py
import numpy


def rows(path):
    with open(path) as handle:
        table = list(csv.DictReader(handle))
    for r in table:
        for k, v in list(r.items()):
            try:
                r[k] = float(v)
            except ValueError:
                pass
    return table


def linear_fit(x, y, w=None):
    x, y = numpy.asarray(x), numpy.asarray(y)
    w = numpy.ones_like(x) if w is None else numpy.asarray(w)
    a = numpy.vstack([numpy.ones_like(x), x]).T * numpy.sqrt(w)[:, None]
    b = y * numpy.sqrt(w)
    coef, residual, *_ = numpy.linalg.lstsq(a, b, rcond=None)
    dof = max(len(x) - 2, 1)
    s2 = float(numpy.sum((a @ coef - b) ** 2)) / dof
    cov = s2 * numpy.linalg.inv(a.T @ a)
    return coef, numpy.sqrt(numpy.diag(cov))


def main():
    store, table_path, report_path = sys.argv[1:4]
    full_path = sys.argv[4] if len(sys.argv) > 4 else None
    table = rows(table_path)
    valid = [r for r in table if r["numerically_valid"] == 1]
    print(f"runs reduced: {len(table)}, numerically valid: {len(valid)}")
    for r in table:
        if r["numerically_valid"] != 1:
            print(f"  flagged: alpha {r['alpha']} rate {r['shear_rate']} mu_p {r['friction']} "
                  f"e {r['restitution']}: {r['validity_reason']}")

    print("\n## 1. plateau (mu_p = 0, e = 0.4) and I")
    sweep = [r for r in valid if r["friction"] == 0 and r["restitution"] == 0.4]
    for alpha in sorted({r["alpha"] for r in sweep}):
        line = [r for r in sweep if r["alpha"] == alpha]
        line.sort(key=lambda r: r["shear_rate"])
        text = ", ".join(f"{r['shear_rate']:g}: {r['mu_b']:.3g}±{r['mu_b_error']:.1g}" for r in line)
        print(f"  alpha {alpha}: mu_b by rate {text}")
    inertial = [r["inertial_number"] for r in sweep]
    print(f"  I from {min(inertial):.2g} to {max(inertial):.2g}")
    print(f"  v_d/v_s from {min(r['v_d_over_v_s'] for r in sweep):.3g} to "
          f"{max(r['v_d_over_v_s'] for r in sweep):.3g}")

    print("\n## 2. collapse (reducer report)")
    with open(report_path) as handle:
        for line in handle:
            if "v_d/v_s:" in line or line.strip().startswith("I:") or "Q =" in line:
                print("  " + line.rstrip())

    print("\n## 3. damping at alpha 0.05, mu_p 0: (mu_b - mu_0) / (kappa alpha^1/2 v_d/v_s)")
    damping = [r for r in valid if r["friction"] == 0 and r["alpha"] == 0.05 and r["shear_rate"] in (0.1, 1)]
    at_alpha = [r for r in sweep if r["alpha"] == 0.05]
    plateau = min(at_alpha, key=lambda r: r["shear_rate"])["mu_b"] if at_alpha else float("nan")
    for r in sorted(damping, key=lambda r: (r["shear_rate"], r["restitution"])):
        x = r["v_d_over_v_s"]
        linear = r["kappa"] * math.sqrt(r["alpha"]) * x
        print(f"  rate {r['shear_rate']:g} e {r['restitution']}: kappa {r['kappa']:.3f} mu_b "
              f"{r['mu_b']:.4g}±{r['mu_b_error']:.1g}, c_0 estimate {(r['mu_b'] - plateau) / linear:.3f}")

    print("\n## 4. towards v_d ~ v_s: mu_b and N(6-Z) alpha^1.5 at the fastest rates")
    for r in sorted(sweep, key=lambda r: -r["v_d_over_v_s"])[:8]:
        print(f"  alpha {r['alpha']} rate {r['shear_rate']:g}: v_d/v_s {r['v_d_over_v_s']:.3f} "
              f"mu_b {r['mu_b']:.4g} N(6-Z)a^1.5 {r['scaled_deficit']:.3f} "
              f"v_d_meas/v_d {r['v_d_measured_over_orowan']:.4f} disl {r['dislocations']:g}")

    print("\n## 5. friction at alpha 0.05, e 0.4, rate 0.1")
    friction = [r for r in valid if r["alpha"] == 0.05 and r["restitution"] == 0.4 and r["shear_rate"] == 0.1]
    friction.sort(key=lambda r: r["friction"])
    for r in friction:
        print(f"  mu_p {r['friction']:g}: mu_b {r['mu_b']:.4g}±{r['mu_b_error']:.1g} "
              f"single(measured) {int(r['measured_single_dislocation'])} ratio {r['v_d_measured_over_orowan']:.3f}")
    if len(friction) >= 3:
        x = [r["friction"] for r in friction]
        y = [r["mu_b"] for r in friction]
        (a, c), (da, dc) = linear_fit(x, y)
        print(f"  linear fit over all: mu_0 {a:.3g}±{da:.1g}, c {c:.3f}±{dc:.2f}")
        low = [r for r in friction if r["friction"] <= 0.1]
        if len(low) >= 3:
            (a, c), (da, dc) = linear_fit([r["friction"] for r in low], [r["mu_b"] for r in low])
            print(f"  linear fit mu_p <= 0.1: mu_0 {a:.3g}±{da:.1g}, c {c:.3f}±{dc:.2f}")
        for r in friction:
            if r["friction"] > 0:
                print(f"  secant slope (mu_b - mu_b(0))/mu_p at {r['friction']:g}: "
                      f"{(r['mu_b'] - friction[0]['mu_b']) / r['friction']:.3f}")

    print("\n## 6. empirical fit (reducer report)")
    with open(report_path) as handle:
        text = handle.read()
    start = text.find("Empirical fit")
    print("  " + text[start:start + 900].replace("\n", "\n  "))

    if full_path:
        print("\n## adaptive against full length")
        full = rows(full_path)
        for f in full:
            match = [r for r in table if r["alpha"] == f["alpha"] and r["shear_rate"] == f["shear_rate"]
                     and r["friction"] == f["friction"] and r["restitution"] == f["restitution"]]
            if not match:
                continue
            a = match[0]
            combined = math.hypot(a["mu_b_error"], f["mu_b_error"])
            print(f"  rate {f['shear_rate']:g}: adaptive {a['mu_b']:.5g}±{a['mu_b_error']:.2g} "
                  f"({a['records']:.0f} records), full {f['mu_b']:.5g}±{f['mu_b_error']:.2g} "
                  f"({f['records']:.0f} records): difference {(a['mu_b'] - f['mu_b']) / combined:+.2f} errors")

    print("\n## cost")
    with h5py.File(store, "r") as h:
        runs = h["results/runs"]
        planned = runs["steps"][()] * runs["particle_count"][()]
        done = runs["steps_done"][()] * runs["particle_count"][()]
        wall = h["provenance/runs/wall_seconds"][()]
        kind = runs["kind"][()]
        print(f"  particle-steps planned {planned.sum():.3g}, done {done.sum():.3g}: "
              f"{100 * (1 - done.sum() / planned.sum()):.1f}% saved by adaptive stopping")
        print(f"  core-hours spent (sum of run wall times): {wall.sum() / 3600:.2f}")
        stopped = runs["stop_reason"][()]
        converged = sum(1 for s, k in zip(stopped, kind) if k == 1 and s.startswith(b"converged"))
        print(f"  shear runs stopped early: {converged} of {int((kind == 1).sum())}")
        if "provenance" in h and "orowan_version" in h["provenance"].attrs:
            print(f"  build: {h['provenance'].attrs['orowan_version']}")
        for key, value in h["provenance"].attrs.items():
            print(f"  provenance {key}: {value}")


if __name__ == "__main__":
    main()
