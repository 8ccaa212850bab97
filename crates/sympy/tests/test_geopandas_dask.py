"""symmetry.geopandas.symmetrize keeps index, columns and CRS; the Dask example on a
LocalCluster of 2 worker processes gives the serial run's geometries."""

import os
import sys

import numpy as np
import pandas as pd
import pytest
import shapely

import footprints
import symmetry
import symmetry.geopandas


def test_geodataframe_columns_index_and_crs():
    gdf = footprints.frame(60)
    gdf.index = pd.Index([f"k{i}" for i in range(60)], name="key")
    gdf.loc["k4", "geometry"] = shapely.Point(0, 0)
    out = symmetry.geopandas.symmetrize(gdf)
    assert out.crs == gdf.crs and out.index.equals(gdf.index)
    assert list(out.columns) == list(gdf.columns) + list(symmetry.geopandas.COLUMNS)
    assert (out[["name", "kind", "height"]] == gdf[["name", "kind", "height"]]).all().all()
    assert out.loc["k4", "sym_status"] == "unsupported"
    assert out.loc["k4", "geometry"].equals(gdf.loc["k4", "geometry"])
    assert pd.isna(out.loc["k4", "sym_max_move"]) and out.loc["k4", "sym_error"]
    ok = out["sym_status"] == "optimal"
    assert ok.sum() >= 45
    assert (out.loc[ok, "sym_max_move"] >= 0).all()
    assert out.loc[ok, "sym_pairs"].min() >= 1
    assert out.loc[ok, "sym_valid"].all()
    assert out.geometry[ok].is_valid.all()
    many = symmetry.symmetrize_many(list(gdf.geometry))
    assert [r.geometry.wkb for r in many] == [g.wkb for g in out.geometry]
    # The input frame is untouched.
    assert "sym_status" not in gdf.columns


def test_a_geographic_frame_is_solved_in_metres():
    metric = footprints.frame(12)
    gdf = metric.to_crs("EPSG:4326")
    out = symmetry.geopandas.symmetrize(gdf)
    flat = symmetry.geopandas.symmetrize(metric)
    ok = (out["sym_status"] == "optimal") & (flat["sym_status"] == "optimal")
    assert ok.sum() >= 8
    # On the ground the moves are those of the UTM frame (scale 0.9996 there; the grid's
    # rotation against north can change a sweep's pick, so most, not all, agree).
    same = np.isclose(out.loc[ok, "sym_max_move"], flat.loc[ok, "sym_max_move"], rtol=0.02)
    assert same.sum() >= 0.75 * ok.sum(), (out["sym_max_move"], flat["sym_max_move"])


def test_dask_localcluster_equals_the_serial_run():
    pytest.importorskip("dask_geopandas")
    from distributed import Client, LocalCluster

    sys.path.insert(0, footprints.__file__.rsplit(os.sep, 1)[0])
    import dask_footprints

    gdf = footprints.frame(400, seed=9)
    serial = symmetry.geopandas.symmetrize(gdf)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        dist = dask_footprints.symmetrize_dask(gdf, client, npartitions=8)
    dist = dist.loc[serial.index]
    assert [g.wkb for g in dist.geometry] == [g.wkb for g in serial.geometry]
    assert (dist["sym_status"] == serial["sym_status"]).all()
    assert dist.crs == serial.crs
    assert (serial["sym_status"] == "optimal").sum() >= 300
