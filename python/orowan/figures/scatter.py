"""The study's scatter of runs: colour by alpha, marker by size, numerically invalid runs as
crosses."""
import numpy as np
from matplotlib.lines import Line2D

from orowan.figures.groups import clean_error, invalid_of, sizes_of
from orowan.figures.legends import invalid_handle
from orowan.figures.style import MARKERS, colours


ERROR_BARS = dict(elinewidth=0.5, capsize=0)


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
