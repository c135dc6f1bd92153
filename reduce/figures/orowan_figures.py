#!/usr/bin/python3
"""The study's figures from a reduced orowan store (`orowan reduce STORE` runs this).

Usage: orowan_figures.py STORE --out DIRECTORY [--formats png,pdf] [--linear-signed]

Reads /results/reduced (the table and fit attributes written by `orowan reduce`),
/results/runs, /results/series and /results/final (or /results/relaxed) of STORE (schema:
docs/store.md; quantities: docs/reduce.md) and writes, in PNG and PDF:

  stress_strain                     stress ratio, shear stress, normal stress and N(6-Z) against
                                    strain for the rates of one size (the reference group); a
                                    quantity that changes sign drawn where positive on its log
                                    axis, or on a linear axis with --linear-signed
  shear_stress_vs_rate              steady -sigma_xy against the shear rate
  deficit_vs_rate                   steady N(6-Z) against the shear rate
  friction_vs_velocity_ratio        mu_b against v_d/v_s
  scaled_deficit_vs_velocity_ratio  N(6-Z) alpha^{3/2} against v_d/v_s, with the regime threshold
  friction_vs_inertial_number       mu_b against I
  friction_and_damping              mu_b against v_d/v_s by mu_p and by e, and mu_b/alpha^{1/2}
                                    against kappa v_d/v_s by e: only the panels that compare
                                    two values or more
  plateau_fit                       mu_b against mu_p at the plateau fit's rate, with the fit
                                    (symlog mu_p axis: mu_p = 0 at 0)
  empirical_fit                     mu_b - c_mu mu_p against the fitted rate variable
                                    c_0 kappa alpha^{1/2} v_d/v_s + c_1 (v_d/v_s)^3, with the fit
  configuration                     a configuration coloured by contact number: the whole cell
                                    and a zoom on the dislocation core (the largest cluster of
                                    mobile particles whose contact number departs from 6)
  core_trajectory                   the core's glide relative to the upper half, (core_x - v_w t)/L
                                    in passes, for the rates of one scene (most rates, mu_p = 0
                                    preferred): per unit strain against strain, with Orowan's
                                    H/b; the slowest two rates' glide minus Orowan's
                                    H shear_rate t / b against time
  orowan_ratio                      |v_d measured|/v_d and the median number of dislocations
                                    against v_d/v_s

Unless a figure compares them, the panels show the reference group: mu_p = its smallest value and
e = the value closest to 0.4 (the study's), all alpha and sizes. Runs the reducer flagged
numerically invalid (numerically_valid = 0) are crosses; error bars are the reducer's standard
errors (where the store has them). Legends sit where they hide no point, else outside the
axes. A panel without data says so (also for quantities an older store did not record).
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
from matplotlib.ticker import (FuncFormatter, NullFormatter, NullLocator,  # noqa: E402
                               SymmetricalLogLocator)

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
    "core_trajectory",
    "orowan_ratio",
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


INVALID_LABEL = "numerically invalid (x)"
ERROR_BARS = dict(elinewidth=0.5, capsize=0)


def invalid_of(table):
    """True for runs the reducer flagged numerically invalid (numerically_valid == 0); a store
    reduced before the validity checks has no such column: every run counts as valid."""
    valid = table.get("numerically_valid")
    count = len(table["mu_b"]) if "mu_b" in table else 0
    if valid is None or len(valid) != count:
        return np.zeros(count, dtype=bool)
    return np.asarray(valid) == 0


def clean_error(values):
    """Error bars with non-finite or negative entries as 0 (not drawn); None stays None."""
    if values is None:
        return None
    values = np.asarray(values, dtype=float)
    return np.where(np.isfinite(values) & (values >= 0), values, 0.0)


def error_of(table, name):
    """The reducer's error column name, cleaned, or None if the store lacks it."""
    return clean_error(table.get(name))


def invalid_handle():
    return Line2D([], [], color="0.3", marker="x", linestyle="none", label=INVALID_LABEL)


def by_alpha_and_size(ax, table, mask, x, y, yerr=None, xerr=None, open_mask=None):
    """Scatter coloured by alpha and marked by size, numerically invalid runs as crosses of the
    same colour; returns the legend handles (the alphas' list ends with the crosses' entry when
    any are shown)."""
    alphas = sorted(np.unique(table["alpha"][mask]))
    sizes = sizes_of({k: v[mask] for k, v in table.items()})
    alpha_colours = dict(zip(alphas, colours(len(alphas))))
    invalid = invalid_of(table)
    yerr, xerr = clean_error(yerr), clean_error(xerr)
    for alpha in alphas:
        for s, size in enumerate(sizes):
            keep = (mask & np.isclose(table["alpha"], alpha) & (table["N_x"] == size[0])
                    & (table["N_y"] == size[1]))
            marker = MARKERS[s % len(MARKERS)]
            if open_mask is not None:
                groups = ((keep & ~invalid & ~open_mask, marker, alpha_colours[alpha]),
                          (keep & ~invalid & open_mask, marker, "none"))
            else:
                groups = ((keep & ~invalid, marker, alpha_colours[alpha]),)
            groups += ((keep & invalid, "x", alpha_colours[alpha]),)
            for subset, shape, face in groups:
                if not np.any(subset):
                    continue
                order = np.argsort(x[subset])
                ax.errorbar(x[subset][order], y[subset][order],
                            yerr=None if yerr is None else yerr[subset][order],
                            xerr=None if xerr is None else xerr[subset][order],
                            marker=shape, linestyle="none", color=alpha_colours[alpha],
                            markerfacecolor=face, **ERROR_BARS)
    alpha_handles = [Line2D([], [], color=alpha_colours[a], marker="o", linestyle="none",
                            label=rf"$\alpha = {a:g}$") for a in alphas]
    size_handles = [Line2D([], [], color="0.3", marker=MARKERS[s % len(MARKERS)],
                           linestyle="none", markerfacecolor="none", label=f"({n},{m})")
                    for s, (n, m) in enumerate(sizes)]
    if np.any(mask & invalid):
        alpha_handles.append(invalid_handle())
    return alpha_handles, size_handles


