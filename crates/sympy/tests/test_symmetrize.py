"""symmetry.symmetrize / symmetrize_many: answers checked independently (the output is
mirror symmetric about the reported axis, by reflecting its vertices), bad input gives
statuses or exceptions, serial = parallel = any thread count."""

import math

import numpy as np
import pytest
import shapely

import footprints
import symmetry


def reflect(points, point, direction):
    p = np.asarray(point, float)
    d = np.asarray(direction, float)
    d = d / np.linalg.norm(d)
    v = np.asarray(points, float) - p
    along = v @ d
    return p + 2 * np.outer(along, d) - v


def mirror_gap(geom, report):
    """Largest distance from a reflected output vertex to the nearest output vertex."""
    ring = np.asarray(geom.exterior.coords)[:-1]
    axis = report["axis"]
    r = reflect(ring, axis["point"], axis["direction"])
    d = np.linalg.norm(r[:, None, :] - ring[None, :, :], axis=2)
    return d.min(axis=1).max()


HOUSE = shapely.Polygon([(0, 0), (10, 0.3), (10.2, 6), (5, 9), (-0.2, 6.1)])


def test_an_asymmetric_house_comes_back_mirror_symmetric():
    r = symmetry.symmetrize(HOUSE)
    assert r.ok and r.status == "optimal"
    assert r.geometry.is_valid and r.valid
    assert mirror_gap(r.geometry, r.report) < 1e-9
    assert r.pairs >= 2
    # The report is the CLI's report line.
    assert r.report["command"] == "symmetrize" and r.report["outcome"] == "optimal"
    assert r.report["mirror_certificate"]["holds"] is True
    # Moves: what the vertices really moved (max over vertices, same order here).
    a = np.asarray(HOUSE.exterior.coords)[:-1]
    b = np.asarray(r.geometry.exterior.coords)[:-1]
    assert len(a) == len(b)
    assert math.isclose(np.linalg.norm(a - b, axis=1).max(), r.max_move, rel_tol=1e-9)
    assert r.properties()["sym_status"] == "optimal"


def test_max_move_bounds_every_vertex():
    free = symmetry.symmetrize(HOUSE)
    assert free.max_move > 0.1
    r = symmetry.symmetrize(HOUSE, max_move=0.1)
    assert r.ok and r.geometry.is_valid
    a = np.asarray(HOUSE.exterior.coords)[:-1]
    b = np.asarray(r.geometry.exterior.coords)[:-1]
    assert np.linalg.norm(a - b, axis=1).max() <= 0.1 + 1e-9
    assert r.max_move <= 0.1 + 1e-9
    many = symmetry.symmetrize_many([HOUSE, HOUSE], max_move=0.1)
    assert [m.geometry.wkb for m in many] == [r.geometry.wkb] * 2


def test_geo_interface_objects_and_dicts_give_the_same_answer():
    class Thing:
        __geo_interface__ = shapely.geometry.mapping(HOUSE)

    want = symmetry.symmetrize(HOUSE).geometry.wkb
    assert symmetry.symmetrize(Thing()).geometry.wkb == want
    assert symmetry.symmetrize(shapely.geometry.mapping(HOUSE)).geometry.wkb == want


def test_a_square_is_a_fixed_point_and_multipolygons_work():
    sq = shapely.Polygon([(0, 0), (4, 0), (4, 4), (0, 4)])
    r = symmetry.symmetrize(sq)
    assert r.ok and r.max_move < 1e-9
    mp = shapely.MultiPolygon([HOUSE, shapely.affinity.translate(HOUSE, 30, 0)])
    r = symmetry.symmetrize(mp)
    assert r.ok and r.geometry.geom_type == "MultiPolygon" and len(r.geometry.geoms) == 2


