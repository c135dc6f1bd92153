#!/usr/bin/python3
"""Snapshots (protocol.snapshot_interval) in a real store: the rule of which steps take one,
the last one equal to the final configuration, their strains equal to the series', the same
snapshots from 1 rank as from 2, the Python reader, and `orowan export --snapshot K` /
`--all-snapshots` read back with ASE and checked against the store read with h5py.

References: tests/python/snapshots.yaml (shear_steps 20000, record_interval 200,
snapshot_interval 4000: snapshot k at step 4000 (k + 1), 5 per run), docs/store.md.

Environment: OROWAN (the executable), OROWAN_TEST_SNAPSHOT_STORE (a store of snapshots.yaml,
made with 2 ranks), OROWAN_TEST_SNAPSHOT_CAMPAIGN (snapshots.yaml), OROWAN_TEST_STORE (a store
of campaigns/tiny.yaml, without snapshots), OROWAN_TEST_DIRECTORY (where files go).
"""
import os
import shutil
import subprocess
import unittest

os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")
import h5py  # noqa: E402
import numpy as np  # noqa: E402

import orowan  # noqa: E402

OROWAN = os.environ["OROWAN"]
STORE = os.environ["OROWAN_TEST_SNAPSHOT_STORE"]
CAMPAIGN = os.environ["OROWAN_TEST_SNAPSHOT_CAMPAIGN"]
STORE_WITHOUT = os.environ["OROWAN_TEST_STORE"]
DIRECTORY = os.path.join(os.environ["OROWAN_TEST_DIRECTORY"], "snapshot_exports")
SHEAR_STEPS, RECORD_INTERVAL, SNAPSHOT_INTERVAL = 20000, 200, 4000  # snapshots.yaml
FIELDS = ("x", "y", "vx", "vy", "omega", "contacts")


def export(store, run_id, output, *arguments):
    path = os.path.join(DIRECTORY, output)
    result = subprocess.run([OROWAN, "export", store, "--run", run_id, "-o", path, *arguments],
                            capture_output=True, text=True)
    return path, result


