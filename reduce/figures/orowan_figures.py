#!/usr/bin/python3
"""The study's figures from a reduced orowan store (`orowan reduce STORE` runs this).

Usage: orowan_figures.py STORE --out DIRECTORY [--formats png,pdf]

Reads /results/reduced (the table and fit attributes written by `orowan reduce`),
/results/runs, /results/series and /results/final (or /results/relaxed) of STORE (schema:
docs/store.md; quantities: docs/reduce.md) and writes, in PNG and PDF:

  stress_strain                     stress ratio, shear stress, normal stress and N(6-Z) against
                                    strain for the rates of one size (the reference group)
  shear_stress_vs_rate              steady -sigma_xy against the shear rate
  deficit_vs_rate                   steady N(6-Z) against the shear rate
  friction_vs_velocity_ratio        mu_b against v_d/v_s
  scaled_deficit_vs_velocity_ratio  N(6-Z) alpha^{3/2} against v_d/v_s, with the regime threshold
  friction_vs_inertial_number       mu_b against I
  friction_and_damping              mu_b against v_d/v_s by mu_p and by e, and mu_b/alpha^{1/2}
                                    against kappa v_d/v_s
  plateau_fit                       mu_b against mu_p at the plateau fit's rate, with the fit
  empirical_fit                     mu_b - c_mu mu_p against the fitted rate variable
                                    c_0 kappa alpha^{1/2} v_d/v_s + c_1 (v_d/v_s)^3, with the fit
  configuration                     a configuration coloured by contact number: the dislocation
                                    core is where the contact number departs from 6

Unless a figure compares them, the panels show the reference group: mu_p = its smallest value and
e = the value closest to 0.4 (the study's), all alpha and sizes. A panel without data says so.
Needs /usr/bin/python3 with python3-matplotlib, python3-h5py and python3-numpy (Debian).
"""

import argparse
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

FIGURES = (
    "stress_strain",
    "shear_stress_vs_rate",
    "deficit_vs_rate",
    "friction_vs_velocity_ratio",
    "scaled_deficit_vs_velocity_ratio",
    "friction_vs_inertial_number",
    "friction_and_damping",
    "plateau_fit",
    "empirical_fit",
    "configuration",
)

SINGLE_COLUMN = 3.4  # inches, a journal column
DOUBLE_COLUMN = 7.0
MARKERS = ("o", "s", "^", "D", "v", "P", "X", "<", ">", "h")
REFERENCE_RESTITUTION = 0.4  # the study's e


def paper_style():
    plt.rcParams.update({
        "font.family": "STIXGeneral",
        "mathtext.fontset": "stix",
        "font.size": 9,
        "axes.labelsize": 10,
        "axes.titlesize": 9,
        "legend.fontsize": 7.5,
        "legend.frameon": False,
        "xtick.direction": "in",
        "ytick.direction": "in",
        "xtick.top": True,
        "ytick.right": True,
        "xtick.minor.visible": True,
        "ytick.minor.visible": True,
        "lines.markersize": 4.5,
        "lines.linewidth": 1.0,
        "errorbar.capsize": 0,
        "savefig.bbox": "tight",
        "savefig.dpi": 200,
        "figure.dpi": 100,
    })


# --------------------------------------------------------------------------------------------
# Reading the store
# --------------------------------------------------------------------------------------------

def read_table(group):
    """A table group (equal-length 1-D columns) as a dict of numpy arrays; strings decoded."""
    table = {}
    for name, dataset in group.items():
        values = dataset[()]
        if values.dtype.kind == "S":
            values = values.astype(str)
        table[name] = values
    return table


class Store:
    def __init__(self, path):
        self.path = path
        self.file = h5py.File(path, "r", locking=False)
        if "results/reduced" not in self.file:
            raise SystemExit(f"{path}: no /results/reduced: run `orowan reduce {path}` first")
        group = self.file["results/reduced"]
        self.reduced = read_table(group)
        self.attributes = {k: (v.decode() if isinstance(v, bytes) else v)
                           for k, v in group.attrs.items()}
        self.runs = read_table(self.file["results/runs"])
        self.relaxation_count = int(np.sum(self.runs["kind"] == 0))
        self.count = len(self.reduced.get("id", []))

    def series(self, run_row, name):
        shear_row = int(run_row) - self.relaxation_count
        length = int(self.runs["series_length"][run_row])
        return self.file["results/series"][name][shear_row, :length]

    def attribute(self, name, default=np.nan):
        value = self.attributes.get(name, default)
        return value.item() if hasattr(value, "item") else value


