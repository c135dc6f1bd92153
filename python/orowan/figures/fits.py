"""The reducer's fits: plateau_fit (mu_b against mu_p) and empirical_fit (the rate law)."""
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.ticker import FuncFormatter, NullLocator, SymmetricalLogLocator

from orowan.figures.groups import error_of, invalid_of, positive
from orowan.figures.legends import INVALID_LABEL, clear_legend, two_legends
from orowan.figures.scatter import ERROR_BARS, by_alpha_and_size
from orowan.figures.style import (DOUBLE_COLUMN, SINGLE_COLUMN, compact_number, log_axes,
                                  no_data, scientific)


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
