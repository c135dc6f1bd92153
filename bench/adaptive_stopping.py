#!/usr/bin/python3
"""Adaptive stopping against fixed-length runs (results: bench/adaptive_stopping.md).

    adaptive_stopping.py fixed-campaign ADAPTIVE.yaml FIXED.yaml
        writes the same campaign without protocol.adaptive_stop, named NAME_fixed with store
        NAME_fixed.h5 (every shear run then takes all its shear_steps)
    adaptive_stopping.py compare FIXED.h5 ADAPTIVE.h5 FIXED.csv ADAPTIVE.csv
        FIXED.csv, ADAPTIVE.csv: `orowan reduce STORE --window W --csv FILE` of each store, with
        the window_fraction of the adaptive campaign. Prints, per shear run, where it stopped
        and mu_b early and full, and the totals: particle-steps saved, and the worst
        |mu_b(early) - mu_b(full)| / error(early). Exit 1 if the stores' grids differ.

mu_b and its error come from the reducer (the one implementation of the estimate); this script
only matches runs by their parameters, counts particle-steps (particle_count x steps_done, the
run table of docs/store.md) and compares. It also checks that each early-stopped series is the
first part of its full-length twin bit for bit (same kernel, same start: stopping early must not
change what was computed).
"""
import csv
import os
import re
import sys

os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")
import h5py  # noqa: E402
import numpy as np  # noqa: E402

PARAMETERS = ("N_x", "N_y", "alpha", "shear_rate", "friction", "restitution")


def fixed_campaign(adaptive_path, fixed_path):
    """The adaptive campaign's text without its adaptive_stop block, under a new name and store."""
    lines = open(adaptive_path).read().splitlines()
    kept, skipping = [], False
    for line in lines:
        if re.match(r"^\s+adaptive_stop:", line):
            skipping, indent = True, len(line) - len(line.lstrip())
            continue
        if skipping and line.strip() and len(line) - len(line.lstrip()) > indent:
            continue
        skipping = False
        kept.append(line)
    text = "\n".join(kept) + "\n"
    text = re.sub(r"^name: (\S+)", r"name: \1_fixed", text, count=1, flags=re.M)
    text = re.sub(r"^store: (\S+)\.h5", r"store: \1_fixed.h5", text, count=1, flags=re.M)
    with open(fixed_path, "w") as out:
        out.write(f"# Written by bench/adaptive_stopping.py from {adaptive_path}: fixed-length runs.\n")
        out.write(text)


def run_table(path):
    with h5py.File(path, "r") as store:
        runs = {name: column[()] for name, column in store["results/runs"].items()}
        series = {name: store["results/series"][name][()] for name in ("step", "sigma_xy", "sigma_yy")}
    relaxations = int(np.sum(runs["kind"] == 0))
    return runs, series, relaxations


def key_of(runs, row):
    return tuple(float(runs[name][row]) for name in PARAMETERS)


def reduced(path):
    with open(path) as file:
        return {row["id"]: row for row in csv.DictReader(file)}


def compare(fixed_store, adaptive_store, fixed_csv, adaptive_csv):
    fixed, fixed_series, fixed_relaxations = run_table(fixed_store)
    adaptive, adaptive_series, adaptive_relaxations = run_table(adaptive_store)
    fixed_reduced, adaptive_reduced = reduced(fixed_csv), reduced(adaptive_csv)
    fixed_rows = {key_of(fixed, row): row for row in range(len(fixed["id"])) if fixed["kind"][row] == 1}

    def particle_steps(runs, rows):
        return float(sum(int(runs["particle_count"][r]) * int(runs["steps_done"][r]) for r in rows))

    header = ("rate", "mu_p", "stop", "strain", "steps", "mu_b early", "err early",
              "mu_b full", "err full", "|diff|/err")
    print(("{:>6} {:>5} {:>9} {:>7} {:>8} {:>11} {:>9} {:>11} {:>9} {:>10}").format(*header))
    worst, problems, shear_rows, twins = 0.0, [], [], []
    for row in range(len(adaptive["id"])):
        if adaptive["kind"][row] != 1:
            continue
        key = key_of(adaptive, row)
        if key not in fixed_rows:
            problems.append(f"no full-length twin for {dict(zip(PARAMETERS, key))}")
            continue
        twin = fixed_rows[key]
        shear_rows.append(row)
        twins.append(twin)
        early = adaptive_reduced[adaptive["id"][row].decode()]
        full = fixed_reduced[fixed["id"][twin].decode()]
        mu_early, error_early = float(early["mu_b"]), float(early["mu_b_error"])
        mu_full, error_full = float(full["mu_b"]), float(full["mu_b_error"])
        ratio = abs(mu_early - mu_full) / error_early
        worst = max(worst, ratio)
        length = int(adaptive["series_length"][row])
        for name in ("step", "sigma_xy", "sigma_yy"):
            a = adaptive_series[name][row - adaptive_relaxations, :length]
            f = fixed_series[name][twin - fixed_relaxations, :length]
            if a.tobytes() != f.tobytes():
                problems.append(f"run {adaptive['id'][row].decode()}: {name} differs from the "
                                "first records of its full-length twin")
        print(("{:6g} {:5g} {:>9} {:7.3g} {:8d} {:11.5g} {:9.2g} {:11.5g} {:9.2g} {:10.2f}").format(
            key[3], key[4], adaptive["stop_reason"][row].decode(), float(adaptive["stop_strain"][row]),
            int(adaptive["steps_done"][row]), mu_early, error_early, mu_full, error_full, ratio))

    relaxation_rows = lambda runs: [r for r in range(len(runs["id"])) if runs["kind"][r] == 0]
    shear_adaptive = particle_steps(adaptive, shear_rows)
    shear_fixed = particle_steps(fixed, twins)
    total_adaptive = shear_adaptive + particle_steps(adaptive, relaxation_rows(adaptive))
    total_fixed = shear_fixed + particle_steps(fixed, relaxation_rows(fixed))
    stopped = sum(adaptive["stop_reason"][r] == b"converged" for r in shear_rows)
    print(f"shear runs: {len(shear_rows)}, stopped early (converged): {stopped}")
    print(f"particle-steps, shear runs: adaptive {shear_adaptive:.4g}, fixed {shear_fixed:.4g}: "
          f"saved {1 - shear_adaptive / shear_fixed:.1%}")
    print(f"particle-steps, with the relaxation: adaptive {total_adaptive:.4g}, fixed "
          f"{total_fixed:.4g}: saved {1 - total_adaptive / total_fixed:.1%}")
    print(f"worst |mu_b(early) - mu_b(full)| / error(early): {worst:.2f}")
    for problem in problems:
        print("PROBLEM:", problem)
    return 1 if problems else 0


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "fixed-campaign":
        fixed_campaign(sys.argv[2], sys.argv[3])
        return 0
    if len(sys.argv) == 6 and sys.argv[1] == "compare":
        return compare(*sys.argv[2:])
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main())
