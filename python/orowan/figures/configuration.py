"""configuration: a stored configuration coloured by contact number, the whole cell and a
zoom on the dislocation core."""
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import EllipseCollection

from orowan.figures.style import DOUBLE_COLUMN, no_data


def contacts_from_positions(x, y, diameter, length):
    """Touching neighbours (centre distance < d), periodic in x: for relaxed states."""
    dx = x[:, None] - x[None, :]
    dx -= length * np.round(dx / length)
    dy = y[:, None] - y[None, :]
    touching = (dx * dx + dy * dy < diameter * diameter) & ~np.eye(len(x), dtype=bool)
    return touching.sum(axis=1)


def final_state(store, reference):
    """The final configuration of the reference group's lowest-rate run (a dislocation gliding
    slowly, one core): (state, run_row, source), or None without a usable one."""
    runs, table = store.runs, store.reduced
    if not store.count:
        return None
    mask = reference.mask(table)
    candidates = np.flatnonzero(mask) if np.any(mask) else np.arange(store.count)
    row = candidates[np.argmin(table["shear_rate"][candidates])]
    run_row = int(table["run_row"][row])
    state = store.state(run_row)
    if "contacts" not in state:  # a store written before the contacts were stored
        return None
    if not np.all(np.isfinite(state["x"])) or np.any(state["contacts"] < 0):
        return None
    source = (f"final configuration, shear rate {runs['shear_rate'][run_row]:g}/s, "
              f"$\\mu_p = {runs['friction'][run_row]:g}$")
    return state, run_row, source


def relaxed_state(store):
    """The first complete relaxed state: (state, run_row, source), or None. Its contacts are
    the stored /results/relaxed/contacts; a store without them (or with -1 entries) has them
    recounted from the positions."""
    runs = store.runs
    for run_row in store.relaxation_rows:
        state = store.state(run_row)
        x, y = state["x"], state["y"]
        if not np.all(np.isfinite(x)):
            continue
        contacts = state.get("contacts")
        if contacts is not None and np.all(contacts >= 0):
            return {"x": x, "y": y, "contacts": contacts}, run_row, "relaxed state"
        diameter = runs["b"][run_row] / (1 - runs["alpha"][run_row])
        contacts = contacts_from_positions(x, y, diameter, runs["L"][run_row])
        return ({"x": x, "y": y, "contacts": contacts}, run_row,
                "relaxed state (contacts: centre distance < d)")
    return None


def largest_cluster(x, y, candidates, length, reach):
    """Indices of the largest cluster among the candidate particles (centres closer than
    reach, periodic in x): the dislocation core when the candidates are the mobile particles
    with Z != 6. Empty without candidates; all of them when there are too many to pair up."""
    members = np.flatnonzero(candidates)
    if not members.size or members.size > 4000:  # > 4000: a broken-down crystal, one "core"
        return members
    dx = x[members][:, None] - x[members][None, :]
    dx -= length * np.round(dx / length)
    dy = y[members][:, None] - y[members][None, :]
    linked = dx * dx + dy * dy < reach * reach
    label = np.full(members.size, -1)
    for seed in range(members.size):  # breadth-first labelling of the linked components
        if label[seed] >= 0:
            continue
        label[seed], frontier = seed, [seed]
        while frontier:
            reached = np.flatnonzero(np.any(linked[frontier], axis=0) & (label < 0))
            label[reached] = seed
            frontier = list(reached)
    sizes = np.bincount(label, minlength=members.size)
    return members[label == np.argmax(sizes)]


def core_window(x, y, core, contacts, length, height, spacing):
    """(x centre, y low, width, height) of the zoom around the core: the core's extent and
    four lattice spacings on each side, 12 to 24 spacings wide (a core wider than that: the
    window centred on its particles of the lowest contact number), at least 5 high, within
    the cell."""
    widest = min(length, 24 * spacing)
    if not core.size:
        return length / 2, 0.0, min(widest, 12 * spacing), min(height, 5 * spacing)

    def circular_mean(values):
        angle = 2 * np.pi * values / length
        return (np.arctan2(np.mean(np.sin(angle)), np.mean(np.cos(angle))) % (2 * np.pi)
                * length / (2 * np.pi))

    centre = circular_mean(x[core])
    relative = (x[core] - centre + length / 2) % length - length / 2
    width = max(np.ptp(relative) + 8 * spacing, 12 * spacing)
    if width > widest:
        width = widest
        lowest = core[contacts[core] == np.min(contacts[core])]
        centre, relative = circular_mean(x[lowest]), np.zeros(1)
    tall = min(height + 2 * spacing, max(np.ptp(y[core]) + 8 * spacing, 5 * spacing))
    middle = 0.5 * (np.min(y[core]) + np.max(y[core]))
    low = np.clip(middle - tall / 2, -spacing, max(height + spacing - tall, -spacing))
    return centre + 0.5 * (np.max(relative) + np.min(relative)), low, width, tall