# --------------------------------------------------------------------------------------------
# Helpers: selections, legends, empty panels
# --------------------------------------------------------------------------------------------

def scientific(value, error=None, digits=2):
    """Mathtext for value (+- error), e.g. 2.28\\times10^{-4} \\pm 1.9\\times10^{-6}."""
    def one(number, places):
        if not np.isfinite(number):
            return r"\mathrm{nan}"
        if number == 0:
            return "0"
        exponent = int(np.floor(np.log10(abs(number))))
        if -2 <= exponent <= 2:
            return f"{number:.{max(places - exponent, 0)}f}"
        return rf"{number / 10**exponent:.{places}f}\times10^{{{exponent}}}"
    text = one(value, digits)
    if error is not None:
        text += r" \pm " + one(error, 1)
    return text


def no_data(ax, message, title=None):
    """A panel without data says so instead of showing an empty frame."""
    ax.set_axis_off()
    if title:
        ax.set_title(title)
    ax.text(0.5, 0.5, "no data:\n" + message, transform=ax.transAxes, ha="center", va="center",
            fontsize=9, color="0.3", wrap=True,
            bbox=dict(boxstyle="round", facecolor="0.95", edgecolor="0.7"))


def closest(values, target):
    values = np.unique(values)
    return values[np.argmin(np.abs(values - target))] if values.size else np.nan


class Reference:
    """The reference group: smallest mu_p, e closest to the study's 0.4."""

    def __init__(self, table):
        self.friction = np.min(table["friction"]) if len(table["friction"]) else np.nan
        self.restitution = closest(table["restitution"], REFERENCE_RESTITUTION)

    def mask(self, table, friction=True, restitution=True):
        keep = np.ones(len(table["friction"]), dtype=bool)
        if friction:
            keep &= np.isclose(table["friction"], self.friction, rtol=0, atol=1e-15)
        if restitution:
            keep &= np.isclose(table["restitution"], self.restitution, rtol=0, atol=1e-12)
        return keep

    def label(self, friction=True, restitution=True):
        parts = []
        if friction:
            parts.append(rf"$\mu_p = {self.friction:g}$")
        if restitution:
            parts.append(rf"$e = {self.restitution:g}$")
        return ", ".join(parts)


def sizes_of(table):
    return sorted({(int(a), int(b)) for a, b in zip(table["N_x"], table["N_y"])})


def colours(count, cmap="viridis"):
    colour_map = plt.get_cmap(cmap)
    return [colour_map(0.85 * i / max(count - 1, 1)) for i in range(count)]


def by_alpha_and_size(ax, table, mask, x, y, yerr=None, xerr=None, open_mask=None):
    """Scatter coloured by alpha and marked by size; returns the legend handles."""
    alphas = sorted(np.unique(table["alpha"][mask]))
    sizes = sizes_of({k: v[mask] for k, v in table.items()})
    alpha_colours = dict(zip(alphas, colours(len(alphas))))
    for alpha in alphas:
        for s, size in enumerate(sizes):
            keep = (mask & np.isclose(table["alpha"], alpha) & (table["N_x"] == size[0])
                    & (table["N_y"] == size[1]))
            if open_mask is not None:
                groups = ((keep & ~open_mask, alpha_colours[alpha]), (keep & open_mask, "none"))
            else:
                groups = ((keep, alpha_colours[alpha]),)
            for subset, face in groups:
                if not np.any(subset):
                    continue
                order = np.argsort(x[subset])
                ax.errorbar(x[subset][order], y[subset][order],
                            yerr=None if yerr is None else yerr[subset][order],
                            xerr=None if xerr is None else xerr[subset][order],
                            marker=MARKERS[s % len(MARKERS)], linestyle="none",
                            color=alpha_colours[alpha], markerfacecolor=face, elinewidth=0.6)
    alpha_handles = [Line2D([], [], color=alpha_colours[a], marker="o", linestyle="none",
                            label=rf"$\alpha = {a:g}$") for a in alphas]
    size_handles = [Line2D([], [], color="0.3", marker=MARKERS[s % len(MARKERS)],
                           linestyle="none", markerfacecolor="none", label=f"({n},{m})")
                    for s, (n, m) in enumerate(sizes)]
    return alpha_handles, size_handles