BAD = {
    "nan": shapely.Polygon([(0, 0), (10, 0), (math.nan, 5), (0, 10)]),
    "empty": shapely.Polygon(),
    "point": shapely.Point(3, 4),
    "bowtie": shapely.Polygon([(0, 0), (10, 10), (10, 0), (0, 10)]),
}
STATUS = {"nan": "invalid_geometry", "empty": "empty", "point": "unsupported",
          "bowtie": "invalid_geometry"}


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_input_raises_invalid_geometry(name):
    with pytest.raises(symmetry.InvalidGeometry) as e:
        symmetry.symmetrize(BAD[name])
    assert STATUS[name] in str(e.value)


def test_bad_input_in_a_batch_gets_statuses_and_the_rest_is_processed():
    good = footprints.polygons(40)
    geoms = list(good)
    for k, name in enumerate(sorted(BAD)):
        geoms.insert(k * 10, BAD[name])
    geoms.insert(3, None)
    geoms.insert(7, "not a geometry")
    rs = symmetry.symmetrize_many(geoms)
    assert len(rs) == len(geoms)
    for g, r in zip(geoms, rs):
        name = next((n for n, b in BAD.items() if b is g), None)
        if name is not None:
            assert r.status == STATUS[name] and r.error and not r.ok
            assert r.geometry is g  # the input, kept
            assert r.report["outcome"] == r.status
        elif g is None:
            assert r.status == "empty" and r.geometry is None
        elif isinstance(g, str):
            assert r.status == "unreadable" and "no geometry" in r.error
        else:
            assert r.status in ("optimal", "invalid_output"), r.error
    assert sum(r.ok for r in rs) >= 30


def test_options_are_checked_and_named():
    for kw, word in [({"lam": 0}, "lam"), ({"lam": math.inf}, "lam"), ({"hv": 50}, "hv"),
                     ({"time_limit": -1}, "time_limit"), ({"axis": "diagonal"}, "axis"),
                     ({"axis": math.nan}, "axis"), ({"axis": True}, "axis"),
                     ({"max_move": 0}, "max_move"), ({"max_move": math.nan}, "max_move"),
                     ({"max_move": math.inf}, "max_move")]:
        with pytest.raises(symmetry.OptionError, match=word):
            symmetry.symmetrize(HOUSE, **kw)
        with pytest.raises(symmetry.OptionError, match=word):
            symmetry.symmetrize_many([HOUSE], **kw)
    with pytest.raises(symmetry.OptionError, match="threads"):
        symmetry.symmetrize_many([HOUSE, HOUSE], threads=0)
    assert issubclass(symmetry.OptionError, ValueError)
    assert issubclass(symmetry.InvalidGeometry, ValueError)


def test_options_change_the_answer():
    y = symmetry.symmetrize(HOUSE, axis="y")
    assert abs(y.axis_deg) < 1e-9
    a30 = symmetry.symmetrize(HOUSE, axis=30.0)
    assert abs(a30.axis_deg - 30.0) < 1e-9
    small = symmetry.symmetrize(HOUSE, lam=1e-6)
    assert small.pairs is None or small.pairs <= symmetry.symmetrize(HOUSE).pairs
    paper = symmetry.symmetrize(HOUSE, paper=True)
    assert paper.report["outcome"] in ("optimal", "invalid_output")


def test_serial_many_and_threads_are_identical():
    geoms = footprints.polygons(150, seed=3)
    serial = []
    for g in geoms:
        try:
            serial.append(symmetry.symmetrize(g, time_limit=symmetry.BATCH_TIME_LIMIT_S).geometry.wkb)
        except symmetry.InvalidGeometry:
            serial.append(None)
    for threads in (1, 2, 3, None):
        many = [r.geometry.wkb for r in symmetry.symmetrize_many(geoms, threads=threads)]
        assert many == serial, threads