LEGEND_LOCATIONS = ("upper left", "lower right", "upper center", "lower center", "center right",
                    "center left", "upper right", "lower left")


def clear_legend(ax, handles, preferred, avoid=(), outside=(1.02, 1.0), outside_columns=1,
                 **options):
    """A legend at the preferred location unless it covers data points (their whole marker),
    drawn lines, texts or the boxes in avoid (display coordinates): then at the first of
    LEGEND_LOCATIONS that covers nothing, and outside the axes (upper left corner at `outside`,
    axes coordinates; outside_columns columns) when every location inside covers something."""
    renderer = ax.figure.canvas.get_renderer()
    ax.get_xlim(), ax.get_ylim()  # autoscale now: texts placed in data coordinates move with it
    markers, strokes = [], []
    radius = 0.0  # the largest marker's half size in pixels: a marker's edge counts too
    for line in ax.get_lines():
        xy = line.get_transform().transform(line.get_xydata())
        xy = xy[np.all(np.isfinite(xy), axis=1)]
        if line.get_marker() not in (None, "None", "none", "") and len(xy):
            markers.append(xy)
            radius = max(radius, line.get_markersize() * ax.figure.dpi / 72 / 2)
        if line.get_linestyle() not in ("None", "none", "", " ") and len(xy) > 1:
            # Points every ~2 pixels along the drawn line.
            for start, end in zip(xy[:-1], xy[1:]):
                steps = int(min(np.hypot(*(end - start)) / 2, 2000)) + 1
                strokes.append(start + np.linspace(0, 1, steps)[:, None] * (end - start))
    markers = np.concatenate(markers) if markers else np.zeros((0, 2))
    strokes = np.concatenate(strokes) if strokes else np.zeros((0, 2))
    boxes = list(avoid) + [text.get_window_extent(renderer) for text in ax.texts]

    def inside(points, box):
        return np.sum((points[:, 0] >= box.x0) & (points[:, 0] <= box.x1)
                      & (points[:, 1] >= box.y0) & (points[:, 1] <= box.y1))

    def shared_area(box, other):
        width = min(box.x1, other.x1) - max(box.x0, other.x0)
        height = min(box.y1, other.y1) - max(box.y0, other.y0)
        return max(width, 0) * max(height, 0)

    best, best_cost = preferred, None
    for location in (preferred,) + tuple(l for l in LEGEND_LOCATIONS if l != preferred):
        legend = ax.legend(handles=handles, loc=location, **options)
        box = legend.get_window_extent(renderer).padded(3)
        legend.remove()
        cost = (100 * inside(markers, box.padded(radius)) + inside(strokes, box)
                + sum(shared_area(box, other) for other in boxes))
        if best_cost is None or cost < best_cost:
            best, best_cost = location, cost
        if cost == 0:
            return ax.legend(handles=handles, loc=best, **options)
    return ax.legend(handles=handles, loc="upper left", bbox_to_anchor=outside,
                     borderaxespad=0.0, ncol=outside_columns, **options)


def is_outside(ax, legend):
    """True if the legend lies (mostly) outside the axes."""
    renderer = ax.figure.canvas.get_renderer()
    box, frame = legend.get_window_extent(renderer), ax.get_window_extent(renderer)
    return box.x0 >= frame.x1 - 1


def two_legends(ax, alpha_handles, size_handles, location_a="upper left",
                location_b="lower right"):
    """The alpha legend and the size legend, each where it hides no point (if it can)."""
    first = clear_legend(ax, alpha_handles, location_a, handletextpad=0.2)
    ax.add_artist(first)
    renderer = ax.figure.canvas.get_renderer()
    box = first.get_window_extent(renderer)
    # Outside the axes, the size legend goes below the first when that one is outside too.
    below = ax.transAxes.inverted().transform((box.x0, box.y0))[1] - 0.04
    clear_legend(ax, size_handles, location_b, avoid=[box],
                 outside=(1.02, below if is_outside(ax, first) else 1.0),
                 handletextpad=0.2, title="size", title_fontsize=7.5)


def positive(*arrays):
    keep = np.ones(len(arrays[0]), dtype=bool)
    for values in arrays:
        keep &= np.isfinite(values) & (values > 0)
    return keep


def compact_number(value):
    """A tick label as short as it can be: 0.03, 20, 1e-05 (not 3x10^-2)."""
    return f"{value:g}"


def tidy_log_ticks(figure):
    """Log axes of `figure` label their decades, and 2 and 5 times them only where the axis
    spans under two decades; all as plain numbers (0.03, not 3x10^-2), so that neighbouring
    labels never run into each other (matplotlib labels every minor tick of a narrow log axis
    in scientific notation: "3x10^-2 4x10^-2" ran together; log_axes keeps an axis whose data
    span under a decade linear). Called once the limits are set."""
    for ax in figure.axes:
        for axis, scale in ((ax.xaxis, ax.get_xscale()), (ax.yaxis, ax.get_yscale())):
            if scale != "log":
                continue
            low, high = sorted(axis.get_view_interval())
            if not (low > 0 and np.isfinite(high)):
                continue
            decades = np.log10(high / low)
            axis.set_major_formatter(FuncFormatter(lambda value, _: compact_number(value)))
            if decades < 2:
                def minor(value, _):
                    mantissa = value / 10.0 ** np.floor(np.log10(value) + 1e-9)
                    return compact_number(value) if np.isclose(mantissa, (2, 5)).any() else ""
                axis.set_minor_formatter(FuncFormatter(minor))
            else:
                axis.set_minor_formatter(NullFormatter())


def log_axes(ax, x=True, y=True):
    """Log scales, called once the data are drawn, except on an axis whose data span under a
    decade: a log axis would show one tick label there or none (N(6-Z) from 18 to 22: only
    "20"), so it stays linear."""
    for wanted, (low, high), set_scale in ((x, ax.dataLim.intervalx, ax.set_xscale),
                                           (y, ax.dataLim.intervaly, ax.set_yscale)):
        if wanted and not (0 < low and np.isfinite(high) and high < 10 * low):
            set_scale("log")


