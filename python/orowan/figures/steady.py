"""Steady values against a rate variable (shear_stress_vs_rate, deficit_vs_rate,
friction_vs_velocity_ratio, scaled_deficit_vs_velocity_ratio, friction_vs_inertial_number),
with the collapse quality of mu_b against v_d/v_s and I."""
import matplotlib.pyplot as plt
import numpy as np

from orowan.figures.groups import error_of, positive
from orowan.figures.legends import two_legends
from orowan.figures.scatter import by_alpha_and_size
from orowan.figures.style import SINGLE_COLUMN, log_axes, no_data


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
