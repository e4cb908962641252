"""Reads swesph's output files the way a user does, with Debian's xarray, and checks what a user relies on.

Usage: check_outputs.py PROFILE.nc STANDARD_NAMES.csv START_TIME
  PROFILE.nc          the profile file; <stem>_stations.nc, _envelope.nc and _particles.nc beside it are read too
  STANDARD_NAMES.csv  data/cf_standard_names_v83_used.csv (standard name, canonical units, from CF table v83)
  START_TIME          the case's output.start_time, e.g. "2024-05-01 06:00:00"
Exits non-zero with a message on the first failed check; prints "ok" otherwise.
"""
import csv
import pathlib
import sys

import numpy as np
import xarray as xr

profile_path = pathlib.Path(sys.argv[1])
names_path = pathlib.Path(sys.argv[2])
start = np.datetime64(sys.argv[3].replace(" ", "T"), "ns")


def companion(suffix):
    return profile_path.with_name(f"{profile_path.stem}_{suffix}{profile_path.suffix}")


with open(names_path) as f:
    canonical = {row["standard_name"]: row["canonical_units"]
                 for row in csv.DictReader(line for line in f if not line.startswith("#"))}
# UDUNITS spellings of the same unit as the table's canonical one.
equivalent = {"degrees_east": "degree_east", "degrees_north": "degree_north"}


def check_standard_names(ds, label):
    for name, variable in ds.variables.items():
        standard_name = variable.attrs.get("standard_name")
        if standard_name is None:
            continue
        assert standard_name in canonical, f"{label}: {name} has standard_name {standard_name}, not in the CF table"
        units = variable.encoding.get("units", variable.attrs.get("units"))
        if standard_name == "time":
            assert str(units).startswith("seconds since"), f"{label}: {name} units {units}"
            continue
        units = equivalent.get(units, units)
        assert units == canonical[standard_name], \
            f"{label}: {name} units {units!r}, the CF table's canonical units are {canonical[standard_name]!r}"


# --- profiles -----------------------------------------------------------------------------------------------------
with xr.open_dataset(profile_path, decode_cf=True) as ds:
    check_standard_names(ds, "profile")
    assert ds.attrs["Conventions"] == "CF-1.8 UGRID-1.0", ds.attrs["Conventions"]
    for attribute in ("title", "source", "history", "references"):
        assert ds.attrs.get(attribute), f"profile: global attribute {attribute} missing"
    assert "sha256" in ds.attrs["source"], ds.attrs["source"]
    assert ds.time.dtype.kind == "M", ds.time.dtype
    assert ds.time.values[0] == start, (ds.time.values[0], start)
    assert (np.diff(ds.time.values) > np.timedelta64(0, "ns")).all()
    for name in ("water_depth", "water_surface_elevation", "velocity", "discharge", "froude_number", "wet"):
        assert name in ds, f"profile: {name} missing"
        assert "units" in ds[name].attrs and "long_name" in ds[name].attrs, name
    assert ds.mesh1d.attrs["cf_role"] == "mesh_topology"
    assert ds.mesh1d_edge_nodes.shape == (ds.sizes["chainage"] - 1, 2)
    # Georeferenced: lon/lat near the case's 48.2 N 16.3 E, node coordinates on the polyline.
    if "lon" in ds:
        assert 16.0 < float(ds.lon.min()) and float(ds.lon.max()) < 16.7, (float(ds.lon.min()), float(ds.lon.max()))
        assert 48.0 < float(ds.lat.min()) and float(ds.lat.max()) < 48.4
        assert "crs_wkt" in ds.crs.attrs and ds.water_depth.attrs["grid_mapping"] == "crs"
    # sel by chainage and time: still water upstream at t = 0, the shock region later.
    first = ds.isel(time=0)
    assert abs(float(first.water_depth.sel(chainage=100.0)) - 4.0) < 1e-3, float(first.water_depth.sel(chainage=100.0))
    assert abs(float(first.water_depth.sel(chainage=1500.0)) - 1.0) < 1e-3
    last = ds.sel(time=ds.time.values[-1])
    peak = float(last.water_depth.sel(chainage=1000.0))
    assert abs(peak - 2.20699) < 0.05, f"Stoker middle state 2.207 m, got {peak}"
    froude = float(last.froude_number.sel(chainage=1000.0))
    assert abs(froude - abs(float(last.velocity.sel(chainage=1000.0))) / np.sqrt(9.81 * peak)) < 1e-5, froude
    # volume ledger present, in double
    assert ds.water_volume.dtype == np.float64

# --- stations -----------------------------------------------------------------------------------------------------
with xr.open_dataset(companion("stations"), decode_cf=True) as st:
    check_standard_names(st, "stations")
    assert st.attrs["featureType"] == "timeSeries"
    names = [n.decode() if isinstance(n, bytes) else str(n) for n in st.station_name.values]
    assert names == ["weir_upstream", "bridge", "village"], names
    bridge = st.isel(station=names.index("bridge"))
    assert st.time.values[0] == start
    # the bore passes the bridge (chainage 1000 m) after ~34 s: 1 m before, about 2.2 m after
    # samples fall at the first step end at or after each second: select the nearest
    before = float(bridge.water_depth.sel(time=start + np.timedelta64(10, "s"), method="nearest"))
    after = float(bridge.water_depth.sel(time=start + np.timedelta64(55, "s"), method="nearest"))
    steps = np.diff(st.time.values) / np.timedelta64(1, "s")
    assert (steps > 0.9).all() and (steps < 1.1).all(), steps  # one sample per second, give or take a step
    assert abs(before - 1.0) < 1e-3 and abs(after - 2.20699) < 0.05, (before, after)

# --- envelope -----------------------------------------------------------------------------------------------------
with xr.open_dataset(companion("envelope"), decode_cf=True) as env:
    check_standard_names(env, "envelope")
    arrival = env.arrival_time.sel(chainage=1100.0).values
    # Stoker's shock reaches 1100 m at 800 + 5.892 t = 1100: t = 50.9 s
    expected = start + np.timedelta64(int(50.9e9), "ns")
    assert abs((arrival - expected) / np.timedelta64(1, "s")) < 1.5, (arrival, expected)
    assert np.isnat(env.arrival_time.sel(chainage=1900.0).values), "the front never reaches 1900 m"
    assert abs(float(env.max_water_depth.sel(chainage=100.0)) - 4.0) < 1e-3

# --- particles ----------------------------------------------------------------------------------------------------
with xr.open_dataset(companion("particles"), decode_cf=True) as pt:
    check_standard_names(pt, "particles")
    assert pt.attrs["featureType"] == "trajectory"
    assert pt.sizes["trajectory"] == 2000, dict(pt.sizes)
    snapshots = np.unique(pt.time.values)
    assert len(snapshots) == 4, snapshots  # 0, 20, 40, 60 s
    # spatial coordinates of every observation (CF Table 9.1): on the UTM centreline, near 48.2 N 16.4 E
    assert {"time", "lat", "lon", "x", "y", "chainage"} <= set(pt.velocity.coords), list(pt.velocity.coords)
    assert 600000.0 <= float(pt.x.min()) and float(pt.x.max()) <= 601400.0
    assert 16.0 < float(pt.lon.min()) and float(pt.lon.max()) < 16.7 and 48.0 < float(pt.lat.min()) < 48.4
    one = pt.where(pt.trajectory_index == 0, drop=True)
    assert one.sizes["obs"] == 4 and (np.diff(one.time.values) > np.timedelta64(0, "ns")).all()
print("ok")
