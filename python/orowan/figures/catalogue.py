"""The study's figures by name, each a function of the reduced store that returns a figure."""
import numpy as np

from orowan.figures.configuration import configuration
from orowan.figures.damping import friction_and_damping
from orowan.figures.dislocation import core_trajectory, orowan_ratio
from orowan.figures.fits import empirical_fit, plateau_fit
from orowan.figures.groups import Reference, error_of
from orowan.figures.series import stress_strain
from orowan.figures.steady import collapse_note, steady_against

# In the order they are drawn (the files <name>.png, <name>.pdf; tests/reduce/check_figures.cmake
# expects every one).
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


def make_all(store, linear_signed=False):
    """{name: function drawing it} of FIGURES for a FigureData (source.py); {} without a
    reduced table."""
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