def two_legends(ax, alpha_handles, size_handles, location_a="upper left",
                location_b="lower right"):
    first = ax.legend(handles=alpha_handles, loc=location_a, handletextpad=0.2)
    ax.add_artist(first)
    ax.legend(handles=size_handles, loc=location_b, handletextpad=0.2, title="size",
              title_fontsize=7.5)


def positive(*arrays):
    keep = np.ones(len(arrays[0]), dtype=bool)
    for values in arrays:
        keep &= np.isfinite(values) & (values > 0)
    return keep


def log_axes(ax, x=True, y=True):
    if x:
        ax.set_xscale("log")
    if y:
        ax.set_yscale("log")


# --------------------------------------------------------------------------------------------
# The figures
# --------------------------------------------------------------------------------------------

def stress_strain(store, reference):
    table = store.reduced
    fig, axes = plt.subplots(4, 1, figsize=(SINGLE_COLUMN, 6.4), sharex=True)
    mask = reference.mask(table) if store.count else np.zeros(0, dtype=bool)
    if not np.any(mask):
        for ax in axes:
            no_data(ax, "no reduced shear run")
        return fig
    # The size with the most rates, then its median alpha.
    sizes = sizes_of({k: v[mask] for k, v in table.items()})
    rate_counts = [len(np.unique(table["shear_rate"][mask & (table["N_x"] == n)
                                                     & (table["N_y"] == m)])) for n, m in sizes]
    size = sizes[int(np.argmax(rate_counts))]
    mask &= (table["N_x"] == size[0]) & (table["N_y"] == size[1])
    alpha = closest(table["alpha"][mask], np.median(table["alpha"][mask]))
    mask &= np.isclose(table["alpha"], alpha)
    rows = np.flatnonzero(mask)
    rows = rows[np.argsort(table["shear_rate"][rows])]
    line_colours = colours(len(rows), "plasma")
    labels = (r"$-\sigma_{xy}/\sigma_{yy}$", r"$-\sigma_{xy}$ (Pa)", r"$\sigma_{yy}$ (Pa)",
              r"$N(6-Z)$")
    log_strain = False
    for colour, row in zip(line_colours, rows):
        run_row = table["run_row"][row]
        strain = store.series(run_row, "strain")
        sigma_xy = store.series(run_row, "sigma_xy")
        sigma_yy = store.series(run_row, "sigma_yy")
        deficit = store.series(run_row, "coordination_deficit")
        with np.errstate(divide="ignore", invalid="ignore"):
            curves = (-sigma_xy / sigma_yy, -sigma_xy, sigma_yy, deficit)
        for ax, curve in zip(axes, curves):
            ax.plot(strain, curve, color=colour, linewidth=0.6,
                    label=rf"$\dot\gamma = {table['shear_rate'][row]:g}\,$s$^{{-1}}$")
        log_strain |= strain[-1] > 30 * np.min([store.series(table["run_row"][r], "strain")[-1]
                                                for r in rows])
    for ax, label in zip(axes, labels):
        ax.set_ylabel(label)
        values = np.concatenate([line.get_ydata() for line in ax.get_lines()])
        values = values[np.isfinite(values)]
        # Log where the study uses it: the friction and the deficit span decades over the rates.
        if values.size and np.mean(values > 0) > 0.9 and label != labels[2]:
            ax.set_yscale("log")
            ax.set_ylim(bottom=max(np.percentile(values[values > 0], 1) / 2, 1e-12))
    if log_strain:
        axes[-1].set_xscale("log")
    axes[-1].set_xlabel(r"strain $\gamma$")
    axes[0].set_title(rf"({size[0]},{size[1]}), $\alpha = {alpha:g}$, {reference.label()}")
    axes[0].legend(loc="best", ncol=2, fontsize=6.5)
    fig.align_ylabels(axes)
    return fig


