"""`sym` on feature layers, checked with an independent reader (GDAL through pyogrio):
GeoPackage round trips keep geometry, attributes and CRS; a symmetrized GeoPackage has its
sym_* columns; GeoJSONSeq batches stream (peak memory does not grow with the feature count)."""

import json
import os
import resource
import subprocess
import sys

import geopandas as gpd
import numpy as np
import pyogrio
import shapely

import footprints
import symmetry.geopandas


def run(*args, ok=(0,)):
    p = subprocess.run(list(args), capture_output=True, text=True)
    assert p.returncode in ok, (args, p.returncode, p.stderr)
    return p


def test_geopackage_round_trip_with_an_independent_reader(tmp_path, sym_bin):
    gdf = footprints.frame(120)
    gdf.loc[5, "geometry"] = shapely.Point(1, 2)  # a bad feature is copied as it is
    src = tmp_path / "in.geojson"
    gdf.to_file(src, driver="GeoJSON")
    gpkg = tmp_path / "in.gpkg"
    run(sym_bin, "-q", "convert", str(src), str(gpkg))
    # GDAL reads what sym wrote: same layer, CRS, columns, geometry bit for bit.
    assert [name for name, _ in pyogrio.list_layers(gpkg)] == ["in"]
    back = gpd.read_file(gpkg, engine="pyogrio")
    assert back.crs.to_epsg() == 25832
    # (JSON members are unordered: sym writes the columns sorted by name.)
    assert sorted(back.columns) == ["geometry", "height", "kind", "name"]
    assert len(back) == len(gdf)
    assert (back["name"] == gdf["name"]).all() and (back["height"] == gdf["height"]).all()
    assert all(a.equals_exact(b, 0) for a, b in zip(back.geometry, gdf.geometry))
    # And sym reads what GDAL wrote.
    theirs = tmp_path / "gdal.gpkg"
    gdf.to_file(theirs, driver="GPKG", layer="buildings", engine="pyogrio")
    ours = tmp_path / "ours.geojson"
    run(sym_bin, "-q", "convert", str(theirs), str(ours))
    fc = json.loads(ours.read_text())
    assert len(fc["features"]) == len(gdf)
    assert fc["features"][7]["properties"]["name"] == "b7"
    assert "25832" in json.dumps(fc.get("crs"))
    got = shapely.geometry.shape(fc["features"][7]["geometry"])
    assert got.equals_exact(gdf.geometry[7], 0)


def test_symmetrized_geopackage_has_sym_columns_and_the_crs(tmp_path, sym_bin):
    gdf = footprints.frame(80)
    gdf.loc[3, "geometry"] = shapely.Polygon([(0, 0), (10, 10), (10, 0), (0, 10)])
    src = tmp_path / "city.gpkg"
    gdf.to_file(src, driver="GPKG", engine="pyogrio")
    out = tmp_path / "sym.gpkg"
    run(sym_bin, "-q", "symmetrize", str(src), "-o", str(out), ok=(0, 7))
    res = gpd.read_file(out, engine="pyogrio")
    assert res.crs.to_epsg() == 25832 and len(res) == len(gdf)
    for c in symmetry.geopandas.COLUMNS[:-1]:
        assert c in res.columns, c
    assert res.loc[3, "sym_status"] == "invalid_geometry"
    assert res.geometry[3].equals_exact(gdf.geometry[3], 0)
    ok = res["sym_status"] == "optimal"
    assert ok.sum() >= 60
    assert res.geometry[ok].is_valid.all()
    # The Python API gives the same geometries as the CLI on the same features.
    py = symmetry.geopandas.symmetrize(gdf)
    same = [a.equals_exact(b, 1e-9) for a, b in zip(py.geometry[ok], res.geometry[ok])]
    assert all(same)
    assert (py["sym_status"] == res["sym_status"]).all()


def peak_rss_kib(args):
    """Peak resident memory of a child process, in KiB (measured in a fresh interpreter,
    so no earlier child counts)."""
    code = ("import resource, subprocess, sys; "
            "r = subprocess.run(sys.argv[1:], capture_output=True); "
            "print(r.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")
    p = run(sys.executable, "-c", code, *args)
    rc, kib = p.stdout.split()
    assert int(rc) in (0, 7), p.stdout
    return int(kib)


def write_seq(path, n):
    with open(path, "w") as f:
        for i in range(n):
            ring = footprints.ring(i, max_extra=3)
            coords = [list(map(float, p)) for p in ring] + [list(map(float, ring[0]))]
            f.write(json.dumps({"type": "Feature", "id": i, "properties": {"i": i},
                                "geometry": {"type": "Polygon", "coordinates": [coords]}}))
            f.write("\n")


def test_geojsonseq_is_streamed(tmp_path, sym_bin):
    small, big = tmp_path / "small.geojsons", tmp_path / "big.geojsons"
    write_seq(small, 1_000)
    write_seq(big, 8_000)
    fc_big = tmp_path / "big.geojson"
    run(sym_bin, "-q", "convert", str(big), str(fc_big))
    args = ["symmetrize", "--crs", "planar", "--threads", "2", "-q"]
    m_small = peak_rss_kib([sym_bin, *args, str(small), "-o", str(tmp_path / "a.geojsons")])
    m_big = peak_rss_kib([sym_bin, *args, str(big), "-o", str(tmp_path / "b.geojsons")])
    # A FeatureCollection is read whole: the control that the measurement sees growth.
    m_fc = peak_rss_kib([sym_bin, *args, str(fc_big), "-o", str(tmp_path / "c.geojson")])
    grown, control = m_big - m_small, m_fc - m_small
    print(f"peak RSS: 1,000 seq {m_small} KiB, 8,000 seq {m_big} KiB, 8,000 FC {m_fc} KiB")
    assert control > 4_000, (m_small, m_big, m_fc)
    assert grown < 0.25 * control, (m_small, m_big, m_fc)
    n_out = sum(1 for _ in open(tmp_path / "b.geojsons"))
    assert n_out == 8_000
