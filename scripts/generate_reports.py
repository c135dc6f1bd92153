#!/usr/bin/env python3
"""Regenerates every number of docs/reproduction.md, docs/time-step-audit.md and the step-accuracy
part of docs/performance.md from committed data: the reduced tables under bench/results/, the
step-accuracy runs, the campaign files, `orowan claims` and `orowan plan`.

A page holds prose and generated blocks,
    <!-- generated: NAME -->
    ...
    <!-- end generated -->
and only the blocks hold numbers. This script rewrites each block from its generator below;
with --check it rewrites nothing and exits 1 if a committed page differs from what it would
write (the test `docs_generated_current` runs that).

Usage: generate_reports.py [--check] [--orowan BUILD/orowan] [--figures]
"""
import argparse
import csv
import functools
import importlib.util
import io
import itertools
import math
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "bench", "results")
BLOCK = re.compile(r"(<!-- generated: (?P<name>[\w-]+) -->\n)(?P<body>.*?)(<!-- end generated -->)",
                   re.S)

# The tables the study's claims are evaluated on (label, path under bench/results/); a table
# not yet committed is left out and the claims that need it say "untested".
CLAIM_TABLES = [
    ("slice", "paper-slice/paper-slice.reduced.csv"),
    ("sizes", "paper-sizes/paper-sizes.reduced.csv"),
    ("sizes-w50", "paper-sizes/paper-sizes.w50.reduced.csv"),
    ("low-rate", "paper-sizes/paper-low-rate.reduced.csv"),
    ("low-rate-w50", "paper-sizes/paper-low-rate.w50.reduced.csv"),
]
AUDIT_TABLES = [
    ("study", "spin-audit/spin-audit-study.reduced.csv"),
    ("stable", "spin-audit/spin-audit-stable.reduced.csv"),
    ("half", "spin-audit/spin-audit-half.reduced.csv"),
    ("low-rate-study", "spin-audit/spin-audit-low-rate-study.reduced.csv"),
    ("low-rate-half", "spin-audit/spin-audit-low-rate-half.reduced.csv"),
]


def read_table(relative):
    """Rows of a committed CSV as dicts; every row must have the header's field count."""
    path = os.path.join(RESULTS, relative)
    with open(path, newline="") as handle:
        reader = csv.reader(handle)
        header = next(reader)
        rows = []
        for line, fields in enumerate(reader, start=2):
            if len(fields) != len(header):
                sys.exit(f"{path}:{line}: {len(fields)} fields, expected {len(header)}")
            rows.append(dict(zip(header, fields)))
    return rows


def present(tables):
    return [(label, rel) for label, rel in tables if os.path.exists(os.path.join(RESULTS, rel))]


def run(command):
    # `orowan plan`'s costs use the speed of the kernel path that would run: the baseline path
    # (every x86-64-v3 CPU has it) makes the page the same on every machine.
    environment = dict(os.environ, OROWAN_KERNEL_PATH="v3")
    return subprocess.run(command, check=True, capture_output=True, text=True, cwd=ROOT,
                          env=environment)


def number(row, key):
    return float(row[key]) if row[key] not in ("", "nan") else float("nan")


def read_campaign(path):
    """A campaign file (path from the repository's root) as YAML data."""
    import yaml  # python3-yaml, a dependency of the figure tools
    with open(os.path.join(ROOT, path)) as handle:
        return yaml.safe_load(handle)


def study_time_step():
    """dt_0, the study's step (campaigns/paper.yaml): the unit of every dt / dt_0 column."""
    return float(read_campaign("campaigns/paper.yaml")["time_step"])


def size(row):
    return f"({row['N_x']},{row['N_y']})"


