"""Tables of the store as pandas DataFrames, with the datasets' labels in DataFrame.attrs.

A table is a group of equal-length 1-D datasets (one per column, row = run); the dimension
scale `run` among them (the row index) becomes the index. Fixed-length strings are decoded.
"""
import numpy as np
import pandas as pd

# The attributes store_schema.hpp writes on every dataset, copied into .attrs[<label>][column].
LABELS = ("units", "long_name", "description")


def text(value):
    """An HDF5 attribute or string element as str (h5py gives bytes for fixed-length strings)."""
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.ndarray) and value.dtype.kind == "S":
        return value.astype(str)
    return value


def plain(value):
    """A numpy scalar attribute as a Python number or str."""
    value = text(value)
    return value.item() if isinstance(value, np.generic) else value


def labels_of(datasets):
    """{label: {name: value}} of the LABELS attributes of a {name: h5py.Dataset} mapping."""
    return {label: {name: text(dataset.attrs[label]) for name, dataset in datasets.items()
                    if label in dataset.attrs} for label in LABELS}


def is_scale(dataset):
    return text(dataset.attrs.get("CLASS", b"")) == "DIMENSION_SCALE"


def read_table(group, index_name="run"):
    """The 1-D datasets of `group` as a DataFrame (strings decoded), labels in .attrs."""
    columns = {name: dataset for name, dataset in group.items()
               if dataset.ndim == 1 and not is_scale(dataset)}
    frame = pd.DataFrame({name: text(dataset[()]) for name, dataset in columns.items()})
    if index_name in group and is_scale(group[index_name]):
        frame.index = pd.Index(group[index_name][()], name=index_name)
    else:  # a store written before the dimension scales: the row number
        frame.index.name = index_name
    frame.attrs.update(labels_of(columns))
    return frame
