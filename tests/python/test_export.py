#!/usr/bin/python3
"""`orowan export` of a real store: the extended XYZ read back with ASE, the LAMMPS dump parsed,
both checked against the store read with h5py (particle count, positions, velocities, spin,
contacts, types, cell).

Environment: OROWAN (the executable), OROWAN_TEST_STORE (a store of campaigns/tiny.yaml),
OROWAN_TEST_DIRECTORY (where the exported files go).
"""
import os
import subprocess
import unittest

os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")
import h5py  # noqa: E402
import numpy as np  # noqa: E402

OROWAN = os.environ["OROWAN"]
STORE = os.environ["OROWAN_TEST_STORE"]
DIRECTORY = os.environ["OROWAN_TEST_DIRECTORY"]
RELAXATIONS = 2  # campaigns/tiny.yaml
MOBILE, BOTTOM_WALL, TOP_WALL = 1, 2, 3


def export(run_id, output, *arguments):
    path = os.path.join(DIRECTORY, output)
    subprocess.run([OROWAN, "export", STORE, "--run", run_id, "-o", path, *arguments],
                   check=True)
    return path


class Export(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with h5py.File(STORE, "r", locking=False) as store:
            runs = store["results/runs"]
            cls.row = RELAXATIONS + 5
            cls.run_id = runs["id"][cls.row].decode()
            cls.count = int(runs["particle_count"][cls.row])
            cls.cells_x = int(runs["N_x"][cls.row])
            cls.length = float(runs["L"][cls.row])
            cls.relaxation = int(runs["relaxation_index"][cls.row])
            shear_row = int(runs["shear_row"][cls.row])
            cls.final = {name: store["results/final"][name][shear_row, :cls.count]
                         for name in ("x", "y", "vx", "vy", "omega", "contacts")}
            cls.relaxed_x = store["results/relaxed/x"][cls.relaxation, :cls.count]
            cls.steps_done = int(runs["steps_done"][cls.row])

    def expected_types(self):
        types = np.full(self.count, MOBILE)
        types[:self.cells_x] = BOTTOM_WALL
        types[self.count - self.cells_x - 1:] = TOP_WALL
        return types

    def test_extended_xyz_reads_in_ase(self):
        import ase.io

        atoms = ase.io.read(export(self.run_id, "final.xyz", "--format", "xyz"), format="extxyz")
        self.assertEqual(len(atoms), self.count)
        positions = atoms.get_positions()
        np.testing.assert_array_equal(positions[:, 0], self.final["x"])
        np.testing.assert_array_equal(positions[:, 1], self.final["y"])
        np.testing.assert_array_equal(positions[:, 2], 0.0)
        velocities = atoms.arrays["velo"]
        np.testing.assert_array_equal(velocities[:, 0], self.final["vx"])
        np.testing.assert_array_equal(velocities[:, 1], self.final["vy"])
        np.testing.assert_array_equal(atoms.arrays["omega"], self.final["omega"])
        np.testing.assert_array_equal(atoms.arrays["contacts"], self.final["contacts"])
        np.testing.assert_array_equal(atoms.arrays["type"], self.expected_types())
        self.assertAlmostEqual(atoms.cell[0, 0], self.length, delta=1e-12 * self.length)
        self.assertEqual(list(atoms.pbc), [True, False, False])
        self.assertEqual(atoms.info["run"], self.run_id)
        self.assertEqual(atoms.info["step"], self.steps_done)

    def test_relaxed_state_of_a_shear_run(self):
        import ase.io

        path = export(self.run_id, "relaxed.xyz", "--state", "relaxed")
        atoms = ase.io.read(path, format="extxyz")
        np.testing.assert_array_equal(atoms.get_positions()[:, 0], self.relaxed_x)
        self.assertEqual(atoms.info["state"], "relaxed")

    def test_lammps_dump(self):
        path = export(self.run_id, "final.dump", "--format", "lammps-dump")
        with open(path) as dump:
            lines = dump.read().splitlines()
        self.assertEqual(lines[0], "ITEM: TIMESTEP")
        self.assertEqual(int(lines[1]), self.steps_done)
        self.assertEqual(int(lines[3]), self.count)
        self.assertEqual(lines[4], "ITEM: BOX BOUNDS pp ff pp")
        self.assertEqual(float(lines[5].split()[1]), self.length)
        header = lines[8].split()[2:]
        self.assertEqual(header, ["id", "type", "x", "y", "z", "vx", "vy", "vz", "omegaz",
                                  "radius", "contacts"])
        table = np.array([line.split() for line in lines[9:]], dtype=float)
        self.assertEqual(table.shape, (self.count, len(header)))
        np.testing.assert_array_equal(table[:, 0], np.arange(1, self.count + 1))
        np.testing.assert_array_equal(table[:, 1], self.expected_types())
        np.testing.assert_array_equal(table[:, 2], self.final["x"])
        np.testing.assert_array_equal(table[:, 3], self.final["y"])
        np.testing.assert_array_equal(table[:, 8], self.final["omega"])

    def test_lammps_dump_reads_in_ase(self):
        import ase.io

        atoms = ase.io.read(export(self.run_id, "ase.dump", "--format", "lammps-dump"),
                            format="lammps-dump-text")
        self.assertEqual(len(atoms), self.count)
        np.testing.assert_allclose(atoms.get_positions()[:, 0], self.final["x"],
                                   rtol=0, atol=1e-15)
        np.testing.assert_allclose(atoms.get_positions()[:, 1], self.final["y"],
                                   rtol=0, atol=1e-15)
        self.assertEqual(list(atoms.pbc), [True, False, True])

    def test_unknown_run_is_refused(self):
        result = subprocess.run([OROWAN, "export", STORE, "--run", "0000000000000000", "-o",
                                 os.path.join(DIRECTORY, "none.xyz")], capture_output=True)
        self.assertEqual(result.returncode, 2)


if __name__ == "__main__":
    unittest.main()
