"""Legends placed where they hide no point, and room below the axes for those that hang
there."""
import numpy as np
from matplotlib.lines import Line2D


INVALID_LABEL = "numerically invalid (x)"


def invalid_handle():
    return Line2D([], [], color="0.3", marker="x", linestyle="none", label=INVALID_LABEL)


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
