"""stress_strain: the recorded series of one size's rates against strain."""
import matplotlib.pyplot as plt
import numpy as np

from orowan.figures.groups import closest, sizes_of
from orowan.figures.style import SINGLE_COLUMN, colours, no_data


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