def draw_particles(ax, x, y, contacts, mobile, diameter, levels, colour_map):
    """Mobile particles coloured by contact number, wall particles grey; returns the mobile
    particles' collection (for the colour bar)."""
    collection = EllipseCollection(
        np.full(mobile.sum(), diameter), np.full(mobile.sum(), diameter),
        np.zeros(mobile.sum()), units="xy",
        offsets=np.column_stack([x[mobile], y[mobile]]), offset_transform=ax.transData,
        cmap=colour_map, norm=plt.Normalize(levels[0] - 0.5, levels[-1] + 0.5),
        edgecolors="0.25", linewidths=0.15)
    collection.set_array(np.clip(contacts[mobile], levels[0], levels[-1]).astype(float))
    ax.add_collection(collection)
    walls = ~mobile
    ax.add_collection(EllipseCollection(
        np.full(walls.sum(), diameter), np.full(walls.sum(), diameter),
        np.zeros(walls.sum()), units="xy",
        offsets=np.column_stack([x[walls], y[walls]]), offset_transform=ax.transData,
        facecolors="0.6", edgecolors="0.25", linewidths=0.15))
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.minorticks_off()
    return collection


def configuration(store, reference):
    """A configuration coloured by contact number: (a) the whole cell, core in the middle;
    (b) a zoom a few lattice spacings around the core (the largest cluster of mobile particles
    with Z != 6), equal aspect. Falls back to a relaxed state without a final configuration."""
    found = final_state(store, reference) or relaxed_state(store)
    if found is None:
        fig, axes = plt.subplots(2, 1, figsize=(DOUBLE_COLUMN, 4.2))
        for ax in axes:
            no_data(ax, "no final configuration or relaxed state in the store")
        return fig
    state, run_row, source = found
    runs = store.runs
    length, height = runs["L"][run_row], runs["H"][run_row]
    alpha, spacing = runs["alpha"][run_row], runs["b"][run_row]
    diameter = spacing / (1 - alpha)
    x, y, contacts = state["x"], state["y"], np.asarray(state["contacts"])
    n_x, n_y = int(runs["N_x"][run_row]), int(runs["N_y"][run_row])
    mobile = np.zeros(len(x), dtype=bool)
    mobile[n_x:len(x) - (n_x + 1)] = True  # bottom walls first, top walls last
    levels = np.arange(3, 9)
    colour_map = plt.get_cmap("RdYlBu", len(levels))
    defects = mobile & (contacts != 6)
    # The kernel's core (kernel/dislocation_core.hpp): defects linked closer than 1.5 b.
    core = largest_cluster(x, y, defects, length, store.core_link_distance(run_row))
    centre, low, width, tall = core_window(x, y, core, contacts, length, height, spacing)

    cell = (length + 2 * diameter, height + 2 * diameter)
    ratios = [cell[1] / cell[0], tall / width]
    panel_width = DOUBLE_COLUMN * 0.88
    fig, axes = plt.subplots(2, 1, figsize=(DOUBLE_COLUMN, panel_width * sum(ratios) + 0.7),
                             gridspec_kw={"height_ratios": ratios})
    # (a) the whole cell, the core in the middle (x is periodic).
    shift = (x - centre + length / 2) % length
    collection = draw_particles(axes[0], shift, y, contacts, mobile, diameter, levels,
                                colour_map)
    axes[0].set_xlim(-diameter, length + diameter)
    axes[0].set_ylim(-diameter, height + diameter)
    if width < length:
        axes[0].add_patch(plt.Rectangle((length / 2 - width / 2, low), width, tall,
                                        fill=False, edgecolor="k", linewidth=0.8))
    # (b) the window, with the particles of one periodic image around it.
    shift = (x - centre + width / 2) % length
    near = (shift <= width + diameter) | (shift >= length - diameter)
    shift = np.where(shift >= length - diameter, shift - length, shift)
    draw_particles(axes[1], shift[near], y[near], contacts[near], mobile[near], diameter,
                   levels, colour_map)
    axes[1].set_xlim(0, width)
    axes[1].set_ylim(low, low + tall)
    axes[0].set_title(f"(a) ({n_x},{n_y}), $\\alpha = {alpha:g}$: {source}")
    what = (f"core: {core.size} mobile particles with $Z \\neq 6$" if core.size
            else "no mobile particle with $Z \\neq 6$: no core")
    axes[1].set_title(f"(b) around the core, {width / spacing:.0f}$b$ wide (box in (a)); "
                      f"{what}; walls grey")
    bar = fig.colorbar(collection, ax=axes, ticks=levels, fraction=0.03, pad=0.01)
    bar.set_label("contact number $Z$")
    return fig
