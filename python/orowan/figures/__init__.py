"""The study's figures from a reduced orowan store (`orowan reduce STORE` runs this module).

    python3 -m orowan.figures STORE --out DIRECTORY [--formats png,pdf] [--linear-signed]

    from orowan.figures import draw_figures
    with orowan.open_store("demo.h5") as store:
        draw_figures(store, "figures")

Reads, through orowan.Store, /results/reduced (the table and fit attributes written by
`orowan reduce`), /results/runs, /results/series and /results/final (or /results/relaxed) of
STORE (schema: docs/store.md; quantities: docs/reduce.md) and writes, in PNG and PDF:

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
                                    and a zoom on the dislocation core as the kernel finds it: the
                                    largest cluster of mobile particles whose contact number
                                    departs from 6, linked closer than 1.5 b
                                    (Store.core_link_distance)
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
Needs matplotlib besides the reader's h5py, numpy and pandas (Debian: python3-matplotlib).

"""
import argparse
import os

from orowan.figures.catalogue import FIGURES, make_all
from orowan.figures.source import FigureData
from orowan.figures.style import paper_style, tidy_log_ticks
from orowan.store import Store

__all__ = ["FIGURES", "draw_figures", "main"]


def draw_figures(store, directory, formats=("png", "pdf"), linear_signed=False):
    """Draws every figure of a reduced orowan.Store into directory (made if missing), one file
    per format; prints the figures with panels without data; returns the paths written."""
    import matplotlib.pyplot as plt

    paper_style()
    os.makedirs(directory, exist_ok=True)
    written = []
    for name, make in make_all(FigureData(store), linear_signed).items():
        figure = make()
        empty = sum(any(t.get_text().startswith("no data:") for t in ax.texts)
                    for ax in figure.axes)
        if empty:
            print(f"{name}: {empty} panel(s) without data")
        tidy_log_ticks(figure)
        for extension in formats:
            path = os.path.join(directory, f"{name}.{extension}")
            figure.savefig(path)
            written.append(path)
        plt.close(figure)
    return written


def main(arguments=None):
    """The command line (python3 -m orowan.figures); returns the exit status."""
    import matplotlib

    matplotlib.use("Agg")  # files only: no display needed
    parser = argparse.ArgumentParser(prog="python3 -m orowan.figures",
                                     description=__doc__.split("\n")[0])
    parser.add_argument("store", help="HDF5 store reduced by `orowan reduce`")
    parser.add_argument("--out", required=True, help="directory for the figures")
    parser.add_argument("--formats", default="png,pdf", help="comma-separated file formats")
    parser.add_argument("--linear-signed", action="store_true",
                        help="stress_strain: linear axes for quantities that change sign "
                             "(default: log, drawn where positive)")
    arguments = parser.parse_args(arguments)
    formats = [f.strip() for f in arguments.formats.split(",") if f.strip()]
    with Store(arguments.store) as store:
        written = draw_figures(store, arguments.out, formats, arguments.linear_signed)
    print(f"{len(written)} figure files in {arguments.out}: "
          + ", ".join(sorted({os.path.splitext(os.path.basename(p))[0] for p in written})))
    return 0