def steady_against(store, reference, x_name, x_label, y_of, y_label, log_y=True, extra=None,
                   mask_extra=None, title_note=None):
    table = store.reduced
    fig, ax = plt.subplots(figsize=(SINGLE_COLUMN, 2.8))
    if not store.count:
        no_data(ax, "no reduced shear run")
        return fig
    x = table[x_name]
    y, yerr = y_of(table)
    mask = reference.mask(table) & positive(x) & np.isfinite(y)
    if log_y:
        mask &= positive(y)
    if mask_extra is not None:
        mask &= mask_extra
    if not np.any(mask):
        no_data(ax, f"no run with positive {x_label} and {y_label}\nin {reference.label()}")
        return fig
    handles = by_alpha_and_size(ax, table, mask, x, y, yerr=yerr)
    log_axes(ax, True, log_y)
    ax.set_xlabel(x_label)
    ax.set_ylabel(y_label)
    ax.set_title(reference.label())
    if extra is not None:
        extra(ax)
    if title_note is not None:
        ax.set_title(reference.label() + "; " + title_note)
    two_legends(ax, *handles)
    return fig


def collapse_note(store, name):
    quality = store.attribute(f"collapse_{name}_quality")
    if not np.isfinite(quality):
        return "collapse $Q$ not determined"
    return f"collapse $Q = {quality:.2f}$"


def friction_and_damping(store, reference):
    table = store.reduced
    fig, axes = plt.subplots(1, 3, figsize=(DOUBLE_COLUMN, 2.6))
    titles = ("(a) by $\\mu_p$", "(b) by $e$", "(c) damping")
    if not store.count:
        for ax, title in zip(axes, titles):
            no_data(ax, "no reduced shear run", title)
        return fig
    x = table["v_d_over_v_s"]
    mu = table["mu_b"]
    usable = positive(x, mu)

    def panel(ax, mask, key, symbol, cmap, x_values, y_values, x_label, y_label, title):
        values = sorted(np.unique(table[key][mask]))
        if not np.any(mask) or not values:
            no_data(ax, "no run with positive values", title)
            return
        if len(values) < 2 and key is not None:
            ax.text(0.03, 0.97, f"only one {symbol} in this campaign", transform=ax.transAxes,
                    va="top", fontsize=7, color="0.4")
        for colour, value in zip(colours(len(values), cmap), values):
            keep = mask & np.isclose(table[key], value, rtol=0, atol=1e-15)
            ax.errorbar(x_values[keep], y_values[keep], marker="o", linestyle="none",
                        color=colour, label=rf"${symbol} = {value:g}$")
        log_axes(ax)
        ax.set_xlabel(x_label)
        ax.set_ylabel(y_label)
        ax.set_title(title)
        ax.legend(loc="lower right")

    panel(axes[0], usable & reference.mask(table, friction=False), "friction", r"\mu_p", "viridis",
          x, mu, r"$v_d/v_s$", r"$\mu_b$", f"(a) by $\\mu_p$, {reference.label(friction=False)}")
    panel(axes[1], usable & reference.mask(table, restitution=False), "restitution", "e", "cividis",
          x, mu, r"$v_d/v_s$", r"$\mu_b$", f"(b) by $e$, {reference.label(restitution=False)}")
    scaled_x = table["kappa"] * x
    scaled_mu = mu / np.sqrt(table["alpha"])
    panel(axes[2], positive(scaled_x, scaled_mu) & reference.mask(table, restitution=False),
          "restitution", "e", "cividis", scaled_x, scaled_mu, r"$\kappa\, v_d/v_s$",
          r"$\mu_b/\alpha^{1/2}$", f"(c) damping, {reference.label(restitution=False)}")
    fig.tight_layout()
    return fig


