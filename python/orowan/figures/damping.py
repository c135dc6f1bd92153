"""friction_and_damping: mu_b by mu_p and by e, and mu_b/alpha^{1/2} against kappa v_d/v_s."""
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D

from orowan.figures.groups import error_of, invalid_of, positive
from orowan.figures.legends import clear_legend, grow_below, invalid_handle
from orowan.figures.scatter import ERROR_BARS
from orowan.figures.style import DOUBLE_COLUMN, SINGLE_COLUMN, colours, log_axes, no_data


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
