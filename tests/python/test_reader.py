#!/usr/bin/python3
"""The orowan Python reader (python/orowan) against a real store, checked with h5py directly.

Environment: OROWAN_TEST_STORE (a store of campaigns/tiny.yaml, reduced), PYTHONPATH with the
repository's python/ folder.
"""
import os
import shutil
import tempfile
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
        self.assertTrue((runs["status"] == "done").all())
        self.assertEqual(list(runs["kind"]), ["relaxation"] * RELAXATIONS + ["shear"] * SHEAR_RUNS)
        self.assertEqual(runs["kind"].dtype.name, "category")
        self.assertEqual(list(runs["status"].cat.categories), ["pending", "running", "done", "failed"])
        self.assertEqual(runs.attrs["units"]["shear_rate"], "1/s")
        self.assertEqual(runs.attrs["units"]["L"], "m")
        self.assertIn("long_name", runs.attrs)

    def test_words_are_those_of_the_schema(self):
        # the reader's words must be the meanings the store writes beside each code
        from orowan.tables import CODES
        for name, words in CODES.items():
            description = self.file[f"results/runs/{name}"].attrs["description"].decode()
            self.assertEqual(description, ", ".join(f"{code} {word}" for code, word in
                                                    enumerate(words)))

    def test_codes_carry_their_words(self):
        # CF flag_values (the dataset's dtype) and flag_meanings on each coded column; the
        # built-in words (for older stores) are the same
        from orowan.tables import CODES
        for name, words in CODES.items():
            data = self.file[f"results/runs/{name}"]
            values = data.attrs["flag_values"]
            self.assertEqual(values.dtype, data.dtype)
            np.testing.assert_array_equal(values, np.arange(len(words)))
            self.assertEqual(data.attrs["flag_meanings"].decode().split(), list(words))

    def test_words_come_from_the_file(self):
        # a copy whose words are changed reads with the new words; one without the attributes
        # (a store written before them) with the built-in ones
        with tempfile.TemporaryDirectory() as directory:
            copy = os.path.join(directory, "copy.h5")
            shutil.copy(STORE, copy)
            with h5py.File(copy, "r+", locking=False) as file:
                file["results/runs/kind"].attrs["flag_meanings"] = np.bytes_("relax sheared")
                del file["results/runs/status"].attrs["flag_values"]
                del file["results/runs/status"].attrs["flag_meanings"]
            with orowan.open_store(copy) as store:
                runs = store.runs()
            self.assertEqual(list(runs["kind"].cat.categories), ["relax", "sheared"])
            self.assertEqual(list(runs["kind"]),
                             ["relax"] * RELAXATIONS + ["sheared"] * SHEAR_RUNS)
            self.assertEqual(list(runs["status"].cat.categories),
                             ["pending", "running", "done", "failed"])
            self.assertEqual(list(runs["status"]), list(self.store.runs()["status"]))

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
        self.assertEqual(series["step"].dtype, np.int64)
        self.assertEqual(series["dislocation_count"].dtype, np.int64)
        np.testing.assert_array_equal(series["step"].to_numpy(),
                                      self.file["results/series/step"][3, :length])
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

    def test_csv_units_beside_the_table(self):
        # make_tiny_store.sh reduced with --csv tiny.csv: the units are in tiny.units.csv
        import csv
        folder = os.path.dirname(STORE)
        with open(os.path.join(folder, "tiny.csv")) as table:
            header = next(csv.reader(table))
        with open(os.path.join(folder, "tiny.units.csv")) as sidecar:
            units = {row["column"]: row["units"] for row in csv.DictReader(sidecar)}
        self.assertEqual(list(units), header)
        self.assertEqual(units["shear_rate"], "1/s")
        self.assertEqual(units["sigma_yy"], "Pa")
        self.assertEqual(units["friction"], "1")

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
        self.assertEqual(data["step"].dtype, np.int64)
        self.assertEqual(data["dislocation_count"].dtype, np.int64)
        self.assertEqual(int(data["step"][0, -1]), int(self.file["results/series/step"][0, -1]))
        self.assertTrue((data["kind"] == "shear").all())
        one = data.sel(run=RELAXATIONS + 2)
        self.assertEqual(str(one["id"].item()), self.file["results/runs/id"][RELAXATIONS + 2].decode())


if __name__ == "__main__":
    unittest.main()