def plateau_fit(store, reference):
    table = store.reduced
    fig, ax = plt.subplots(figsize=(SINGLE_COLUMN, 2.8))
    used = table["in_plateau_fit"].astype(bool) if store.count else np.zeros(0, dtype=bool)
    if not np.any(used):
        reason = store.attribute("plateau_reason", "") or "no run in the plateau subset"
        no_data(ax, f"plateau fit not made:\n{reason}")
        return fig
    friction = table["friction"][used]
    ax.errorbar(friction, table["mu_b"][used], yerr=table["mu_b_error"][used], marker="o",
                linestyle="none", color="C0", label="runs")
    mu_0 = store.attribute("plateau_mu_0")
    slope = store.attribute("plateau_c")
    smallest = np.min(friction[friction > 0], initial=1e-4)
    grid = np.concatenate([[0.0], np.geomspace(smallest / 10, np.max(friction), 200)])
    ax.plot(grid, mu_0 + slope * grid, color="C3",
            label=(rf"$\mu_0 = {scientific(mu_0, store.attribute('plateau_mu_0_error'))}$"
                   "\n" rf"$c = {scientific(slope, store.attribute('plateau_c_error'))}$"))
    ax.plot(grid, store.attribute("study_plateau_mu_0") + store.attribute("study_plateau_c") * grid,
            color="0.5", linestyle="--", label="study (400,40), $e = 0.4$")
    ax.set_xscale("symlog", linthresh=smallest / 10)
    ax.set_yscale("log")
    ax.set_xlabel(r"$\mu_p$")
    ax.set_ylabel(r"$\mu_b$")
    ax.set_title(store.attribute("plateau_subset", ""), fontsize=7)
    ax.legend(loc="upper left")
    return fig


def empirical_fit(store, reference):
    """(a) mu_b - c_mu mu_p against the fitted rate variable, on mu_0 + it; (b) measured against
    fitted mu_b for every run. Panel (a) leaves out runs whose friction term c_mu mu_p is more
    than half of mu_b: there the difference is a small remainder of two large numbers."""
    table = store.reduced
    fig, axes = plt.subplots(1, 2, figsize=(DOUBLE_COLUMN, 3.0))
    if not store.count or not int(store.attribute("empirical_converged", 0)):
        for ax in axes:
            no_data(ax, "empirical fit not made:\n" + str(store.attribute("empirical_status", "")))
        return fig
    c_mu = store.attribute("empirical_c_mu")
    mu_0 = store.attribute("empirical_mu_0")
    rate = table["empirical_rate_term"]
    mu = table["mu_b"]
    y = mu - c_mu * table["friction"]
    fitted = table["in_empirical_fit"].astype(bool)
    rate_dominated = c_mu * table["friction"] <= 0.5 * mu
    ax = axes[0]
    mask = positive(rate, y) & rate_dominated
    if not np.any(mask):
        no_data(ax, "no run whose rate term dominates its friction term")
    else:
        handles = by_alpha_and_size(ax, table, mask, rate, y, yerr=table["mu_b_error"],
                                    open_mask=~fitted)
        grid = np.geomspace(np.min(rate[mask]), np.max(rate[mask]), 200)
        ax.plot(grid, mu_0 + grid, color="k", linewidth=1.0)
        log_axes(ax)
        ax.set_xlabel(r"$c_0\,\kappa\,\alpha^{1/2}\,v_d/v_s + c_1\,(v_d/v_s)^3$")
        ax.set_ylabel(r"$\mu_b - c_\mu\,\mu_p$")
        ax.set_title(r"(a) runs with $c_\mu\mu_p \leq \mu_b/2$; line: $\mu_0 +$ rate term")
        two_legends(ax, *handles)
    ax = axes[1]
    prediction = table["empirical_mu_b"]
    mask = positive(prediction, mu)
    handles = by_alpha_and_size(ax, table, mask, prediction, mu, yerr=table["mu_b_error"],
                                open_mask=~fitted)
    limits = np.array([min(np.min(prediction[mask]), np.min(mu[mask])),
                       max(np.max(prediction[mask]), np.max(mu[mask]))])
    ax.plot(limits, limits, color="k", linewidth=1.0)
    names = ("mu_0", "c_mu", "c_0", "c_1")
    symbols = (r"\mu_0", r"c_\mu", r"c_0", r"c_1")
    lines = [rf"${s} = {scientific(store.attribute('empirical_' + n), store.attribute('empirical_' + n + '_error'))}$"
             f" ({store.attribute('study_' + n):g})" for n, s in zip(names, symbols)]
    lines.append(f"rms log residual {store.attribute('empirical_log_residual_rms'):.3f}")
    ax.text(0.97, 0.03, "\n".join(lines) + "\n(study in brackets)", transform=ax.transAxes,
            ha="right", va="bottom", fontsize=6.5)
    log_axes(ax)
    ax.set_xlabel(r"fitted $\mu_b$")
    ax.set_ylabel(r"$\mu_b$")
    ax.set_title("(b) all runs; open: outside the single-dislocation regime (not fitted)")
    ax.legend(handles=handles[0], loc="upper left", handletextpad=0.2)
    fig.tight_layout()
    return fig


