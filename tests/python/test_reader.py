#!/usr/bin/python3
"""The orowan Python reader (python/orowan) against a real store, checked with h5py directly.

Environment: OROWAN_TEST_STORE (a store of campaigns/tiny.yaml, reduced), PYTHONPATH with the
repository's python/ folder.
"""
import os
import unittest

os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")
import h5py  # noqa: E402
import numpy as np  # noqa: E402

import orowan  # noqa: E402

STORE = os.environ["OROWAN_TEST_STORE"]
RELAXATIONS, SHEAR_RUNS, RECORDS = 2, 8, 100  # campaigns/tiny.yaml


class Reader(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.store = orowan.open_store(STORE)
        cls.file = h5py.File(STORE, "r", locking=False)

    @classmethod
    def tearDownClass(cls):
        cls.store.close()
        cls.file.close()

    def test_runs(self):
        runs = self.store.runs()
        self.assertEqual(len(runs), RELAXATIONS + SHEAR_RUNS)
        self.assertEqual(runs.index.name, "run")
        np.testing.assert_array_equal(runs["alpha"].to_numpy(), self.file["results/runs/alpha"][()])
        self.assertEqual(runs["id"].iloc[3], self.file["results/runs/id"][3].decode())
        self.assertTrue((runs["status"] == 2).all())
        self.assertEqual(runs.attrs["units"]["shear_rate"], "1/s")
        self.assertEqual(runs.attrs["units"]["L"], "m")
        self.assertIn("long_name", runs.attrs)

    def test_series_of_one_run(self):
        runs = self.store.runs()
        row = RELAXATIONS + 3
        series = self.store.series(runs["id"].iloc[row])
        length = int(self.file["results/runs/series_length"][row])
        self.assertEqual(length, RECORDS)
        self.assertEqual(len(series), length)
        np.testing.assert_array_equal(series["sigma_xy"].to_numpy(),
                                      self.file["results/series/sigma_xy"][3, :length])
        self.assertEqual(series.attrs["units"]["sigma_xy"], "Pa")
        self.assertEqual(len(self.store.series(row)), length)  # by row number too
        with self.assertRaises(ValueError):
            self.store.series(0)  # a relaxation has no series

    def test_reduced(self):
        reduced = self.store.reduced()
        self.assertIsNotNone(reduced)
        self.assertEqual(len(reduced), self.file["results/reduced/id"].shape[0])
        self.assertGreater(len(reduced), 0)
        np.testing.assert_array_equal(reduced["mu_b"].to_numpy(),
                                      self.file["results/reduced/mu_b"][()])
        self.assertEqual(reduced.attrs["units"]["sigma_yy"], "Pa")

    def test_state(self):
        runs = self.store.runs()
        relaxed = self.store.state(0)
        self.assertEqual(len(relaxed), runs["particle_count"].iloc[0])
        np.testing.assert_array_equal(relaxed["x"].to_numpy(),
                                      self.file["results/relaxed/x"][0, :len(relaxed)])
        final = self.store.state(RELAXATIONS + 1)
        np.testing.assert_array_equal(final["contacts"].to_numpy(),
                                      self.file["results/final/contacts"][1, :len(final)])
        self.assertEqual(final.attrs["units"]["omega"], "rad/s")

    def test_campaign(self):
        material, protocol = self.store.material, self.store.protocol
        self.assertEqual(material["density"], 1000.0)
        self.assertEqual(material["diameter"], 1.0e-3)
        self.assertEqual(material["youngs_modulus"], 1.0e6)
        self.assertEqual(material["poisson_ratio"], 0.45)
        self.assertEqual(protocol["time_step_max"], 8.9e-6)
        self.assertEqual(protocol["time_step_policy"], "fixed")
        self.assertEqual(protocol["relaxation_steps"], 5000)
        self.assertEqual(protocol["shear_steps"], 20000)
        self.assertEqual(protocol["record_interval"], 200)
        self.assertIn("name: tiny", self.store.campaign_yaml)

    def test_xarray(self):
        try:
            import xarray  # noqa: F401
        except ImportError:
            self.skipTest("xarray is not installed")
        data = self.store.to_xarray()
        self.assertEqual(dict(data.sizes), {"run": SHEAR_RUNS, "record": RECORDS})
        np.testing.assert_array_equal(data["run"].to_numpy(), RELAXATIONS + np.arange(SHEAR_RUNS))
        np.testing.assert_array_equal(data["strain"].to_numpy(),
                                      self.file["results/series/strain"][()])
        self.assertEqual(data["sigma_yy"].attrs["units"], "Pa")
        self.assertEqual(data["shear_rate"].attrs["units"], "1/s")
        one = data.sel(run=RELAXATIONS + 2)
        self.assertEqual(str(one["id"].item()), self.file["results/runs/id"][RELAXATIONS + 2].decode())


if __name__ == "__main__":
    unittest.main()
