"""The dislocation's glide: core_trajectory (the core against Orowan's relation) and
orowan_ratio (measured glide over Orowan's v_d, dislocations per run)."""
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.ticker import NullLocator

from orowan.figures.groups import REFERENCE_RESTITUTION, invalid_of, positive
from orowan.figures.scatter import by_alpha_and_size
from orowan.figures.style import DOUBLE_COLUMN, colours, no_data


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
    if not store.has_observable("core_x"):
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