def contacts_from_positions(x, y, diameter, length):
    """Touching neighbours (centre distance < d), periodic in x: for relaxed states."""
    dx = x[:, None] - x[None, :]
    dx -= length * np.round(dx / length)
    dy = y[:, None] - y[None, :]
    touching = (dx * dx + dy * dy < diameter * diameter) & ~np.eye(len(x), dtype=bool)
    return touching.sum(axis=1)


def configuration(store, reference):
    fig, axes = plt.subplots(2, 1, figsize=(DOUBLE_COLUMN, 4.2),
                             gridspec_kw={"height_ratios": [1, 1.6]})
    runs = store.runs
    table = store.reduced
    state, run_row, source = None, None, ""
    if store.count and "results/final/contacts" in store.file:
        # The reference group's lowest-rate run: a dislocation gliding slowly, one core.
        mask = reference.mask(table)
        candidates = np.flatnonzero(mask) if np.any(mask) else np.arange(store.count)
        row = candidates[np.argmin(table["shear_rate"][candidates])]
        run_row = int(table["run_row"][row])
        shear_row = run_row - store.relaxation_count
        count = int(runs["particle_count"][run_row])
        final = store.file["results/final"]
        state = {k: final[k][shear_row, :count] for k in ("x", "y", "contacts")}
        source = (f"final configuration, shear rate {runs['shear_rate'][run_row]:g}/s, "
                  f"$\\mu_p = {runs['friction'][run_row]:g}$")
        if not np.all(np.isfinite(state["x"])) or np.any(state["contacts"] < 0):
            state = None
    if state is None and "results/relaxed/x" in store.file:
        relaxations = np.flatnonzero(runs["kind"] == 0)
        for run_row in relaxations:
            count = int(runs["particle_count"][run_row])
            x = store.file["results/relaxed/x"][run_row, :count]
            y = store.file["results/relaxed/y"][run_row, :count]
            if np.all(np.isfinite(x)):
                diameter = runs["b"][run_row] / (1 - runs["alpha"][run_row])
                state = {"x": x, "y": y,
                         "contacts": contacts_from_positions(x, y, diameter, runs["L"][run_row])}
                source = "relaxed state (contacts: centre distance < d)"
                break
    if state is None:
        for ax in axes:
            no_data(ax, "no final configuration or relaxed state in the store")
        return fig
    length, height = runs["L"][run_row], runs["H"][run_row]
    alpha = runs["alpha"][run_row]
    diameter = runs["b"][run_row] / (1 - alpha)
    x, y, contacts = state["x"], state["y"], np.asarray(state["contacts"])
    n_x, n_y = int(runs["N_x"][run_row]), int(runs["N_y"][run_row])
    bottom_walls, top_walls = n_x, n_x + 1
    mobile = np.zeros(len(x), dtype=bool)
    mobile[bottom_walls:len(x) - top_walls] = True
    levels = np.arange(3, 9)
    colour_map = plt.get_cmap("RdYlBu", len(levels))

    # The core: mobile particles with Z != 6, centred with a circular mean (periodic in x).
    defects = mobile & (contacts != 6)
    if np.any(defects):
        angle = 2 * np.pi * x[defects] / length
        centre = (np.arctan2(np.mean(np.sin(angle)), np.mean(np.cos(angle))) % (2 * np.pi)
                  * length / (2 * np.pi))
    else:
        centre = length / 2
    # Top: the whole cell, core in the middle (x is periodic); bottom: a window of 3 H around it.
    for ax, window in zip(axes, (length, min(length, 3 * height))):
        shift = (x - centre + window / 2) % length
        visible = (shift >= -diameter) & (shift <= window + diameter)
        shown = visible & mobile
        collection = EllipseCollection(
            np.full(shown.sum(), diameter), np.full(shown.sum(), diameter),
            np.zeros(shown.sum()), units="xy",
            offsets=np.column_stack([shift[shown], y[shown]]), offset_transform=ax.transData,
            cmap=colour_map, norm=plt.Normalize(levels[0] - 0.5, levels[-1] + 0.5),
            edgecolors="0.25", linewidths=0.15)
        collection.set_array(np.clip(contacts[shown], levels[0], levels[-1]).astype(float))
        ax.add_collection(collection)
        walls = visible & ~mobile
        ax.add_collection(EllipseCollection(
            np.full(walls.sum(), diameter), np.full(walls.sum(), diameter),
            np.zeros(walls.sum()), units="xy",
            offsets=np.column_stack([shift[walls], y[walls]]), offset_transform=ax.transData,
            facecolors="0.6", edgecolors="0.25", linewidths=0.15))
        ax.set_xlim(-diameter, window + diameter)
        ax.set_ylim(-diameter, height + diameter)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.minorticks_off()
    axes[0].set_title(f"({n_x},{n_y}), $\\alpha = {alpha:g}$: {source}")
    axes[1].set_title(f"around the dislocation core ({int(defects.sum())} mobile particles with "
                      f"$Z \\neq 6$); walls grey")
    bar = fig.colorbar(collection, ax=axes, ticks=levels, fraction=0.03, pad=0.01)
    bar.set_label("contact number $Z$")
    return fig


