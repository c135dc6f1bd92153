#!/usr/bin/python3
"""Every dataset of a real store carries non-empty `units`, `long_name` and `description`
attributes; the datasets of each group are exactly those docs/store.md's schema tables list
(which store_schema_doc_current keeps equal to store/store_schema.hpp); every table column and
matrix has the dimension scales run / record / particle attached.

Environment: OROWAN_TEST_STORE (a store of campaigns/tiny.yaml, reduced), OROWAN_STORE_DOC.
"""
import os
import re
import unittest

os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")
import h5py  # noqa: E402
import numpy as np  # noqa: E402

STORE = os.environ["OROWAN_TEST_STORE"]
DOC = os.environ["OROWAN_STORE_DOC"]

# The schema tables of docs/store.md, by the group path their heading starts with.
TABLE_GROUPS = {
    "/campaign": ["campaign"],
    "/results/runs/` parameters": ["results/runs"],
    "/results/runs/` state": ["results/runs"],
    "/provenance/runs/": ["provenance/runs"],
    "/results/series/": ["results/series"],
    "/results/relaxed/": ["results/relaxed", "results/final"],
}
SCALES = {"run", "record", "particle"}


def documented_datasets():
    """{group: set of dataset names} from the schema tables of docs/store.md."""
    text = open(DOC).read()
    section = text[text.index("<!-- schema tables: begin"):text.index("<!-- schema tables: end")]
    found = {}
    groups = []
    for line in section.splitlines():
        if line and not line.startswith("|"):  # a table's heading: which groups it lists
            groups = next((g for prefix, g in TABLE_GROUPS.items()
                           if line.startswith("`" + prefix)), [])
            continue
        match = re.match(r"\| `([^`]+)` \|", line)
        if match:
            for group in groups:
                found.setdefault(group, set()).add(match.group(1))
    return found


def decoded(value):
    return value.decode() if isinstance(value, bytes) else str(value)


class StoreLabels(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.file = h5py.File(STORE, "r", locking=False)
        cls.datasets = {}
        cls.file.visititems(lambda name, item: cls.datasets.__setitem__(name, item)
                            if isinstance(item, h5py.Dataset) else None)

    @classmethod
    def tearDownClass(cls):
        cls.file.close()

    def test_every_dataset_is_labelled(self):
        self.assertGreater(len(self.datasets), 60)
        for name, dataset in self.datasets.items():
            for label in ("units", "long_name", "description"):
                with self.subTest(dataset=name, label=label):
                    self.assertIn(label, dataset.attrs)
                    self.assertNotEqual(decoded(dataset.attrs[label]).strip(), "")

    def test_known_units(self):
        self.assertEqual(decoded(self.file["results/series/sigma_xy"].attrs["units"]), "Pa")
        self.assertEqual(decoded(self.file["results/runs/L"].attrs["units"]), "m")
        self.assertEqual(decoded(self.file["results/final/vx"].attrs["units"]), "m/s")
        self.assertEqual(decoded(self.file["results/runs/N"].attrs["units"]), "1")
        self.assertEqual(decoded(self.file["results/reduced/shear_rate"].attrs["units"]), "1/s")

    def test_datasets_are_the_documented_ones(self):
        documented = documented_datasets()
        self.assertEqual(set(documented), {g for groups in TABLE_GROUPS.values() for g in groups})
        for group, names in documented.items():
            with self.subTest(group=group):
                stored = set(self.file[group].keys()) - SCALES
                self.assertEqual(stored, names)

    def test_dimension_scales(self):
        dimensions = {"results/runs": ("run",), "provenance/runs": ("run",),
                      "results/series": ("run", "record"),
                      "results/relaxed": ("run", "particle"),
                      "results/final": ("run", "particle")}
        runs = self.file["results/runs"]
        relaxations = int(np.sum(runs["kind"][()] == 0))
        for group, names in dimensions.items():
            for name, dataset in self.file[group].items():
                if name in SCALES:
                    self.assertEqual(decoded(dataset.attrs["CLASS"]), "DIMENSION_SCALE")
                    continue
                with self.subTest(dataset=f"{group}/{name}"):
                    labels = [decoded(d.label) for d in dataset.dims]  # unused labels: ""
                    self.assertEqual(len(labels), len(names))
                    for axis, dimension in enumerate(names):
                        scales = dataset.dims[axis].keys()
                        self.assertEqual(list(scales), [dimension])
                        self.assertEqual(dataset.dims[axis][0].shape[0], dataset.shape[axis])
        # Scale values: run rows (shear runs start after the relaxations), record indices.
        np.testing.assert_array_equal(self.file["results/runs/run"][()], np.arange(runs["id"].size))
        series_runs = self.file["results/series/run"][()]
        np.testing.assert_array_equal(series_runs, relaxations + np.arange(series_runs.size))
        np.testing.assert_array_equal(self.file["results/final/run"][()], series_runs)
        np.testing.assert_array_equal(self.file["results/relaxed/run"][()],
                                      np.arange(relaxations))
        shear_row = runs["shear_row"][()]
        np.testing.assert_array_equal(shear_row[:relaxations], -1)
        np.testing.assert_array_equal(shear_row[relaxations:], np.arange(series_runs.size))

    def test_xarray_sees_named_dimensions(self):
        try:
            import h5netcdf  # noqa: F401
            import xarray as xr
        except ImportError:
            self.skipTest("xarray with h5netcdf is not installed")
        expected = {"results/runs": {"run": 10}, "provenance/runs": {"run": 10},
                    "results/series": {"run": 8, "record": 100},
                    "results/relaxed": {"run": 2, "particle": 245},
                    "results/final": {"run": 8, "particle": 245}}  # campaigns/tiny.yaml
        for group, sizes in expected.items():
            with self.subTest(group=group), xr.open_dataset(STORE, group=group,
                                                            engine="h5netcdf") as data:
                self.assertEqual(dict(data.sizes), sizes)
        with xr.open_dataset(STORE, group="results/series", engine="h5netcdf") as series:
            self.assertEqual(series["sigma_xy"].dims, ("run", "record"))
            self.assertEqual(series["sigma_xy"].attrs["units"], "Pa")
            self.assertEqual(list(series["run"].values), list(range(2, 10)))


if __name__ == "__main__":
    unittest.main()
