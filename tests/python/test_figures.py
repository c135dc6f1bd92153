#!/usr/bin/python3
"""The figures module (python/orowan/figures) on a real reduced store: every figure drawn, the
series read at the store's shear rows, and the dislocation core found with the kernel's link
distance 1.5 b = 1.5 (1 - alpha) d, from the store's attribute or, in an older store, the
kernel's formula.

Environment: OROWAN_TEST_STORE (a store of campaigns/tiny.yaml, reduced), OROWAN_TEST_DIRECTORY
(scratch), PYTHONPATH with the repository's python/ folder.
"""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from unittest import mock

os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")
import h5py  # noqa: E402
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import orowan  # noqa: E402
import orowan.figures  # noqa: E402
from orowan.figures import catalogue, configuration  # noqa: E402
from orowan.figures.groups import Reference  # noqa: E402
from orowan.figures.source import FigureData  # noqa: E402
from orowan.store import SHEAR  # noqa: E402

STORE = os.environ["OROWAN_TEST_STORE"]
SCRATCH = os.environ.get("OROWAN_TEST_DIRECTORY", tempfile.gettempdir())
DIAMETER = 1.0e-3  # campaigns/tiny.yaml


def kernel_link_distance(alpha, diameter):
    """kernel/simulation.cpp: core_link_distance_over_b (1.5) * (1 - alpha) * d."""
    return 1.5 * (1.0 - alpha) * diameter


class Figures(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.mkdtemp(prefix="figures_", dir=SCRATCH)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.work)

    def copy_of_store(self, name):
        path = os.path.join(self.work, name)
        shutil.copy(STORE, path)
        return path

    def test_every_figure_is_drawn(self):
        directory = os.path.join(self.work, "drawn")
        with orowan.open_store(STORE) as store:
            written = orowan.figures.draw_figures(store, directory, formats=("png",))
        expected = sorted(f"{name}.png" for name in orowan.figures.FIGURES)
        self.assertEqual(sorted(os.path.basename(path) for path in written), expected)
        self.assertEqual(sorted(os.listdir(directory)), expected)
        for name in expected:
            self.assertGreater(os.path.getsize(os.path.join(directory, name)), 2000, name)

    def test_the_catalogue_is_the_list(self):
        with orowan.open_store(STORE) as store:
            self.assertEqual(tuple(catalogue.make_all(FigureData(store))),
                             orowan.figures.FIGURES)

    def test_series_at_the_stored_shear_row(self):
        with orowan.open_store(STORE) as store, h5py.File(STORE, "r", locking=False) as file:
            data = FigureData(store)
            run_row = int(data.reduced["run_row"][-1])
            shear_row = int(file["results/runs/shear_row"][run_row])
            length = int(file["results/runs/series_length"][run_row])
            np.testing.assert_array_equal(data.series(run_row, "sigma_xy"),
                                          file["results/series/sigma_xy"][shear_row, :length])

    def test_the_store_records_the_kernels_link_distance(self):
        with h5py.File(STORE, "r", locking=False) as file:
            self.assertEqual(file["campaign"].attrs["core_link_distance_over_b"], 1.5)
        with orowan.open_store(STORE) as store:
            self.assertEqual(store.core_link_distance_over_b, 1.5)
            self.assertNotIn("core_link_distance_over_b", store.protocol)
            self.check_kernel_formula(store)

    def test_an_older_store_falls_back_to_the_kernels_formula(self):
        path = self.copy_of_store("without_link_distance.h5")
        with h5py.File(path, "r+") as file:
            del file["campaign"].attrs["core_link_distance_over_b"]
        with orowan.open_store(path) as store:
            self.assertEqual(store.core_link_distance_over_b, 1.5)
            self.check_kernel_formula(store)

    def check_kernel_formula(self, store):
        runs = store.runs()
        self.assertEqual(store.material["diameter"], DIAMETER)
        for run in runs.index[runs["kind"] == SHEAR]:
            alpha = runs["alpha"].loc[run]
            self.assertAlmostEqual(store.core_link_distance(int(run)) / DIAMETER,
                                   kernel_link_distance(alpha, DIAMETER) / DIAMETER, places=12)

    def test_the_configuration_finds_the_core_as_the_kernel_does(self):
        reaches = []

        def recording(x, y, candidates, length, reach):
            reaches.append(reach)
            return np.flatnonzero(candidates)

        with orowan.open_store(STORE) as store:
            data = FigureData(store)
            reference = Reference(data.reduced)
            _, run_row, _ = configuration.final_state(data, reference)
            with mock.patch.object(configuration, "largest_cluster", recording):
                plt.close(configuration.configuration(data, reference))
        alpha = data.runs["alpha"][run_row]
        self.assertEqual(len(reaches), 1)
        self.assertAlmostEqual(reaches[0] / DIAMETER,
                               kernel_link_distance(alpha, DIAMETER) / DIAMETER, places=12)

    def test_links_shorter_than_the_reach_make_one_cluster(self):
        def largest_of_a_row(gap):  # four defects in a row, `gap` apart, reach 1.5 (b = 1)
            x = np.arange(4) * gap
            return configuration.largest_cluster(x, np.zeros(4), np.ones(4, dtype=bool),
                                                 100.0, 1.5).size

        self.assertEqual(largest_of_a_row(1.45), 4)
        self.assertEqual(largest_of_a_row(1.55), 1)

    def test_a_store_not_reduced_is_refused(self):
        path = self.copy_of_store("not_reduced.h5")
        with h5py.File(path, "r+") as file:
            del file["results/reduced"]
        completed = subprocess.run([sys.executable, "-m", "orowan.figures", path, "--out",
                                    os.path.join(self.work, "refused")],
                                   capture_output=True, text=True)
        self.assertNotEqual(completed.returncode, 0)
        self.assertIn("no /results/reduced: run `orowan reduce", completed.stderr)


if __name__ == "__main__":
    unittest.main()
