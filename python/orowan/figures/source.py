"""What the figures read of a reduced store, all through orowan.Store (one reader of the
schema, docs/store.md): the reduced table and the run table as dicts of numpy arrays (the
figures select rows with boolean masks), the reduction's fit attributes, series and states."""
import numpy as np

from orowan.store import SHEAR


def columns_of(frame):
    """A DataFrame as {column: numpy array}."""
    return {name: frame[name].to_numpy() for name in frame.columns}


class FigureData:
    """A reduced store as the figures see it. Raises SystemExit when the store holds no
    /results/reduced (`orowan reduce` writes it before it draws the figures)."""

    def __init__(self, store):
        reduced = store.reduced()
        if reduced is None:
            raise SystemExit(f"{store.path}: no /results/reduced: run `orowan reduce "
                             f"{store.path}` first")
        self.store = store
        self.reduced = columns_of(reduced)
        self.attributes = store.reduced_attributes()
        self.runs = columns_of(store.runs())
        self.count = len(self.reduced.get("id", []))

    @property
    def relaxation_rows(self):
        """Run rows of the relaxations, in table order."""
        return np.flatnonzero(self.runs["kind"] != SHEAR)

    def has_observable(self, name):
        return name in self.store.observables()

    def series(self, run_row, name):
        """One observable of a shear run over its series_length records."""
        return self.store.series(int(run_row), [name])[name].to_numpy()

    def state(self, run_row):
        """The stored particle state of a run ({field: array}: /results/final of a shear run,
        /results/relaxed of a relaxation)."""
        return columns_of(self.store.state(int(run_row)))

    def core_link_distance(self, run_row):
        """The kernel's link distance of the dislocation core in a run [m]."""
        return self.store.core_link_distance(int(run_row))

    def attribute(self, name, default=np.nan):
        """An attribute of /results/reduced (a fit value, status or setting), else default."""
        return self.attributes.get(name, default)
