"""An open orowan store: its run table, reduced table, series, particle states and campaign."""
import os

os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")  # read while a campaign writes

import h5py  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from orowan.tables import COUNTS, LABELS, labels_of, plain, read_table, text  # noqa: E402

# /campaign attributes (engine/store/campaign_attributes.cpp), by what they describe.
MATERIAL = ("density", "diameter", "youngs_modulus", "poisson_ratio")
MATERIAL_UNITS = {"density": "kg/m^3", "diameter": "m", "youngs_modulus": "Pa",
                  "poisson_ratio": "1"}
SHEAR = "shear"  # the word of a shear run in /results/runs/kind (its flag_meanings)
# The kernel's link distance of the dislocation core over the lattice spacing b = (1 - alpha) d
# (kernel/dislocation_core.hpp, core_link_distance_over_b; used in kernel/simulation.cpp): two
# defect particles closer than 1.5 b belong to one cluster. Stores record it as the /campaign
# attribute CORE_LINK_ATTRIBUTE; the kernel's value stands in for it in stores written before.
CORE_LINK_ATTRIBUTE = "core_link_distance_over_b"
KERNEL_CORE_LINK_DISTANCE_OVER_B = 1.5
NOT_RECORDED = -1  # a count's value past a run's last record in to_xarray (NaN in the store)


def open_store(path):
    """Opens the store at `path` read-only (a context manager; close() when done)."""
    return Store(path)


