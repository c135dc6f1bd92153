"""The figures' common style: journal column widths, fonts, markers, colours, number
formats, log axes and the "no data" panel."""
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.ticker import FuncFormatter, NullFormatter


SINGLE_COLUMN = 3.4  # inches, a journal column
DOUBLE_COLUMN = 7.0
MARKERS = ("o", "s", "^", "D", "v", "P", "X", "<", ">", "h")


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


def colours(count, cmap="viridis"):
    colour_map = plt.get_cmap(cmap)
    return [colour_map(0.85 * i / max(count - 1, 1)) for i in range(count)]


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