# --------------------------------------------------------------------------------------------
# The figures
# --------------------------------------------------------------------------------------------

def stress_strain(store, reference, linear_signed=False):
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
    notes = []
    for ax, label in zip(axes, labels):
        ax.set_ylabel(label)
        note = stress_axis(ax, log_allowed=label != labels[2], linear_signed=linear_signed)
        if note:
            notes.append(f"{label}: {note}")
    if log_strain:
        axes[-1].set_xscale("log")
    axes[-1].set_xlabel(r"strain $\gamma$")
    axes[0].set_title(rf"({size[0]},{size[1]}), $\alpha = {alpha:g}$, {reference.label()}")
    fig.align_ylabels(axes)
    # The rates' legend below the panels, off the curves, and below it what the axes leave out.
    handles, names = axes[0].get_legend_handles_labels()
    note_height = 0.018 * len(notes)
    fig.tight_layout(rect=(0, 0.024 * ((len(names) + 2) // 3) + note_height + 0.01, 1, 1))
    fig.legend(handles, names, loc="lower center", ncol=3, fontsize=6.5, handlelength=1.5,
               columnspacing=1.0, bbox_to_anchor=(0.5, note_height))
    if notes:
        fig.text(0.5, 0.0, "\n".join(notes), ha="center", va="bottom", fontsize=6, color="0.3")
    return fig


def stress_axis(ax, log_allowed, linear_signed):
    """The y axis of one stress_strain panel. Log where the study uses it (the values span
    decades over the rates): a quantity that changes sign is then drawn where positive only
    (a log axis cannot show the rest); with linear_signed (--linear-signed), or when most of
    its values are not positive, a quantity that changes sign gets a linear axis with all of
    its values and a line at 0 instead. Returns the note for the caption ("" if none)."""
    lines = ax.get_lines()
    values = np.concatenate([line.get_ydata() for line in lines]) if lines else np.zeros(0)
    values = values[np.isfinite(values)]
    if not values.size or not log_allowed:
        return ""
    signed = np.any(values <= 0)
    if signed and (linear_signed or np.mean(values > 0) < 0.5):
        ax.axhline(0.0, color="0.5", linestyle=":", linewidth=0.6, zorder=0)
        return "linear (changes sign)"
    positive_values = values[values > 0]
    if not signed and np.percentile(positive_values, 99) < 10 * np.percentile(positive_values, 1):
        return ""  # under a decade: a log axis would only crowd its ticks
    ax.set_yscale("log")
    ax.set_ylim(bottom=max(np.percentile(positive_values, 1) / 2, 1e-12))
    if not signed:
        return ""
    for line in lines:  # gaps where the value is not positive, not spikes to the axis
        y = np.asarray(line.get_ydata(), dtype=float)
        line.set_ydata(np.where(y > 0, y, np.nan))
    return f"log, {int(np.sum(values <= 0))} of {values.size} records $\\leq 0$ left out"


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
    handles = by_alpha_and_size(ax, table, mask, x, y, yerr=yerr,
                                xerr=error_of(table, x_name + "_error"))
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
    """mu_b against v_d/v_s by mu_p (a) and by e (b), mu_b/alpha^{1/2} against kappa v_d/v_s by
    e (c): only the panels that compare two values or more are drawn (a campaign with one e has
    no (b) and (c)); with none of them, (a) alone for the one value there is. A store without
    reduced runs gets the three panels, each saying "no data"."""
    table = store.reduced
    if not store.count:  # all three panels say so (the empty store's test counts them)
        fig, axes = plt.subplots(1, 3, figsize=(DOUBLE_COLUMN, 2.6))
        for ax, title in zip(axes, ("(a) by $\\mu_p$", "(b) by $e$", "(c) damping")):
            no_data(ax, "no reduced shear run", title)
        return fig
    panels = damping_panels(table, reference)
    applies = [p for p in panels if p["values"] >= 2]
    if not applies:
        applies = [p for p in panels if p["values"] >= 1][:1]
    if not applies:
        fig, ax = plt.subplots(figsize=(SINGLE_COLUMN, 2.6))
        no_data(ax, "no run with positive values", "friction and damping")
        return fig
    fig, axes = plt.subplots(1, len(applies), squeeze=False,
                             figsize=(SINGLE_COLUMN if len(applies) == 1
                                      else DOUBLE_COLUMN * len(applies) / 3, 2.6))
    invalid = invalid_of(table)
    shown_invalid, legends = False, []
    for letter, ax, panel in zip("abc", axes[0], applies):
        title = f"({letter}) {panel['title']}" if len(applies) > 1 else panel["title"]
        legends.append(damping_panel(ax, table, panel, invalid, title))
        shown_invalid |= bool(np.any(panel["mask"] & invalid))
    # The panels' places first, then each legend where it hides no point (else below the
    # panel, where no neighbour is), then room below for those.
    rect = (0, 0.06, 1, 1) if shown_invalid else (0, 0, 1, 1)
    fig.tight_layout(rect=rect)
    renderer = fig.canvas.get_renderer()
    lowest = np.inf  # the bottom of the lowest legend, pixels
    for ax, handles in zip(axes[0], legends):
        label_bottom = ax.get_tightbbox(renderer).y0  # below the x label
        below = ax.transAxes.inverted().transform((0, label_bottom - 4))[1]
        legend = clear_legend(ax, handles, "lower right", outside=(0.0, below),
                              outside_columns=min(len(handles), 3), handletextpad=0.2,
                              columnspacing=0.8)
        lowest = min(lowest, legend.get_window_extent(renderer).y0)
    grow_below(fig, rect[1] * fig.bbox.height + 4 - lowest)
    if shown_invalid:  # one entry for all panels, below them, clear of the points
        fig.legend(handles=[invalid_handle()], loc="lower center", bbox_to_anchor=(0.5, 0.0))
    return fig


def grow_below(fig, pixels):
    """Room for what hangs below the axes: the figure taller by pixels at the bottom, the axes
    keeping their size and places relative to the top (legends placed in them stay valid)."""
    if not pixels > 0:
        return
    height = fig.get_figheight()
    grown = height + pixels / fig.dpi
    for ax in fig.axes:
        box = ax.get_position()
        ax.set_position([box.x0, 1 - (1 - box.y0) * height / grown, box.width,
                         box.height * height / grown])
    fig.set_figheight(grown)


def damping_panels(table, reference):
    """The three panels of friction_and_damping: mask, grouping column, axes and the number of
    distinct values of the grouping column among the runs shown."""
    x = table["v_d_over_v_s"]
    mu = table["mu_b"]
    mu_error = error_of(table, "mu_b_error")
    scaled_x = table["kappa"] * x
    scaled_mu = mu / np.sqrt(table["alpha"])
    panels = (
        dict(mask=positive(x, mu) & reference.mask(table, friction=False), key="friction",
             symbol=r"\mu_p", cmap="viridis", x=x, y=mu, yerr=mu_error, x_label=r"$v_d/v_s$",
             y_label=r"$\mu_b$", title=f"by $\\mu_p$, {reference.label(friction=False)}"),
        dict(mask=positive(x, mu) & reference.mask(table, restitution=False), key="restitution",
             symbol="e", cmap="cividis", x=x, y=mu, yerr=mu_error, x_label=r"$v_d/v_s$",
             y_label=r"$\mu_b$", title=f"by $e$, {reference.label(restitution=False)}"),
        dict(mask=positive(scaled_x, scaled_mu) & reference.mask(table, restitution=False),
             key="restitution", symbol="e", cmap="cividis", x=scaled_x, y=scaled_mu,
             yerr=None if mu_error is None else mu_error / np.sqrt(table["alpha"]),
             x_label=r"$\kappa\, v_d/v_s$", y_label=r"$\mu_b/\alpha^{1/2}$",
             title=f"damping, {reference.label(restitution=False)}"),
    )
    for panel in panels:
        panel["values"] = len(np.unique(table[panel["key"]][panel["mask"]]))
    return panels


def damping_panel(ax, table, panel, invalid, title):
    """One panel of friction_and_damping: a colour per value of the grouping column; returns
    the legend handles."""
    mask, key, symbol = panel["mask"], panel["key"], panel["symbol"]
    values = sorted(np.unique(table[key][mask]))
    value_colours = colours(len(values), panel["cmap"])
    for colour, value in zip(value_colours, values):
        keep = mask & np.isclose(table[key], value, rtol=0, atol=1e-15)
        for subset, shape in ((keep & ~invalid, "o"), (keep & invalid, "x")):
            if not np.any(subset):
                continue
            ax.errorbar(panel["x"][subset], panel["y"][subset],
                        yerr=None if panel["yerr"] is None else panel["yerr"][subset],
                        marker=shape, linestyle="none", color=colour, **ERROR_BARS)
    log_axes(ax)
    ax.set_xlabel(panel["x_label"])
    ax.set_ylabel(panel["y_label"])
    ax.set_title(title)
    handles = [Line2D([], [], color=c, marker="o", linestyle="none", label=rf"${symbol} = {v:g}$")
               for c, v in zip(value_colours, values)]
    return handles


def plateau_fit(store, reference):
    table = store.reduced
    fig, ax = plt.subplots(figsize=(SINGLE_COLUMN, 2.8))
    used = table["in_plateau_fit"].astype(bool) if store.count else np.zeros(0, dtype=bool)
    if not np.any(used):
        reason = store.attribute("plateau_reason", "") or "no run in the plateau subset"
        no_data(ax, f"plateau fit not made:\n{reason}")
        return fig
    friction = table["friction"][used]
    invalid = invalid_of(table)[used]
    mu_error = error_of(table, "mu_b_error")
    for subset, shape, label in ((~invalid, "o", "runs"), (invalid, "x", INVALID_LABEL)):
        if np.any(subset):
            ax.errorbar(friction[subset], table["mu_b"][used][subset],
                        yerr=None if mu_error is None else mu_error[used][subset], marker=shape,
                        linestyle="none", color="C0", label=label, **ERROR_BARS)
    mu_0 = store.attribute("plateau_mu_0")
    slope = store.attribute("plateau_c")
    linthresh = zero_friction_axis(ax, friction)
    grid = np.concatenate([np.linspace(0.0, linthresh, 20),
                           np.geomspace(linthresh, max(np.max(friction), linthresh), 200)])
    ax.plot(grid, mu_0 + slope * grid, color="C3",
            label=(rf"$\mu_0 = {scientific(mu_0, store.attribute('plateau_mu_0_error'))}$"
                   "\n" rf"$c = {scientific(slope, store.attribute('plateau_c_error'))}$"))
    ax.plot(grid, store.attribute("study_plateau_mu_0") + store.attribute("study_plateau_c") * grid,
            color="0.5", linestyle="--", label="study (400,40), $e = 0.4$")
    ax.set_yscale("log")
    ax.set_xlabel(r"$\mu_p$")
    ax.set_ylabel(r"$\mu_b$")
    ax.set_title(store.attribute("plateau_subset", ""), fontsize=7)
    handles, _ = ax.get_legend_handles_labels()
    clear_legend(ax, handles, "upper left")
    return fig


def zero_friction_axis(ax, friction):
    """A symlog x axis on which mu_p = 0 sits at its true place: linear from 0 up to a decade
    below the smallest nonzero mu_p, logarithmic above; major ticks at 0 and at the decades from
    the threshold on (none inside the linear part to overprint the 0), labelled as plain
    numbers. Returns the threshold."""
    nonzero = friction[friction > 0]
    if not nonzero.size:  # only mu_p = 0: a linear axis centred on it
        ax.set_xlim(-1e-3, 1e-3)
        ax.set_xticks([0.0])
        ax.xaxis.set_minor_locator(NullLocator())
        return 1e-3
    linthresh = 10.0 ** (np.floor(np.log10(np.min(nonzero))) - 1)
    ax.set_xscale("symlog", linthresh=linthresh, linscale=0.5)
    top = int(np.ceil(np.log10(np.max(nonzero))))
    ax.set_xticks([0.0] + [10.0**k for k in range(int(round(np.log10(linthresh))), top + 1)])
    # plain numbers, as tidy_log_ticks labels the log axes (0, 0.01, 0.1; not 10^-2)
    ax.xaxis.set_major_formatter(FuncFormatter(lambda value, _: compact_number(value)))
    ax.xaxis.set_minor_locator(SymmetricalLogLocator(linthresh=linthresh, base=10,
                                                     subs=np.arange(2, 10)))
    ax.set_xlim(-0.3 * linthresh, 10.0**top * 1.2)
    return linthresh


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
        handles = by_alpha_and_size(ax, table, mask, rate, y,
                                    yerr=error_of(table, "mu_b_error"),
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
    handles = by_alpha_and_size(ax, table, mask, prediction, mu,
                                yerr=error_of(table, "mu_b_error"),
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


def core_scene(table):
    """Rows of the scene (size, alpha, e, mu_p) with the most shear rates, mu_p = 0 preferred;
    ties: e closest to 0.4, then alpha closest to the median alpha, then the larger size."""
    keys = sorted({(int(n), int(m), float(a), float(e), float(f)) for n, m, a, e, f in
                   zip(table["N_x"], table["N_y"], table["alpha"], table["restitution"],
                       table["friction"])})
    median_alpha = np.median(table["alpha"])

    def rows_of(key):
        return np.flatnonzero((table["N_x"] == key[0]) & (table["N_y"] == key[1])
                              & np.isclose(table["alpha"], key[2], rtol=0, atol=1e-12)
                              & np.isclose(table["restitution"], key[3], rtol=0, atol=1e-12)
                              & np.isclose(table["friction"], key[4], rtol=0, atol=1e-15))

    def rank(key):
        rates = len(np.unique(table["shear_rate"][rows_of(key)]))
        return (key[4] != 0, -rates, abs(key[3] - REFERENCE_RESTITUTION),
                abs(key[2] - median_alpha), -key[0] * key[1])

    key = min(keys, key=rank)
    rows = rows_of(key)
    return key, rows[np.argsort(table["shear_rate"][rows], kind="stable")]


def core_glide(store, run_row):
    """Strain and time t = strain / shear_rate [s] since the core's first recorded position, and
    its glide relative to the upper half since then in passes, (core_x - v_w t)/L with
    v_w = shear_rate H (NaN where no core was found)."""
    runs = store.runs
    rate = runs["shear_rate"][run_row]
    strain = store.series(run_row, "strain")
    time = strain / rate
    wall_speed = rate * runs["H"][run_row]  # v_w [m/s]
    passes = (store.series(run_row, "core_x") - wall_speed * time) / runs["L"][run_row]
    found = np.flatnonzero(np.isfinite(passes))
    if not found.size:
        return strain[:0], time[:0], passes[:0]
    first = found[0]
    return (strain[first:] - strain[first], time[first:] - time[first],
            passes[first:] - passes[first])


def core_trajectory(store, reference):
    """The core's glide relative to the upper half for every rate of one scene, against Orowan's
    relation (one dislocation carrying all the slip moves H shear_rate / b passes per second):
    (a) passes per unit strain against strain (log x), flat at H/b for a steady glide at v_d,
    below where the crystal breaks down; (b) for the slowest two rates, the glide minus Orowan's
    H shear_rate t / b against time, on linear axes in passes (right axis: lattice columns
    b = L/N_x), where the core's hops from column to column show as steps or a sawtooth and a
    lag or a slip elsewhere as a drift. Time and glide count from the first recorded core."""
    table = store.reduced
    fig, axes = plt.subplots(1, 2, figsize=(DOUBLE_COLUMN, 2.9))
    titles = ("(a) every rate", "(b) the slowest two rates")
    if not store.count:
        for ax, title in zip(axes, titles):
            no_data(ax, "no reduced shear run", title)
        return fig
    if "results/series/core_x" not in store.file:
        for ax, title in zip(axes, titles):
            no_data(ax, "the core position (core_x) is\nnot recorded in this store", title)
        return fig
    key, rows = core_scene(table)
    runs = store.runs
    invalid = invalid_of(table)
    line_colours = dict(zip(rows, colours(len(rows))))
    glides = {row: core_glide(store, table["run_row"][row]) for row in rows}
    rows = np.array([row for row in rows if glides[row][2].size > 1], dtype=int)
    if not rows.size:
        for ax, title in zip(axes, titles):
            no_data(ax, "no recorded core position in the runs of\n"
                    f"({key[0]},{key[1]}), alpha {key[2]:g}, e {key[3]:g}, mu_p {key[4]:g}",
                    title)
        return fig

    def label(row):
        text = rf"$\dot\gamma = {table['shear_rate'][row]:g}\,$s$^{{-1}}$"
        return text + " (invalid)" if invalid[row] else text

    def orowan_per_strain(row):  # passes per unit strain of a glide at v_d
        run_row = table["run_row"][row]
        return runs["H"][run_row] / runs["b"][run_row]

    # (a) fastest first, so that the short series of the slow rates lie on top.
    ax = axes[0]
    for row in rows[::-1]:
        strain, _, passes = glides[row]
        shown = np.isfinite(passes) & (strain > 0)
        ax.plot(strain[shown], passes[shown] / strain[shown], color=line_colours[row],
                linewidth=0.8, label=label(row))
    per_strain = orowan_per_strain(rows[0])
    ax.axhline(per_strain, color="k", linestyle="--", linewidth=0.8, zorder=0,
               label=rf"Orowan: $H/b = {per_strain:.3g}$")
    ax.set_xscale("log")
    ax.set_xlabel(r"strain $\gamma$")
    ax.set_ylabel(r"core glide / $L\gamma$ (passes / strain)")
    ax.set_title(f"(a) ({key[0]},{key[1]}), $\\alpha = {key[2]:g}$, $e = {key[3]:g}$, "
                 f"$\\mu_p = {key[4]:g}$")
    handles, labels = ax.get_legend_handles_labels()
    rate_handles, rate_labels = handles[-2::-1], labels[-2::-1]  # slowest first
    ax.legend(handles[-1:], labels[-1:], loc="lower left", handlelength=2.0)

    # (b) the slowest two rates: the glide minus Orowan's, against time.
    ax = axes[1]
    lowest, highest = np.inf, -np.inf
    for row in rows[:2]:
        strain, time, passes = glides[row]
        shown = np.isfinite(passes)
        time, lag = time[shown], passes[shown] - orowan_per_strain(row) * strain[shown]
        ax.plot(time, lag, color=line_colours[row], linestyle="none", marker="o",
                markersize=1.2, markeredgewidth=0, alpha=0.6)
        # The mean over one pass: a drift is a lag or a slip elsewhere, the scatter about it
        # the hops (at most a column or two per record when the records do not resolve them).
        per_pass = int(round(1 / (orowan_per_strain(row) * table["shear_rate"][row]
                                  * np.median(np.diff(time))))) if time.size > 1 else 1
        width = min(max(per_pass, 3), max(lag.size // 3, 1))
        if lag.size >= width > 1:
            mean = np.convolve(lag, np.ones(width) / width, mode="valid")
            mean_time = time[width // 2:width // 2 + mean.size]
            ax.plot(mean_time, mean, color=line_colours[row], linewidth=1.0)
            ax.annotate(rf"{table['shear_rate'][row]:g}$\,$s$^{{-1}}$",
                        (mean_time[-1], mean[-1]), xytext=(3, 0), textcoords="offset points",
                        va="center", fontsize=6.5, color=line_colours[row])
        if lag.size:
            lowest, highest = min(lowest, np.min(lag)), max(highest, np.max(lag))
    ax.axhline(0.0, color="0.5", linestyle=":", linewidth=0.8, zorder=0)
    if np.isfinite(lowest):  # room above the points for the legend
        lowest, highest = min(lowest, 0.0), max(highest, 0.0)
        span = max(highest - lowest, 1e-12)
        ax.set_ylim(lowest - 0.05 * span, highest + 0.3 * span)
        ax.set_xlim(right=ax.get_xlim()[1] + 0.08 * (ax.get_xlim()[1] - ax.get_xlim()[0]))
    ax.plot([], [], color="0.3", linestyle="none", marker="o", markersize=2,
            label="records")
    ax.plot([], [], color="0.3", linewidth=1.0, label="mean over one pass")
    ax.legend(loc="upper center", fontsize=6.5, ncol=2)
    ax.set_xlabel("t (s)")
    ax.set_ylabel(r"core glide / L $-\ H\dot\gamma t/b$ (passes)")
    ax.set_title(titles[1] + r": glide minus Orowan's $H\dot\gamma t/b$")
    columns = int(key[0])
    ax.tick_params(which="both", right=False)
    secondary = ax.secondary_yaxis("right", functions=(lambda p: p * columns,
                                                       lambda n: n / columns))
    secondary.set_ylabel(r"(lattice columns $b$)")
    # One legend of the rates (the colours of both panels) below the panels.
    fig.tight_layout(rect=(0, 0.12, 1, 1))
    fig.legend(rate_handles, rate_labels, loc="lower center",
               ncol=(len(rate_labels) + 1) // 2 if len(rate_labels) > 4 else len(rate_labels),
               handlelength=1.5, columnspacing=1.2, bbox_to_anchor=(0.5, 0.0))
    return fig


def orowan_ratio(store, reference):
    """(a) the measured glide velocity of the core over Orowan's v_d against v_d/v_s, 1 where
    one dislocation carries all the slip; (b) the median number of dislocation-sized defect
    clusters, shaded above 1. Open markers: more than one cluster; crosses: numerically invalid.
    The legend sits below the panels, clear of the points."""
    table = store.reduced
    fig, axes = plt.subplots(1, 2, figsize=(DOUBLE_COLUMN, 2.9))
    titles = (r"(a) measured glide over Orowan's $v_d$", "(b) dislocations per run")
    if not store.count:
        for ax, title in zip(axes, titles):
            no_data(ax, "no reduced shear run", title)
        return fig
    if "v_d_measured_over_orowan" not in table or "dislocations" not in table:
        for ax, title in zip(axes, titles):
            no_data(ax, "the core glide (v_d_measured_over_orowan,\ndislocations) is not "
                    "recorded in this store", title)
        return fig
    x = table["v_d_over_v_s"]
    count = table["dislocations"]
    several = np.isfinite(count) & (count > 1)
    base = reference.mask(table) & positive(x)
    legend = {}
    for ax, y, yerr, title, y_label in (
            (axes[0], table["v_d_measured_over_orowan"],
             table.get("v_d_measured_over_orowan_error"), titles[0],
             r"$|v_d^\mathrm{measured}|\,/\,v_d$"),
            (axes[1], count, None, titles[1], "dislocations (median count)")):
        mask = base & np.isfinite(y)
        if not np.any(mask):
            no_data(ax, f"no run with a measured value in {reference.label()}", title)
            continue
        alpha_handles, size_handles = by_alpha_and_size(ax, table, mask, x, y, yerr=yerr,
                                                        open_mask=several)
        for handle in alpha_handles + size_handles:
            legend.setdefault(handle.get_label(), handle)
        ax.axhline(1.0, color="0.4", linestyle="--", linewidth=0.8, zorder=0)
        ax.set_xscale("log")
        ax.set_xlabel(r"$v_d/v_s$")
        ax.set_ylabel(y_label)
        ax.set_title(f"{title}, {reference.label()}")
    if np.any(base & np.isfinite(count)):
        ax = axes[1]
        top = max(np.nanmax(count[base]), 1.0) + 0.7
        ax.set_ylim(-0.3, top)
        ax.axhspan(1.5, top, color="0.93", zorder=-1, linewidth=0)
        ax.text(0.03, 0.97, "more than one (open markers in both panels)",
                transform=ax.transAxes, va="top", fontsize=7, color="0.4")
        ax.yaxis.get_major_locator().set_params(integer=True)
        ax.yaxis.set_minor_locator(NullLocator())
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    if legend:
        # Alpha (and the crosses), then the sizes, in the order by_alpha_and_size gives.
        fig.legend(handles=list(legend.values()), loc="lower center", ncol=len(legend),
                   handletextpad=0.2, columnspacing=1.2, bbox_to_anchor=(0.5, 0.0))
    return fig


def contacts_from_positions(x, y, diameter, length):
    """Touching neighbours (centre distance < d), periodic in x: for relaxed states."""
    dx = x[:, None] - x[None, :]
    dx -= length * np.round(dx / length)
    dy = y[:, None] - y[None, :]
    touching = (dx * dx + dy * dy < diameter * diameter) & ~np.eye(len(x), dtype=bool)
    return touching.sum(axis=1)


def final_state(store, reference):
    """The final configuration of the reference group's lowest-rate run (a dislocation gliding
    slowly, one core): (state, run_row, source), or None without a usable one."""
    runs, table = store.runs, store.reduced
    if not store.count or "results/final/contacts" not in store.file:
        return None
    mask = reference.mask(table)
    candidates = np.flatnonzero(mask) if np.any(mask) else np.arange(store.count)
    row = candidates[np.argmin(table["shear_rate"][candidates])]
    run_row = int(table["run_row"][row])
    shear_row = run_row - store.relaxation_count
    count = int(runs["particle_count"][run_row])
    final = store.file["results/final"]
    state = {k: final[k][shear_row, :count] for k in ("x", "y", "contacts")}
    if not np.all(np.isfinite(state["x"])) or np.any(state["contacts"] < 0):
        return None
    source = (f"final configuration, shear rate {runs['shear_rate'][run_row]:g}/s, "
              f"$\\mu_p = {runs['friction'][run_row]:g}$")
    return state, run_row, source


def relaxed_state(store):
    """The first complete relaxed state: (state, run_row, source), or None. Its contacts are
    the stored /results/relaxed/contacts; a store without them (or with -1 entries) has them
    recounted from the positions."""
    runs, file = store.runs, store.file
    if "results/relaxed/x" not in file:
        return None
    for run_row in np.flatnonzero(runs["kind"] == 0):
        count = int(runs["particle_count"][run_row])
        x = file["results/relaxed/x"][run_row, :count]
        y = file["results/relaxed/y"][run_row, :count]
        if not np.all(np.isfinite(x)):
            continue
        contacts = (file["results/relaxed/contacts"][run_row, :count]
                    if "results/relaxed/contacts" in file else None)
        if contacts is not None and np.all(contacts >= 0):
            return {"x": x, "y": y, "contacts": contacts}, run_row, "relaxed state"
        diameter = runs["b"][run_row] / (1 - runs["alpha"][run_row])
        contacts = contacts_from_positions(x, y, diameter, runs["L"][run_row])
        return ({"x": x, "y": y, "contacts": contacts}, run_row,
                "relaxed state (contacts: centre distance < d)")
    return None


def largest_cluster(x, y, candidates, length, reach):
    """Indices of the largest cluster among the candidate particles (centres closer than
    reach, periodic in x): the dislocation core when the candidates are the mobile particles
    with Z != 6. Empty without candidates; all of them when there are too many to pair up."""
    members = np.flatnonzero(candidates)
    if not members.size or members.size > 4000:  # > 4000: a broken-down crystal, one "core"
        return members
    dx = x[members][:, None] - x[members][None, :]
    dx -= length * np.round(dx / length)
    dy = y[members][:, None] - y[members][None, :]
    linked = dx * dx + dy * dy < reach * reach
    label = np.full(members.size, -1)
    for seed in range(members.size):  # breadth-first labelling of the linked components
        if label[seed] >= 0:
            continue
        label[seed], frontier = seed, [seed]
        while frontier:
            reached = np.flatnonzero(np.any(linked[frontier], axis=0) & (label < 0))
            label[reached] = seed
            frontier = list(reached)
    sizes = np.bincount(label, minlength=members.size)
    return members[label == np.argmax(sizes)]


def core_window(x, y, core, contacts, length, height, spacing):
    """(x centre, y low, width, height) of the zoom around the core: the core's extent and
    four lattice spacings on each side, 12 to 24 spacings wide (a core wider than that: the
    window centred on its particles of the lowest contact number), at least 5 high, within
    the cell."""
    widest = min(length, 24 * spacing)
    if not core.size:
        return length / 2, 0.0, min(widest, 12 * spacing), min(height, 5 * spacing)

    def circular_mean(values):
        angle = 2 * np.pi * values / length
        return (np.arctan2(np.mean(np.sin(angle)), np.mean(np.cos(angle))) % (2 * np.pi)
                * length / (2 * np.pi))

    centre = circular_mean(x[core])
    relative = (x[core] - centre + length / 2) % length - length / 2
    width = max(np.ptp(relative) + 8 * spacing, 12 * spacing)
    if width > widest:
        width = widest
        lowest = core[contacts[core] == np.min(contacts[core])]
        centre, relative = circular_mean(x[lowest]), np.zeros(1)
    tall = min(height + 2 * spacing, max(np.ptp(y[core]) + 8 * spacing, 5 * spacing))
    middle = 0.5 * (np.min(y[core]) + np.max(y[core]))
    low = np.clip(middle - tall / 2, -spacing, max(height + spacing - tall, -spacing))
    return centre + 0.5 * (np.max(relative) + np.min(relative)), low, width, tall


def draw_particles(ax, x, y, contacts, mobile, diameter, levels, colour_map):
    """Mobile particles coloured by contact number, wall particles grey; returns the mobile
    particles' collection (for the colour bar)."""
    collection = EllipseCollection(
        np.full(mobile.sum(), diameter), np.full(mobile.sum(), diameter),
        np.zeros(mobile.sum()), units="xy",
        offsets=np.column_stack([x[mobile], y[mobile]]), offset_transform=ax.transData,
        cmap=colour_map, norm=plt.Normalize(levels[0] - 0.5, levels[-1] + 0.5),
        edgecolors="0.25", linewidths=0.15)
    collection.set_array(np.clip(contacts[mobile], levels[0], levels[-1]).astype(float))
    ax.add_collection(collection)
    walls = ~mobile
    ax.add_collection(EllipseCollection(
        np.full(walls.sum(), diameter), np.full(walls.sum(), diameter),
        np.zeros(walls.sum()), units="xy",
        offsets=np.column_stack([x[walls], y[walls]]), offset_transform=ax.transData,
        facecolors="0.6", edgecolors="0.25", linewidths=0.15))
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.minorticks_off()
    return collection


def configuration(store, reference):
    """A configuration coloured by contact number: (a) the whole cell, core in the middle;
    (b) a zoom a few lattice spacings around the core (the largest cluster of mobile particles
    with Z != 6), equal aspect. Falls back to a relaxed state without a final configuration."""
    found = final_state(store, reference) or relaxed_state(store)
    if found is None:
        fig, axes = plt.subplots(2, 1, figsize=(DOUBLE_COLUMN, 4.2))
        for ax in axes:
            no_data(ax, "no final configuration or relaxed state in the store")
        return fig
    state, run_row, source = found
    runs = store.runs
    length, height = runs["L"][run_row], runs["H"][run_row]
    alpha, spacing = runs["alpha"][run_row], runs["b"][run_row]
    diameter = spacing / (1 - alpha)
    x, y, contacts = state["x"], state["y"], np.asarray(state["contacts"])
    n_x, n_y = int(runs["N_x"][run_row]), int(runs["N_y"][run_row])
    mobile = np.zeros(len(x), dtype=bool)
    mobile[n_x:len(x) - (n_x + 1)] = True  # bottom walls first, top walls last
    levels = np.arange(3, 9)
    colour_map = plt.get_cmap("RdYlBu", len(levels))
    defects = mobile & (contacts != 6)
    core = largest_cluster(x, y, defects, length, 1.5 * diameter)
    centre, low, width, tall = core_window(x, y, core, contacts, length, height, spacing)

    cell = (length + 2 * diameter, height + 2 * diameter)
    ratios = [cell[1] / cell[0], tall / width]
    panel_width = DOUBLE_COLUMN * 0.88
    fig, axes = plt.subplots(2, 1, figsize=(DOUBLE_COLUMN, panel_width * sum(ratios) + 0.7),
                             gridspec_kw={"height_ratios": ratios})
    # (a) the whole cell, the core in the middle (x is periodic).
    shift = (x - centre + length / 2) % length
    collection = draw_particles(axes[0], shift, y, contacts, mobile, diameter, levels,
                                colour_map)
    axes[0].set_xlim(-diameter, length + diameter)
    axes[0].set_ylim(-diameter, height + diameter)
    if width < length:
        axes[0].add_patch(plt.Rectangle((length / 2 - width / 2, low), width, tall,
                                        fill=False, edgecolor="k", linewidth=0.8))
    # (b) the window, with the particles of one periodic image around it.
    shift = (x - centre + width / 2) % length
    near = (shift <= width + diameter) | (shift >= length - diameter)
    shift = np.where(shift >= length - diameter, shift - length, shift)
    draw_particles(axes[1], shift[near], y[near], contacts[near], mobile[near], diameter,
                   levels, colour_map)
    axes[1].set_xlim(0, width)
    axes[1].set_ylim(low, low + tall)
    axes[0].set_title(f"(a) ({n_x},{n_y}), $\\alpha = {alpha:g}$: {source}")
    what = (f"core: {core.size} mobile particles with $Z \\neq 6$" if core.size
            else "no mobile particle with $Z \\neq 6$: no core")
    axes[1].set_title(f"(b) around the core, {width / spacing:.0f}$b$ wide (box in (a)); "
                      f"{what}; walls grey")
    bar = fig.colorbar(collection, ax=axes, ticks=levels, fraction=0.03, pad=0.01)
    bar.set_label("contact number $Z$")
    return fig


def make_all(store, linear_signed=False):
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
        return lambda t: (t[name], error_of(t, name + "_error"))

    return {
        "stress_strain": lambda: stress_strain(store, reference, linear_signed),
        "shear_stress_vs_rate": lambda: steady_against(
            store, reference, "shear_rate", r"$\dot\gamma$ (s$^{-1}$)",
            lambda t: (-t["sigma_xy"], error_of(t, "sigma_xy_error")), r"$-\sigma_{xy}$ (Pa)"),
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
        "core_trajectory": lambda: core_trajectory(store, reference),
        "orowan_ratio": lambda: orowan_ratio(store, reference),
    } if table is not None else {}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("store", help="HDF5 store reduced by `orowan reduce`")
    parser.add_argument("--out", required=True, help="directory for the figures")
    parser.add_argument("--formats", default="png,pdf", help="comma-separated file formats")
    parser.add_argument("--linear-signed", action="store_true",
                        help="stress_strain: linear axes for quantities that change sign "
                             "(default: log, drawn where positive)")
    arguments = parser.parse_args()
    paper_style()
    os.makedirs(arguments.out, exist_ok=True)
    store = Store(arguments.store)
    formats = [f.strip() for f in arguments.formats.split(",") if f.strip()]
    written = []
    for name, make in make_all(store, arguments.linear_signed).items():
        figure = make()
        empty = sum(any(t.get_text().startswith("no data:") for t in ax.texts) for ax in figure.axes)
        if empty:
            print(f"{name}: {empty} panel(s) without data")
        tidy_log_ticks(figure)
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
