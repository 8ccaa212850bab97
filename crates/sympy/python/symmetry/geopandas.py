"""GeoDataFrames: symmetrize every footprint of a frame (needs geopandas).

``symmetry.geopandas.symmetrize(gdf)`` is what ``map_partitions`` calls on each partition
of a dask-geopandas frame (see ``examples/python/dask_footprints.py``).
"""

from __future__ import annotations

from typing import Optional

import symmetry

#: The columns added, as ``sym symmetrize`` adds them as feature properties.
COLUMNS = (
    "sym_status",
    "sym_axis_deg",
    "sym_pairs",
    "sym_unpaired",
    "sym_max_move",
    "sym_valid",
    "sym_error",
)


def symmetrize(gdf, *, geographic: Optional[bool] = None, **opts):
    """Symmetrizes each geometry of a GeoDataFrame on its own.

    Args:
        gdf: a ``geopandas.GeoDataFrame``.
        geographic: whether coordinates are longitude/latitude; default: the frame's CRS
            says (``gdf.crs.is_geographic``), planar without a CRS.
        **opts: as :func:`symmetry.symmetrize_many` (``lam``, ``max_move``, ``axis``,
            ``hv``, ``time_limit``, ``paper``, ``threads``).

    Returns:
        A new GeoDataFrame with the same index, columns and CRS, the geometry replaced
        where it was symmetrized (kept where not), and the ``sym_*`` columns of
        :data:`COLUMNS` added (replacing same-named ones).
    """
    import pandas as pd

    if geographic is None:
        geographic = bool(gdf.crs is not None and gdf.crs.is_geographic)
    geoms = list(gdf.geometry.values)
    results = symmetry.symmetrize_many(geoms, geographic=geographic, **opts)
    out = gdf.copy()
    out[gdf.geometry.name] = [r.geometry for r in results]
    out = out.set_geometry(gdf.geometry.name, crs=gdf.crs)
    ok = [r.ok for r in results]
    cols = {
        "sym_status": [r.status for r in results],
        "sym_axis_deg": [r.axis_deg if o else None for r, o in zip(results, ok)],
        "sym_pairs": [r.pairs if o else None for r, o in zip(results, ok)],
        "sym_unpaired": [r.unpaired if o else None for r, o in zip(results, ok)],
        "sym_max_move": [r.max_move if o else None for r, o in zip(results, ok)],
        "sym_valid": [r.valid for r in results],
        "sym_error": [r.error for r in results],
    }
    dtypes = {
        "sym_status": "object",
        "sym_axis_deg": "float64",
        "sym_pairs": "Int64",
        "sym_unpaired": "Int64",
        "sym_max_move": "float64",
        "sym_valid": "boolean",
        "sym_error": "object",
    }
    for name in COLUMNS:
        out[name] = pd.Series(cols[name], index=gdf.index, dtype=dtypes[name])
    return out