def test_geographic_coordinates_move_in_metres():
    # A footprint at 47° N in degrees: solved on the ground, moves are metres.
    ring = footprints.ring(1) - [500_000.0, 5_200_000.0]
    k = math.pi * 6_371_008.8 / 180
    lonlat = np.column_stack([8.5 + ring[:, 0] / (k * math.cos(math.radians(47))),
                              47 + ring[:, 1] / k])
    g = shapely.Polygon(lonlat)
    m = symmetry.symmetrize(g, geographic=True)
    d = symmetry.symmetrize(g)
    # The same footprint in metres, solved planar: the same answer (the local frame's
    # scale error over 40 m is ~1e-5).
    flat = symmetry.symmetrize(shapely.Polygon(ring))
    assert m.ok and flat.ok and m.pairs == flat.pairs
    assert math.isclose(m.max_move, flat.max_move, rel_tol=1e-3), (m.max_move, flat.max_move)
    assert m.report["frame"]["kind"] == "local_metric"
    # Solved in degrees, the moves are degrees (1e-3 degrees is ~100 m).
    assert d.max_move is None or d.max_move < 1e-3


def test_detect_exact_shapes_and_points():
    sq = shapely.Polygon([(0, 0), (2, 0), (2, 2), (0, 2)])
    assert symmetry.detect_exact(sq)["group"]["name"] == "D4"
    rect = [(0, 0), (2, 0), (2, 1), (0, 1)]
    assert symmetry.detect_exact(rect)["group"]["name"] == "D2"
    assert symmetry.detect_exact(np.array(rect))["group"]["name"] == "D2"
    cube = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
    assert symmetry.detect_exact(cube, axis=[0.5, 0.5, 0, 0, 0, 1])["group"]["name"] == "C4v"
    # Without an axis, a 3D set gets its whole point group.
    assert symmetry.detect_exact(cube)["group"] == {"name": "Oh", "order": 48}
    with pytest.raises(symmetry.InvalidGeometry):
        symmetry.detect_exact([(0, 0), (math.nan, 1), (1, 1)])
    with pytest.raises(symmetry.InvalidGeometry):
        symmetry.detect_exact(shapely.Point(1, 1))
    with pytest.raises(symmetry.InvalidGeometry):
        symmetry.detect_exact([[0, 0, 0, 0]])


def test_detect_approx_finds_a_noisy_square():
    rng = np.random.default_rng(5)
    pts = np.array([(1, 1), (-1, 1), (-1, -1), (1, -1)]) + rng.normal(0, 1e-3, (4, 2))
    rep = symmetry.detect_approx(pts)
    names = [g["group"]["name"] for g in rep["groupings"]]
    assert "D4" in names, names
    with pytest.raises(symmetry.InvalidGeometry):
        symmetry.detect_approx([(0, 0), (1, math.inf)])
    with pytest.raises(symmetry.OptionError, match="max_groupings"):
        symmetry.detect_approx(pts, max_groupings=0)


def test_detect_approx_maps_points_only_onto_their_own_label():
    # A regular hexagon: D6 unlabelled; alternate labels leave D3.
    pts = [(math.cos(k * math.pi / 3), math.sin(k * math.pi / 3)) for k in range(6)]
    plain = symmetry.detect_approx(pts)
    assert plain["groupings"][0]["group"]["name"] == "D6"
    rep = symmetry.detect_approx(pts, labels=["C", "N"] * 3)
    assert rep["groupings"][0]["group"]["name"] == "D3"
    with pytest.raises(symmetry.OptionError, match="labels"):
        symmetry.detect_approx(pts, labels=["C"] * 5)


def test_symmetrize_enforces_a_group():
    # A noisy regular pentagon with a notch per side: made exactly C5 / D5.
    rng = np.random.default_rng(11)
    ring = []
    for k in range(5):
        a = 2 * math.pi * k / 5
        for da, r in [(0.0, 10.0), (0.35, 8.0), (0.8, 6.5)]:
            ring.append((r * math.cos(a + da), r * math.sin(a + da)))
    pts = np.array(ring) + rng.normal(0, 0.05, (len(ring), 2))
    r = symmetry.symmetrize(shapely.Polygon(pts), group="C5")
    assert r.report["group"]["name"] == "C5"
    assert r.report["certificate"]["contains"]
    assert r.geometry.is_valid
    with pytest.raises(symmetry.OptionError, match="group"):
        symmetry.symmetrize(shapely.Polygon(pts), group="C1")
