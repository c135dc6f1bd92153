"""Read an orowan store (one HDF5 file per campaign; docs/store.md) into pandas and xarray.

    import orowan
    store = orowan.open_store("paper.h5")
    runs = store.runs()              # pandas DataFrame of /results/runs, one row per run
    series = store.series(run_id)    # one shear run's records (series_length rows)
    units = series.attrs["units"]    # {"sigma_xy": "Pa", ...}, from the `units` attributes
    data = store.to_xarray()         # every series as an xarray Dataset, dims (run, record)
    frames = store.snapshots(run_id) # a shear run's snapshots, dims (snapshot, particle)

Needs h5py, numpy and pandas (Debian: python3-h5py python3-pandas); to_xarray and snapshots need xarray
(python3-xarray). The study's figures: orowan.figures (`python3 -m orowan.figures STORE --out DIR`,
matplotlib).
"""
from orowan.store import Store, open_store

__all__ = ["Store", "open_store"]