class Store:
    def __init__(self, path):
        self.path = str(path)
        self.file = h5py.File(self.path, "r", locking=False)
        if text(self.file.attrs.get("format", b"")) != "orowan-store":
            self.file.close()
            raise ValueError(f"{self.path}: not an orowan store (no format attribute)")
        self._runs = None

    def close(self):
        self.file.close()

    def __enter__(self):
        return self

    def __exit__(self, *exception):
        self.close()

    # ---- tables -------------------------------------------------------------------------

    def runs(self):
        """/results/runs as a DataFrame indexed by run row; .attrs["units"][column] etc."""
        if self._runs is None:
            self._runs = read_table(self.file["results/runs"])
        return self._runs.copy()

    def provenance(self):
        """/provenance/runs as a DataFrame indexed by run row."""
        return read_table(self.file["provenance/runs"])

    def reduced(self):
        """/results/reduced (written by `orowan reduce`) as a DataFrame, or None if absent."""
        if "results/reduced" not in self.file:
            return None
        return read_table(self.file["results/reduced"], index_name="row")

    def reduced_attributes(self):
        """The attributes of /results/reduced (the fits, collapse measures and settings of
        `orowan reduce`, docs/reduce.md) as a dict of numbers and strings; {} if absent."""
        if "results/reduced" not in self.file:
            return {}
        return {name: plain(value) for name, value in self.file["results/reduced"].attrs.items()}

    @property
    def relaxation_count(self):
        return int(np.sum(self.runs()["kind"].to_numpy() != SHEAR))

    def run_row(self, run):
        """The run table row of `run` (an id string or a row number)."""
        runs = self.runs()
        if isinstance(run, (int, np.integer)):
            if not 0 <= run < len(runs):
                raise KeyError(f"{self.path}: no run row {run}")
            return int(run)
        rows = np.flatnonzero(runs["id"].to_numpy() == run)
        if rows.size == 0:
            raise KeyError(f"{self.path}: no run with id {run!r}")
        return int(runs.index[rows[0]])

    def shear_row(self, run):
        """The row of a shear run in /results/series and /results/final."""
        row = self.run_row(run)
        runs = self.runs()
        if runs["kind"].iloc[row] != SHEAR:
            raise ValueError(f"{self.path}: run {runs['id'].iloc[row]} is a relaxation")
        if "shear_row" in runs:
            return int(runs["shear_row"].iloc[row])
        return row - self.relaxation_count  # stores written before the column existed

    # ---- series ---------------------------------------------------------------------------

    def observables(self):
        """Names of the recorded observables (2-D datasets of /results/series)."""
        return [name for name, data in self.file["results/series"].items() if data.ndim == 2]

    def series(self, run, names=None):
        """One shear run's records (its series_length rows) as a DataFrame indexed by record:
        every observable, or only those in `names`."""
        shear_row = self.shear_row(run)
        length = int(self.runs()["series_length"].iloc[self.run_row(run)])
        group = self.file["results/series"]
        datasets = {name: group[name] for name in (self.observables() if names is None
                                                    else names)}
        frame = pd.DataFrame({name: data[shear_row, :length] for name, data in datasets.items()})
        for name in COUNTS:
            if name in frame:
                frame[name] = frame[name].astype(np.int64)
        frame.index.name = "record"
        frame.attrs.update(labels_of(datasets))
        return frame

    def to_xarray(self):
        """Every shear run's series as an xarray Dataset, dims (run, record); the run table's
        columns of the shear runs as coordinates along run; labels as each variable's attrs."""
        import xarray as xr

        group = self.file["results/series"]
        runs = self.runs()
        shear = runs[runs["kind"] == SHEAR]
        variables = {}
        for name in self.observables():
            data = group[name]
            values = data[()]
            attributes = {label: text(data.attrs[label]) for label in LABELS
                          if label in data.attrs}
            if name in COUNTS:
                values = np.where(np.isnan(values), NOT_RECORDED, values).astype(np.int64)
                attributes["missing_value"] = NOT_RECORDED
            variables[name] = (("run", "record"), values, attributes)
        records = group["strain"].shape[1] if "strain" in group else 0
        coordinates = {"run": shear.index.to_numpy(), "record": np.arange(records)}
        for column in shear.columns:
            attributes = {label: runs.attrs[label][column] for label in LABELS
                          if column in runs.attrs.get(label, {})}
            values = shear[column]
            # xarray keeps no categoricals: the words as strings
            values = values.astype(str) if values.dtype.name == "category" else values
            coordinates[column] = ("run", values.to_numpy(), attributes)
        attributes = {"campaign_name": text(self.file.attrs.get("campaign_name", b"")),
                      "source": self.path}
        return xr.Dataset(variables, coords=coordinates, attrs=attributes)

    # ---- particle states ------------------------------------------------------------------

    def state(self, run):
        """The stored particle state of a run (relaxation: /results/relaxed, shear run:
        /results/final) as a DataFrame of its particle_count rows indexed by particle."""
        row = self.run_row(run)
        runs = self.runs()
        if runs["kind"].iloc[row] == SHEAR:
            group, state_row = self.file["results/final"], self.shear_row(row)
        else:
            group, state_row = self.file["results/relaxed"], row
        count = int(runs["particle_count"].iloc[row])
        datasets = {name: data for name, data in group.items() if data.ndim == 2}
        frame = pd.DataFrame({name: data[state_row, :count] for name, data in datasets.items()})
        frame.index.name = "particle"
        frame.attrs.update(labels_of(datasets))
        return frame

    # ---- snapshots ------------------------------------------------------------------------

    SNAPSHOT_TIMES = ("step", "strain", "time")  # /results/snapshots [run, snapshot]

    @property
    def has_snapshots(self):
        """Whether the store holds snapshots (its campaign has protocol.snapshot_interval)."""
        return "results/snapshots" in self.file

    def snapshot_count(self, run):
        """How many snapshots a shear run took (0 in a store without snapshots)."""
        if not self.has_snapshots:
            return 0
        steps = self.file["results/snapshots/step"][self.shear_row(run), :]
        return int(np.sum(steps >= 0))

    def snapshots(self, run):
        """The snapshots of a shear run as an xarray Dataset: the particle fields (x, y, vx, vy,
        omega, contacts) of dims (snapshot, particle), particle_count particles each, with the
        coordinates step, strain and time along snapshot; labels as each variable's attrs.
        None if the store holds no snapshots."""
        import xarray as xr

        if not self.has_snapshots:
            return None
        group = self.file["results/snapshots"]
        row = self.run_row(run)
        shear_row = self.shear_row(row)
        taken = self.snapshot_count(row)
        count = int(self.runs()["particle_count"].iloc[row])

        def attributes(data):
            return {label: text(data.attrs[label]) for label in LABELS if label in data.attrs}

        variables = {name: (("snapshot", "particle"), data[shear_row, :taken, :count],
                            attributes(data))
                     for name, data in group.items() if data.ndim == 3}
        coordinates = {"snapshot": np.arange(taken), "particle": np.arange(count)}
        for name in self.SNAPSHOT_TIMES:
            data = group[name]
            coordinates[name] = ("snapshot", data[shear_row, :taken], attributes(data))
        return xr.Dataset(variables, coords=coordinates,
                          attrs={"run": self.runs()["id"].iloc[row], "source": self.path})

    # ---- campaign -------------------------------------------------------------------------

    def _campaign_attributes(self):
        return {name: plain(value) for name, value in self.file["campaign"].attrs.items()}

    @property
    def material(self):
        """The campaign's material [SI]: density, diameter, youngs_modulus, poisson_ratio."""
        attributes = self._campaign_attributes()
        return {name: attributes[name] for name in MATERIAL if name in attributes}

    @property
    def protocol(self):
        """The time step and protocol: time_step_max [s], time_step_policy, time_step_safety,
        relaxation_steps, shear_steps, record_interval, checkpoint_interval, adaptive_* ..."""
        return {name: value for name, value in self._campaign_attributes().items()
                if name not in MATERIAL and name != CORE_LINK_ATTRIBUTE}

    @property
    def core_link_distance_over_b(self):
        """The dislocation core's link distance over b the kernel used (CORE_LINK_ATTRIBUTE
        above): the /campaign attribute, or the kernel's 1.5 in a store without it."""
        value = self._campaign_attributes().get(CORE_LINK_ATTRIBUTE)
        return KERNEL_CORE_LINK_DISTANCE_OVER_B if value is None else float(value)

    def core_link_distance(self, run):
        """The link distance of the dislocation core in `run` [m]: core_link_distance_over_b
        times the run's lattice spacing b = (1 - alpha) d (the kernel's definition)."""
        return self.core_link_distance_over_b * float(self.runs()["b"].iloc[self.run_row(run)])

    @property
    def campaign_yaml(self):
        return text(self.file["campaign/yaml"][()])