class Snapshots(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        os.makedirs(DIRECTORY, exist_ok=True)
        with h5py.File(STORE, "r", locking=False) as store:
            runs = store["results/runs"]
            kinds = runs["kind"][:]
            cls.shear_runs = np.flatnonzero(kinds == 1)
            cls.row = int(cls.shear_runs[3])  # a frictional run (grid order: rate, then mu_p)
            cls.run_id = runs["id"][cls.row].decode()
            cls.count = int(runs["particle_count"][cls.row])
            cls.shear_row = int(runs["shear_row"][cls.row])
            cls.steps_done = runs["steps_done"][:]
            cls.status = runs["status"][:]
            group = store["results/snapshots"]
            cls.step = group["step"][:]
            cls.strain = group["strain"][:]
            cls.time = group["time"][:]
            cls.time_step = runs["time_step"][:]
            cls.snapshot = {name: group[name][:] for name in FIELDS}
            cls.final = {name: store["results/final"][name][:] for name in FIELDS}
            cls.series_strain = store["results/series/strain"][:]
            cls.series_step = store["results/series/step"][:]
            cls.particle_count = runs["particle_count"][:]
            cls.shear_row_of = runs["shear_row"][:]

    def test_every_snapshot_step_is_taken(self):
        expected = SNAPSHOT_INTERVAL * np.arange(1, SHEAR_STEPS // SNAPSHOT_INTERVAL + 1)
        self.assertEqual(self.step.shape, (len(self.shear_runs), SHEAR_STEPS // SNAPSHOT_INTERVAL))
        for row in self.shear_runs:
            self.assertEqual(self.status[row], 2, "done")
            np.testing.assert_array_equal(self.step[self.shear_row_of[row]], expected)
            np.testing.assert_array_equal(self.time[self.shear_row_of[row]],
                                          expected * self.time_step[row])

    def test_last_snapshot_is_the_final_configuration_bit_for_bit(self):
        for row in self.shear_runs:
            shear_row, count = self.shear_row_of[row], self.particle_count[row]
            for name in FIELDS:
                np.testing.assert_array_equal(self.snapshot[name][shear_row, -1, :count],
                                              self.final[name][shear_row, :count], err_msg=name)
            # Beyond particle_count the fill values, as in /results/final.
            self.assertTrue(np.all(np.isnan(self.snapshot["x"][shear_row, :, count:])))
            self.assertTrue(np.all(self.snapshot["contacts"][shear_row, :, count:] == -1))

    def test_strain_is_the_series_strain_at_the_same_step(self):
        for row in self.shear_runs:
            shear_row = self.shear_row_of[row]
            records = self.step[shear_row] // RECORD_INTERVAL - 1  # record r at step 200 (r + 1)
            np.testing.assert_array_equal(self.series_step[shear_row, records],
                                          self.step[shear_row])
            np.testing.assert_array_equal(self.series_strain[shear_row, records],
                                          self.strain[shear_row])

    def test_one_rank_takes_the_same_snapshots_as_two(self):
        directory = os.path.join(DIRECTORY, "one_rank")
        shutil.rmtree(directory, ignore_errors=True)
        os.makedirs(directory)
        subprocess.run([OROWAN, "run", CAMPAIGN], cwd=directory, check=True,
                       capture_output=True)
        with h5py.File(os.path.join(directory, "tiny_snapshots.h5"), "r", locking=False) as one:
            group = one["results/snapshots"]
            for name in FIELDS:
                np.testing.assert_array_equal(group[name][:], self.snapshot[name], err_msg=name)
            np.testing.assert_array_equal(group["step"][:], self.step)
            np.testing.assert_array_equal(group["strain"][:], self.strain)

    def test_reader_returns_the_snapshots(self):
        with orowan.open_store(STORE) as store:
            self.assertTrue(store.has_snapshots)
            self.assertEqual(store.snapshot_count(self.run_id), 5)
            data = store.snapshots(self.run_id)
            self.assertEqual(dict(data.sizes), {"snapshot": 5, "particle": self.count})
            np.testing.assert_array_equal(data["x"].values,
                                          self.snapshot["x"][self.shear_row, :, :self.count])
            np.testing.assert_array_equal(data["step"].values, self.step[self.shear_row])
            np.testing.assert_array_equal(data["strain"].values, self.strain[self.shear_row])
            self.assertEqual(data["x"].attrs["units"], "m")
        with orowan.open_store(STORE_WITHOUT) as store:
            self.assertFalse(store.has_snapshots)
            shear_id = store.runs().query("kind == 'shear'").id.iloc[0]
            self.assertIsNone(store.snapshots(shear_id))
            self.assertEqual(store.snapshot_count(shear_id), 0)

    def test_export_of_one_snapshot_reads_in_ase(self):
        import ase.io

        path, result = export(STORE, self.run_id, "snapshot_2.xyz", "--snapshot", "2")
        self.assertEqual(result.returncode, 0, result.stderr)
        atoms = ase.io.read(path, format="extxyz")
        self.assertEqual(len(atoms), self.count)
        positions = atoms.get_positions()
        np.testing.assert_array_equal(positions[:, 0], self.snapshot["x"][self.shear_row, 2,
                                                                          :self.count])
        np.testing.assert_array_equal(positions[:, 1], self.snapshot["y"][self.shear_row, 2,
                                                                          :self.count])
        np.testing.assert_array_equal(atoms.arrays["omega"],
                                      self.snapshot["omega"][self.shear_row, 2, :self.count])
        self.assertEqual(atoms.info["step"], 3 * SNAPSHOT_INTERVAL)
        self.assertEqual(atoms.info["state"], "snapshot_2")
        self.assertEqual(atoms.info["strain"], self.strain[self.shear_row, 2])

    def test_negative_snapshot_is_the_final_configuration(self):
        import ase.io

        path, result = export(STORE, self.run_id, "snapshot_minus_1.xyz", "--snapshot", "-1")
        self.assertEqual(result.returncode, 0, result.stderr)
        atoms = ase.io.read(path, format="extxyz")
        self.assertEqual(atoms.info["state"], "final")
        np.testing.assert_array_equal(atoms.get_positions()[:, 0],
                                      self.final["x"][self.shear_row, :self.count])

    def test_all_snapshots_are_a_trajectory(self):
        import ase.io

        path, result = export(STORE, self.run_id, "all.xyz", "--all-snapshots")
        self.assertEqual(result.returncode, 0, result.stderr)
        frames = ase.io.read(path, index=":", format="extxyz")
        self.assertEqual(len(frames), 5)
        for k, atoms in enumerate(frames):
            self.assertEqual(len(atoms), self.count)
            self.assertEqual(atoms.info["step"], SNAPSHOT_INTERVAL * (k + 1))
            np.testing.assert_array_equal(atoms.get_positions()[:, 0],
                                          self.snapshot["x"][self.shear_row, k, :self.count])
        path, result = export(STORE, self.run_id, "all.dump", "--all-snapshots", "--format",
                              "lammps-dump")
        self.assertEqual(result.returncode, 0, result.stderr)
        frames = ase.io.read(path, index=":", format="lammps-dump-text")
        self.assertEqual(len(frames), 5)
        np.testing.assert_allclose(frames[4].get_positions()[:, 1],
                                   self.snapshot["y"][self.shear_row, 4, :self.count],
                                   rtol=0, atol=1e-15)

    def test_snapshot_out_of_range_names_the_run_and_its_count(self):
        _, result = export(STORE, self.run_id, "none.xyz", "--snapshot", "5")
        self.assertEqual(result.returncode, 2)
        self.assertIn(f"run {self.run_id} has 5 snapshots", result.stderr)

    def test_store_without_snapshots_refuses_a_snapshot(self):
        with h5py.File(STORE_WITHOUT, "r", locking=False) as store:
            runs = store["results/runs"]
            run_id = runs["id"][int(np.flatnonzero(runs["kind"][:] == 1)[0])].decode()
        _, result = export(STORE_WITHOUT, run_id, "none.xyz", "--snapshot", "0")
        self.assertEqual(result.returncode, 2)
        self.assertIn("no snapshots", result.stderr)


if __name__ == "__main__":
    unittest.main()
