"""Synthetic building footprints for the Python tests, benchmark and Dask example.

Rectangles and L, T and U outlines of 8–40 m, rotated at random, with extra collinear
vertices along the walls (4–60 vertices in all) and vertex noise of ±0.15 m, laid out on a
100 m grid in EPSG:25832 metres. Deterministic in the seed. (The same families as the Rust
generator ``symmetry::footprints``; the streams differ.)
"""

from __future__ import annotations

import numpy as np

KINDS = ("rect", "L", "T", "U")


def _outline(kind: str, rng: np.random.Generator) -> list:
    w, h = rng.uniform(8.0, 40.0, 2)
    a, b = rng.uniform(0.3, 0.7, 2)
    if kind == "rect":
        return [(0, 0), (w, 0), (w, h), (0, h)]
    if kind == "L":
        return [(0, 0), (w, 0), (w, h * a), (w * b, h * a), (w * b, h), (0, h)]
    if kind == "T":
        s0, s1 = w * (0.5 - a * 0.3), w * (0.5 + a * 0.3)
        return [(s0, 0), (s1, 0), (s1, h * b), (w, h * b), (w, h), (0, h), (0, h * b), (s0, h * b)]
    s0, s1 = w * (0.5 - a * 0.3), w * (0.5 + a * 0.3)
    return [(0, 0), (w, 0), (w, h), (s1, h), (s1, h * b), (s0, h * b), (s0, h), (0, h)]


def ring(i: int, seed: int = 17, noise: float = 0.15, max_extra: int = 3) -> np.ndarray:
    """Footprint ``i``: an (n, 2) array, counter-clockwise, no closing repeat, 4–60 vertices."""
    rng = np.random.default_rng([seed, i])
    base = np.asarray(_outline(KINDS[i % 4], rng), dtype=float)
    pts = []
    for k in range(len(base)):
        s, e = base[k], base[(k + 1) % len(base)]
        extra = int(rng.integers(0, max_extra + 1))
        for j in range(extra + 1):
            pts.append(s + (e - s) * (j / (extra + 1)))
    pts = np.asarray(pts[:60])
    t = rng.uniform(0, 2 * np.pi)
    rot = np.array([[np.cos(t), -np.sin(t)], [np.sin(t), np.cos(t)]])
    origin = np.array([500_000.0 + (i % 100) * 100.0, 5_200_000.0 + (i // 100) * 100.0])
    return origin + pts @ rot.T + rng.uniform(-noise, noise, pts.shape)


def polygons(n: int, seed: int = 17, max_extra: int = 3) -> list:
    """``n`` shapely Polygons."""
    import shapely

    return [shapely.Polygon(ring(i, seed, max_extra=max_extra)) for i in range(n)]


def frame(n: int, seed: int = 17, max_extra: int = 3):
    """A GeoDataFrame of ``n`` footprints in EPSG:25832 with ``name``, ``kind``, ``height``."""
    import geopandas as gpd

    return gpd.GeoDataFrame(
        {
            "name": [f"b{i}" for i in range(n)],
            "kind": [KINDS[i % 4] for i in range(n)],
            "height": [3.0 + i % 7 for i in range(n)],
        },
        geometry=polygons(n, seed, max_extra),
        crs="EPSG:25832",
    )
