"""Which runs a panel shows: the reference group, sizes, validity, positive values and the
reducer's error bars."""
import numpy as np


REFERENCE_RESTITUTION = 0.4  # the study's e


def closest(values, target):
    values = np.unique(values)
    return values[np.argmin(np.abs(values - target))] if values.size else np.nan


class Reference:
    """The reference group: smallest mu_p, e closest to the study's 0.4."""

    def __init__(self, table):
        self.friction = np.min(table["friction"]) if len(table["friction"]) else np.nan
        self.restitution = closest(table["restitution"], REFERENCE_RESTITUTION)

    def mask(self, table, friction=True, restitution=True):
        keep = np.ones(len(table["friction"]), dtype=bool)
        if friction:
            keep &= np.isclose(table["friction"], self.friction, rtol=0, atol=1e-15)
        if restitution:
            keep &= np.isclose(table["restitution"], self.restitution, rtol=0, atol=1e-12)
        return keep

    def label(self, friction=True, restitution=True):
        parts = []
        if friction:
            parts.append(rf"$\mu_p = {self.friction:g}$")
        if restitution:
            parts.append(rf"$e = {self.restitution:g}$")
        return ", ".join(parts)


def sizes_of(table):
    return sorted({(int(a), int(b)) for a, b in zip(table["N_x"], table["N_y"])})


def invalid_of(table):
    """True for runs the reducer flagged numerically invalid (numerically_valid == 0); a store
    reduced before the validity checks has no such column: every run counts as valid."""
    valid = table.get("numerically_valid")
    count = len(table["mu_b"]) if "mu_b" in table else 0
    if valid is None or len(valid) != count:
        return np.zeros(count, dtype=bool)
    return np.asarray(valid) == 0


def clean_error(values):
    """Error bars with non-finite or negative entries as 0 (not drawn); None stays None."""
    if values is None:
        return None
    values = np.asarray(values, dtype=float)
    return np.where(np.isfinite(values) & (values >= 0), values, 0.0)


def error_of(table, name):
    """The reducer's error column name, cleaned, or None if the store lacks it."""
    return clean_error(table.get(name))


def positive(*arrays):
    keep = np.ones(len(arrays[0]), dtype=bool)
    for values in arrays:
        keep &= np.isfinite(values) & (values > 0)
    return keep