class Generators:
    def __init__(self, orowan, figures):
        self.orowan = orowan
        self.figures = figures

    # --- docs/reproduction.md -------------------------------------------------------------

    def claim_tables(self):
        lines = ["| label | table | shear runs | numerically valid | one measured dislocation "
                 "| sizes | window |", "|---|---|---|---|---|---|---|"]
        for label, rel in present(CLAIM_TABLES):
            rows = read_table(rel)
            valid = sum(r["numerically_valid"] == "1" for r in rows)
            single = sum(r["measured_single_dislocation"] == "1" for r in rows)
            sizes = " ".join(sorted({size(r) for r in rows}))
            windows = " ".join(sorted({r.get("window_fraction") or
                                       f"{round(int(r['window_records']) / int(r['records']), 2):g}"
                                       for r in rows}))
            lines.append(f"| {label} | `bench/results/{rel}` | {len(rows)} | {valid} | {single} "
                         f"| {sizes} | {windows} |")
        missing = [f"`{rel}`" for label, rel in CLAIM_TABLES if (label, rel) not in present(CLAIM_TABLES)]
        if missing:
            lines.append("")
            lines.append("Not committed yet (the claims that need them are untested): "
                         + ", ".join(missing) + ".")
        return "\n".join(lines) + "\n"

    def claims_block(self, claims_file, tables):
        """`orowan claims` on the committed tables: the command, then its verdict table."""
        arguments = [f"{label}={os.path.join('bench/results', rel)}" for label, rel in present(tables)]
        out = run([self.orowan, "claims", claims_file, *arguments]).stdout
        return f"`orowan claims {claims_file} {' '.join(arguments)}`:\n\n{out}"

    def claims(self):
        return self.claims_block("campaigns/paper.claims.yaml", CLAIM_TABLES)

    def plan_line(self, campaign):
        out = run([self.orowan, "plan", campaign]).stdout
        runs = re.search(r"^runs:\s+(.*)$", out, re.M).group(1)
        cost = (re.search(r"^(expected) cost:\s+([\d.]+) core-hours", out, re.M)
                or re.search(r"^(estimated) cost:\s+([\d.]+) core-hours", out, re.M))
        return runs, f"{cost.group(2)} core-hours {cost.group(1)}"

    def planned_shear_runs(self, campaign):
        """(size, alpha, rate, mu_p, e) of every shear run of a campaign file's grid."""
        grid = read_campaign(campaign)["grid"]
        products = grid if isinstance(grid, list) else [grid]
        runs = set()
        for p in products:
            for s, a, r, f, e in itertools.product(p["sizes"], p["alpha"], p["shear_rate"],
                                                    p["friction"], p["restitution"]):
                runs.add((f"({s[0]},{s[1]})", float(a), float(r), float(f), float(e)))
        return runs

    def campaigns(self):
        lines = ["| campaign | runs (`orowan plan`) | cost (`orowan plan`) | shear runs reduced "
                 "| not in the table |", "|---|---|---|---|---|"]
        for campaign, rel in [("campaigns/paper-slice.yaml", "paper-slice/paper-slice.reduced.csv"),
                              ("campaigns/paper-slice-full.yaml",
                               "paper-slice/paper-slice-full.reduced.csv"),
                              ("campaigns/paper-sizes.yaml", "paper-sizes/paper-sizes.reduced.csv"),
                              ("campaigns/paper-low-rate.yaml",
                               "paper-sizes/paper-low-rate.reduced.csv")]:
            runs, cost = self.plan_line(campaign)
            planned = self.planned_shear_runs(campaign)
            done = set()
            if os.path.exists(os.path.join(RESULTS, rel)):
                for r in read_table(rel):
                    done.add((size(r), float(r["alpha"]), float(r["shear_rate"]),
                              float(r["friction"]), float(r["restitution"])))
            missing = sorted(planned - done)
            missing_text = "; ".join(f"{s} alpha {a:g} rate {r:g} mu_p {f:g} e {e:g}"
                                     for s, a, r, f, e in missing) or "-"
            lines.append(f"| `{campaign}` | {runs} | {cost} | {len(planned & done)} of "
                         f"{len(planned)} | {missing_text} |")
        return "\n".join(lines) + "\n"

    def adaptive(self):
        adaptive = {(r["alpha"], r["shear_rate"], r["friction"], r["restitution"], size(r)): r
                    for r in read_table("paper-slice/paper-slice.reduced.csv")}
        lines = ["| run | adaptive mu_b (records) | full-length mu_b (records) "
                 "| difference in combined errors |", "|---|---|---|---|"]
        for full in read_table("paper-slice/paper-slice-full.reduced.csv"):
            key = (full["alpha"], full["shear_rate"], full["friction"], full["restitution"], size(full))
            a = adaptive[key]
            ma, ea, mf, ef = (number(a, "mu_b"), number(a, "mu_b_error"), number(full, "mu_b"),
                              number(full, "mu_b_error"))
            lines.append(f"| {size(full)} alpha {full['alpha']} rate {full['shear_rate']} /s "
                         f"| {ma:.5g} ± {ea:.2g} ({a['records']}) | {mf:.5g} ± {ef:.2g} "
                         f"({full['records']}) | {(ma - mf) / (ea ** 2 + ef ** 2) ** 0.5:+.2f} |")
        return "\n".join(lines) + "\n"

    def sizes_figure(self):
        """The collapse across sizes: mu_b against v_d/v_s and against I, every size."""
        rows = [r for label, rel in present(CLAIM_TABLES) if not label.endswith("w50")
                for r in read_table(rel)
                if r["friction"] == "0" and float(r["restitution"]) == 0.4
                and float(r["alpha"]) == 0.05 and r["numerically_valid"] == "1"]
        sizes = sorted({size(r) for r in rows})
        if self.figures:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
            figure, axes = plt.subplots(1, 2, figsize=(7.2, 3.2), sharey=True)
            markers = dict(zip(sizes, "osD^v<>"))
            for s in sizes:
                chosen = [r for r in rows if size(r) == s]
                for axis, key in zip(axes, ("v_d_over_v_s", "inertial_number")):
                    axis.errorbar([float(r[key]) for r in chosen], [float(r["mu_b"]) for r in chosen],
                                  yerr=[float(r["mu_b_error"]) for r in chosen], fmt=markers[s],
                                  markersize=5, capsize=2, linestyle="none", label=s)
            for axis, label in zip(axes, (r"$v_d/v_s$", r"$I$")):
                axis.set_xscale("log")
                axis.set_yscale("log")
                axis.set_xlabel(label)
            axes[0].set_ylabel(r"$\mu_b$")
            axes[0].legend(title=r"$(N_x, N_y)$", fontsize=7, title_fontsize=7, frameon=False)
            figure.suptitle(r"$\alpha$ 0.05, e 0.4, $\mu_p$ 0: every size", fontsize=9)
            figure.tight_layout()
            figure.savefig(os.path.join(ROOT, "docs", "figures", "sizes_collapse.png"), dpi=150)
        return (f"![mu_b against v_d/v_s and I, every size](figures/sizes_collapse.png)\n\n"
                f"Sizes in the figure: {', '.join(sizes)} ({len(rows)} runs).\n")

    # --- docs/time-step-audit.md ----------------------------------------------------------

    def audit_pairs(self, study_rel, reference_rel):
        key = lambda r: (size(r), float(r["alpha"]), float(r["shear_rate"]), float(r["friction"]))
        study = {key(r): r for r in read_table(study_rel)}
        reference = {key(r): r for r in read_table(reference_rel)}
        return [(k, study[k], reference[k]) for k in sorted(set(study) & set(reference))]

    @staticmethod
    def flagged_by(row):
        reason = row["validity_reason"]
        return "measures" if ("wall traction" in reason or "asymmetry" in reason
                              or "rotational" in reason) else "bound only"

    def audit_table(self, study_rel, stable_rel, half_rel):
        stable = {}
        if stable_rel:
            stable = {k: r for k, r, _ in self.audit_pairs(stable_rel, half_rel)}
        lines = ["| size | alpha | rate | mu_p | dt/dt_spin (study) | mu_b study |"
                 + (" mu_b stable |" if stable else "") + " mu_b half | bias of study dt "
                 "| in errors | v_d measured / v_d (study) | study verdict |"
                 + (" stable |" if stable else "") + " half |",
                 "|---" * (11 + 2 * bool(stable)) + "|"]
        verdict = lambda r: "valid" if r["numerically_valid"] == "1" else "**flagged**"
        for (s, alpha, rate, mu), st, h in self.audit_pairs(study_rel, half_rel):
            ms, es, mh, eh = (number(st, "mu_b"), number(st, "mu_b_error"), number(h, "mu_b"),
                              number(h, "mu_b_error"))
            bias = ms - mh
            cells = [s, f"{alpha:g}", f"{rate:g}", f"{mu:g}",
                     f"{number(st, 'time_step_over_spin_bound'):.2f}", f"{ms:.4g} ± {es:.1g}"]
            if stable:
                t = stable[(s, alpha, rate, mu)]
                cells.append(f"{number(t, 'mu_b'):.4g} ± {number(t, 'mu_b_error'):.1g}")
            cells += [f"{mh:.4g} ± {eh:.1g}", f"{100 * bias / mh:+.1f}%",
                      f"{bias / (es ** 2 + eh ** 2) ** 0.5:+.0f}",
                      f"{number(st, 'v_d_measured_over_orowan'):.3g}",
                      f"{verdict(st)}" + (f" ({self.flagged_by(st)})" if verdict(st) != "valid" else "")]
            if stable:
                cells.append(verdict(stable[(s, alpha, rate, mu)]))
            cells.append(verdict(h))
            lines.append("| " + " | ".join(cells) + " |")
        return "\n".join(lines) + "\n"

    def audit_high_rate_table(self):
        return self.audit_table("spin-audit/spin-audit-study.reduced.csv",
                                "spin-audit/spin-audit-stable.reduced.csv",
                                "spin-audit/spin-audit-half.reduced.csv")

    def audit_low_rate_table(self):
        study, half = ("spin-audit/spin-audit-low-rate-study.reduced.csv",
                       "spin-audit/spin-audit-low-rate-half.reduced.csv")
        if not (os.path.exists(os.path.join(RESULTS, study)) and os.path.exists(os.path.join(RESULTS, half))):
            return "Not committed yet: the low-rate tables (`scripts/spin-audit low-rate`).\n"
        return self.audit_table(study, None, half)

    def audit_summary(self):
        pairs = self.audit_pairs("spin-audit/spin-audit-study.reduced.csv",
                                 "spin-audit/spin-audit-half.reduced.csv")
        stable = self.audit_pairs("spin-audit/spin-audit-stable.reduced.csv",
                                  "spin-audit/spin-audit-half.reduced.csv")
        flagged = [st for _, st, _ in pairs if st["numerically_valid"] != "1"]
        by_measures = sum(self.flagged_by(r) == "measures" for r in flagged)
        lines = [f"- At the study's step {len(flagged)} of {len(pairs)} runs are flagged: "
                 f"{by_measures} by their measures (wall traction, stress asymmetry or spin energy), "
                 f"{len(flagged) - by_measures} by the bound alone. At the stable policy "
                 f"{sum(t['numerically_valid'] == '1' for _, t, _ in stable)} of {len(stable)} and at "
                 f"half of it {sum(h['numerically_valid'] == '1' for _, _, h in pairs)} of "
                 f"{len(pairs)} are valid."]
        bound_only = [k for k, st, _ in pairs if st["numerically_valid"] != "1"
                      and self.flagged_by(st) == "bound only"]
        if bound_only:
            worst = max(abs(number(st, "mu_b") / number(h, "mu_b") - 1) for k, st, h in pairs
                        if k in bound_only)
            lines.append(f"- The runs flagged by the bound alone differ from the reference by at "
                         f"most {100 * worst:.2g}% of mu_b.")
        for mu in sorted({k[3] for k, _, _ in pairs}):
            biases = [100 * (number(st, "mu_b") / number(h, "mu_b") - 1) for k, st, h in pairs if k[3] == mu]
            high = sum(b > 0 for b in biases)
            lines.append(f"- mu_p {mu:g}: bias of the study's step {min(biases):+.3g}% ... "
                         f"{max(biases):+.3g}% over {len(biases)} cells, positive in {high}.")
        for mu in sorted({k[3] for k, _, _ in pairs if k[3] >= 1e-2}):
            glide = [number(st, "v_d_measured_over_orowan") for k, st, _ in pairs
                     if k[3] == mu and k[1] >= 0.07 and st["numerically_valid"] != "1"]
            if glide:
                lines.append(f"- The measured glide at the study's step, flagged runs at mu_p {mu:g}, "
                             f"alpha >= 0.07: v_d measured / v_d = {min(glide):.5g} ... "
                             f"{max(glide):.5g} ({len(glide)} runs).")
        for label, keep in (("mu_p <= 0.1", lambda k: k[3] <= 0.1), ("mu_p 0.3", lambda k: k[3] == 0.3)):
            differences = [abs(number(t, "mu_b") / number(h, "mu_b") - 1) for k, t, h in stable if keep(k)]
            if differences:
                lines.append(f"- Stable policy against half of it, {label}: |difference| "
                             f"{100 * min(differences):.2g}% ... {100 * max(differences):.2g}% of mu_b "
                             f"({len(differences)} cells).")
        return "\n".join(lines) + "\n"

    def audit_claims(self):
        return self.claims_block("campaigns/spin-audit/audit.claims.yaml", AUDIT_TABLES)

    def affected(self):
        out = run([self.orowan, "plan", "campaigns/paper.yaml"])
        warning = out.stderr
        total_affected = int(re.search(r"(\d+) frictional shear runs with time_step > dt_spin", warning).group(1))
        groups = re.findall(r"alpha ([\d.]+) e ([\d.]+): (\d+) runs, dt_spin ([\d.e+-]+) s", warning)
        planned = self.planned_shear_runs("campaigns/paper.yaml")
        frictional = sum(1 for r in planned if r[3] > 0)
        rates = sorted({r[2] for r in planned})
        measured_rates = sorted({float(r["shear_rate"]) for label, rel in present(AUDIT_TABLES)
                                 if label.endswith("study") for r in read_table(rel)})
        lines = [f"- `orowan plan campaigns/paper.yaml`: {total_affected} frictional shear runs above "
                 f"dt_spin, {100 * total_affected / len(planned):.3g}% of its {len(planned)} shear runs "
                 f"and {100 * total_affected / frictional:.4g}% of its {frictional} frictional ones:"]
        for alpha, e, count, bound in groups:
            lines.append(f"  alpha {alpha}, e {e}: {count} runs, dt_spin {float(bound):.3g} s.")
        extrapolated = [r for r in rates if r not in measured_rates]
        lines.append(f"- Rates measured by the audits: {', '.join(f'{r:g}' for r in measured_rates)} /s "
                     f"of the study's {len(rates)}; the bias at the other "
                     f"{len(extrapolated)} ({', '.join(f'{r:g}' for r in extrapolated)} /s) is "
                     f"extrapolated from them, as are mu_p 1e-4 (not run) and the sizes not audited.")
        return "\n".join(lines) + "\n"

    def audit_costs(self):
        lines = []
        for campaign in ("campaigns/paper.yaml", "campaigns/paper-stable.yaml"):
            out = run([self.orowan, "plan", campaign]).stdout
            estimated = re.search(r"^estimated cost:\s+([\d.]+) core-hours", out, re.M).group(1)
            lines.append(f"- `orowan plan {campaign}`: {estimated} core-hours at full length.")
        costs = {}
        for path in ("v3", "v4"):  # the cost model's speeds of each path, on any machine
            out = run([self.orowan, "plan", "campaigns/paper-fast.yaml", "--kernel-path", path]).stdout
            costs[path] = [re.search(rf"^{kind} cost:\s+([\d.]+) core-hours", out, re.M).group(1)
                           for kind in ("estimated", "expected")]
        lines.append(f"- `orowan plan campaigns/paper-fast.yaml` (the same grid and simulated times at "
                     f"up to 1.25 dt_0, adaptive stopping at 5%): {costs['v3'][0]} core-hours at full "
                     f"length, {costs['v3'][1]} expected; on the AVX-512 path (`--kernel-path v4`) "
                     f"{costs['v4'][0]} and {costs['v4'][1]}.")
        for campaign in ("campaigns/spin-audit/study.yaml", "campaigns/spin-audit/stable.yaml",
                         "campaigns/spin-audit/half.yaml", "campaigns/spin-audit/low-rate-study.yaml",
                         "campaigns/spin-audit/low-rate-half.yaml"):
            runs, cost = self.plan_line(campaign)
            lines.append(f"- `orowan plan {campaign}`: {runs}, {cost}.")
        return "\n".join(lines) + "\n"

    # The step-accuracy runs of docs/performance.md ("A larger step where the bounds allow it"),
    # bench/results/step-accuracy/: the table as bench/damping_accuracy_table.py prints it.
    @functools.cached_property
    def accuracy_table(self):
        """bench/damping_accuracy_table.py as a module (its table format and cell columns)."""
        path = os.path.join(ROOT, "bench", "damping_accuracy_table.py")
        spec = importlib.util.spec_from_file_location("damping_accuracy_table", path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        return module

    def step_accuracy_rows(self, name):
        import pandas  # python3-pandas, as the table script
        return pandas.read_csv(os.path.join(RESULTS, "step-accuracy", name))

    def step_accuracy_markdown(self, name):
        rows = self.step_accuracy_rows(name)
        return "\n".join(self.accuracy_table.markdown_table(rows)) + "\n"

    def step_accuracy_table(self):
        return self.step_accuracy_markdown("step_accuracy.csv")

    def step_accuracy_long_table(self):
        return self.step_accuracy_markdown("step_accuracy_long.csv")

    def step_accuracy_verdict(self):
        """The cap the runs allow, by the rule stated on the page, against paper-fast's."""
        rows = self.step_accuracy_rows("step_accuracy.csv")
        tested = rows[rows.variant != self.accuracy_table.REFERENCE]
        cell = self.accuracy_table.CELL
        judged, stick_slip = tested[tested.friction <= 0.1], tested[tested.friction > 0.1]
        lines = [f"- Rule: in every cell with mu_p <= 0.1 ({len(judged.groupby(cell))} cells, "
                 f"{len(judged)} runs besides their references) that rejects a step, the cap is at "
                 f"most the largest step accepted below the cell's smallest rejected one."]
        limits = []
        for key, runs in judged.groupby(cell):
            rejected = runs[runs.accepted == 0]
            if rejected.empty:
                continue
            first = rejected.dt_over_dt0.min()
            below = runs[(runs.accepted == 1) & (runs.dt_over_dt0 < first)].dt_over_dt0
            limit = below.max() if not below.empty else 0.0
            limits.append(limit)
            size, alpha, e, mu, rate = f"({key[0]},{key[1]})", key[2], key[3], key[4], key[5]
            lines.append(f"- {size}, alpha {alpha:g}, e {e:g}, mu_p {mu:g}, {rate:g} /s: rejected "
                         f"from {first:.2f} dt_0, accepted up to {limit:.2f} dt_0.")
        cap = min(limits) if limits else judged.dt_over_dt0.max()
        fast_max = (float(read_campaign("campaigns/paper-fast.yaml")["time_step"]["max"])
                    / study_time_step())
        lines.append(f"- The runs allow a cap of {cap:.2f} dt_0; `campaigns/paper-fast.yaml` caps "
                     f"at {fast_max:.2f} dt_0: "
                     + ("within it." if fast_max <= cap + 1e-9 else "**beyond it**."))
        rejected_stick_slip = stick_slip[stick_slip.accepted == 0]
        lines.append(f"- mu_p > 0.1 (not judged by the rule): {len(rejected_stick_slip)} of "
                     f"{len(stick_slip)} runs rejected, from "
                     f"{rejected_stick_slip.dt_over_dt0.min():.2f} dt_0 on (the study's step is "
                     f"1.00 dt_0).")
        return "\n".join(lines) + "\n"

    # paper-fast on the study's cells (docs/performance.md, "paper-fast on the study's cells"):
    # campaigns/paper-slice.yaml's 32 runs with paper-fast's step and protocol, against the
    # committed slice at the study's step, run by run and claim by claim.
    FAST_SLICE = "paper-fast-slice/paper-fast-slice.reduced.csv"
    SLICE = "paper-slice/paper-slice.reduced.csv"
    CELL = ("N_x", "N_y", "alpha", "shear_rate", "friction", "restitution")

    def fast_slice_pairs(self):
        cell = lambda row: tuple(row[k] for k in self.CELL)
        study = {cell(r): r for r in read_table(self.SLICE)}
        return [(study[cell(r)], r) for r in read_table(self.FAST_SLICE) if cell(r) in study]

    def fast_slice_missing(self):
        """The note a block prints while paper-fast's slice table is not committed, else None."""
        if os.path.exists(os.path.join(RESULTS, self.FAST_SLICE)):
            return None
        return f"`bench/results/{self.FAST_SLICE}` is not committed yet.\n"

    @staticmethod
    def one_dislocation(row):
        return row["numerically_valid"] == "1" and row["measured_single_dislocation"] == "1"

    @staticmethod
    def within_rule(study, fast):
        """|mu_b(fast) - mu_b(study)| <= max(2 combined errors, 0.3% of the study's), the rule of
        the step-accuracy runs."""
        difference = number(fast, "mu_b") - number(study, "mu_b")
        error = math.hypot(number(fast, "mu_b_error"), number(study, "mu_b_error"))
        tolerance = max(2.0 * error, 0.003 * abs(number(study, "mu_b")))
        return difference, error, abs(difference) <= tolerance

    def fast_slice_table(self):
        if self.fast_slice_missing():
            return self.fast_slice_missing()
        dt0 = study_time_step()
        lines = ["| alpha | rate [1/s] | mu_p | e | dt / dt_0 | mu_b at dt_0 | mu_b paper-fast "
                 "| difference | in errors | one dislocation (dt_0, fast) "
                 "| N(6-Z) alpha^1.5 (dt_0, fast) | verdict |",
                 "|---|---|---|---|---|---|---|---|---|---|---|---|"]
        pairs = sorted(self.fast_slice_pairs(),
                       key=lambda p: tuple(float(p[1][k]) for k in self.CELL))
        judged = within = 0
        for study, fast in pairs:
            difference, error, inside = self.within_rule(study, fast)
            if not self.one_dislocation(study):
                verdict = "not judged (dt_0 run)"
            else:
                judged += 1
                ok = inside and self.one_dislocation(fast)
                within += ok
                verdict = "within" if ok else "**outside**"
            mu = lambda r: f"{number(r, 'mu_b'):.4g} ± {number(r, 'mu_b_error'):.2g}"
            flag = lambda r: "yes" if self.one_dislocation(r) else "no"
            lines.append(
                f"| {fast['alpha']} | {fast['shear_rate']} | {float(fast['friction']):g} "
                f"| {fast['restitution']} | {number(fast, 'time_step') / dt0:.3f} | {mu(study)} "
                f"| {mu(fast)} | {100 * difference / number(study, 'mu_b'):+.2f}% "
                f"| {difference / error:+.1f} | {flag(study)}, {flag(fast)} "
                f"| {number(study, 'scaled_deficit'):.3f}, {number(fast, 'scaled_deficit'):.3f} "
                f"| {verdict} |")
        lines.append("")
        lines.append(f"{within} of the {judged} runs whose dt_0 run is valid with one measured "
                     f"dislocation are within the rule at paper-fast's step; "
                     f"{len(pairs) - judged} of {len(pairs)} are not judged.")
        return "\n".join(lines) + "\n"

    def fast_slice_claims(self):
        """The study's claims on the slice at dt_0 and on paper-fast's slice: the same verdicts?"""
        if self.fast_slice_missing():
            return self.fast_slice_missing()
        verdicts = {}
        for label, rel in (("dt_0", self.SLICE), ("paper-fast", self.FAST_SLICE)):
            out = run([self.orowan, "claims", "campaigns/paper.claims.yaml",
                       f"slice={os.path.join('bench/results', rel)}", "--format", "csv"]).stdout
            for row in csv.DictReader(io.StringIO(out)):
                if row["verdict"] != "untested":
                    verdicts.setdefault(row["id"], {})[label] = row
        lines = ["| claim | at dt_0 | paper-fast |", "|---|---|---|"]
        same = 0
        for claim, by in verdicts.items():
            cells = [f"{by[k]['verdict']} ({by[k]['measured']})" if k in by else "untested"
                     for k in ("dt_0", "paper-fast")]
            same += len(by) == 2 and by["dt_0"]["verdict"] == by["paper-fast"]["verdict"]
            lines.append(f"| {claim} | {cells[0]} | {cells[1]} |")
        lines.append("")
        lines.append(f"`orowan claims campaigns/paper.claims.yaml slice=TABLE --format csv` on "
                     f"each table: {same} of {len(verdicts)} claims that the slice tests get the "
                     f"same verdict at both steps.")
        return "\n".join(lines) + "\n"


PAGES = {
    "docs/performance.md": {"step-accuracy-table": "step_accuracy_table",
                            "step-accuracy-long-table": "step_accuracy_long_table",
                            "step-accuracy-verdict": "step_accuracy_verdict",
                            "fast-slice-table": "fast_slice_table",
                            "fast-slice-claims": "fast_slice_claims"},
    "docs/reproduction.md": {"tables": "claim_tables", "campaigns": "campaigns",
                             "claims": "claims", "adaptive": "adaptive",
                             "sizes-figure": "sizes_figure"},
    "docs/time-step-audit.md": {"audit-table": "audit_high_rate_table",
                                "audit-summary": "audit_summary",
                                "audit-low-rate-table": "audit_low_rate_table",
                                "audit-claims": "audit_claims", "affected": "affected",
                                "audit-costs": "audit_costs"},
}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="write nothing; exit 1 if a page is not what this would write")
    parser.add_argument("--orowan", default=os.path.join(ROOT, "build", "orowan"))
    parser.add_argument("--figures", action="store_true", help="also redraw the generated figures")
    arguments = parser.parse_args()
    generators = Generators(os.path.abspath(arguments.orowan), arguments.figures and not arguments.check)
    stale = []
    for page, blocks in PAGES.items():
        path = os.path.join(ROOT, page)
        with open(path) as handle:
            text = handle.read()
        names = [m.group("name") for m in BLOCK.finditer(text)]
        unknown = [n for n in names if n not in blocks]
        if unknown:
            sys.exit(f"{page}: unknown generated block(s) {unknown}; known: {sorted(blocks)}")
        new = BLOCK.sub(lambda m: m.group(1) + getattr(generators, blocks[m.group("name")])()
                        + m.group(4), text)
        if new != text:
            stale.append(page)
            if not arguments.check:
                with open(path, "w") as handle:
                    handle.write(new)
    if arguments.check and stale:
        print("not current (run scripts/generate_reports.py): " + ", ".join(stale))
        sys.exit(1)
    print("current: " + ", ".join(PAGES) if not stale else "rewrote: " + ", ".join(stale))


if __name__ == "__main__":
    main()