def make_all(store):
    reference = Reference(store.reduced) if store.count else None
    table = store.reduced
    if reference is None:
        reference = Reference({"friction": np.zeros(0), "restitution": np.zeros(0)})
    threshold = store.attribute("regime_threshold", 0.5)

    def threshold_line(ax):
        ax.axhline(threshold, color="0.4", linestyle="--", linewidth=0.8)
        ax.text(0.03, threshold, f" single dislocation below {threshold:g}",
                transform=ax.get_yaxis_transform(), va="bottom", fontsize=7, color="0.4")

    def column(name):
        return lambda t: (t[name], t.get(name + "_error"))

    return {
        "stress_strain": lambda: stress_strain(store, reference),
        "shear_stress_vs_rate": lambda: steady_against(
            store, reference, "shear_rate", r"$\dot\gamma$ (s$^{-1}$)",
            lambda t: (-t["sigma_xy"], t["sigma_xy_error"]), r"$-\sigma_{xy}$ (Pa)"),
        "deficit_vs_rate": lambda: steady_against(
            store, reference, "shear_rate", r"$\dot\gamma$ (s$^{-1}$)",
            column("coordination_deficit"), r"$N(6-Z)$"),
        "friction_vs_velocity_ratio": lambda: steady_against(
            store, reference, "v_d_over_v_s", r"$v_d/v_s$", column("mu_b"), r"$\mu_b$",
            title_note=collapse_note(store, "v_d_over_v_s")),
        "scaled_deficit_vs_velocity_ratio": lambda: steady_against(
            store, reference, "v_d_over_v_s", r"$v_d/v_s$", column("scaled_deficit"),
            r"$N(6-Z)\,\alpha^{3/2}$", extra=threshold_line),
        "friction_vs_inertial_number": lambda: steady_against(
            store, reference, "inertial_number", r"$I$", column("mu_b"), r"$\mu_b$",
            title_note=collapse_note(store, "inertial_number")),
        "friction_and_damping": lambda: friction_and_damping(store, reference),
        "plateau_fit": lambda: plateau_fit(store, reference),
        "empirical_fit": lambda: empirical_fit(store, reference),
        "configuration": lambda: configuration(store, reference),
    } if table is not None else {}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("store", help="HDF5 store reduced by `orowan reduce`")
    parser.add_argument("--out", required=True, help="directory for the figures")
    parser.add_argument("--formats", default="png,pdf", help="comma-separated file formats")
    arguments = parser.parse_args()
    paper_style()
    os.makedirs(arguments.out, exist_ok=True)
    store = Store(arguments.store)
    formats = [f.strip() for f in arguments.formats.split(",") if f.strip()]
    written = []
    for name, make in make_all(store).items():
        figure = make()
        empty = sum(any(t.get_text().startswith("no data:") for t in ax.texts) for ax in figure.axes)
        if empty:
            print(f"{name}: {empty} panel(s) without data")
        for extension in formats:
            path = os.path.join(arguments.out, f"{name}.{extension}")
            figure.savefig(path)
            written.append(path)
        plt.close(figure)
    print(f"{len(written)} figure files in {arguments.out}: "
          + ", ".join(sorted({os.path.splitext(os.path.basename(p))[0] for p in written})))
    return 0


if __name__ == "__main__":
    sys.exit(main())
