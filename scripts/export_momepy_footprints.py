#!/usr/bin/env python3
"""Write the real footprints momepy ships as one GeoJSON file per feature, for
`scripts/judge_footprints.py --dir`.

    python -m venv /tmp/venv && /tmp/venv/bin/pip install momepy pyogrio shapely
    /tmp/venv/bin/python scripts/export_momepy_footprints.py /tmp/real

momepy's `bubenec.gpkg` holds 144 buildings and 407 cadastral plots of Bubeneč, Prague
(EPSG:3857) and its `tests.gpkg` 16 Ordnance Survey buildings (EPSG:27700): 567 polygons
nobody here drew. Coordinates are written as they are (no reprojection), so displacements
are in the layer's units.
"""

import json
import sys
from pathlib import Path

import momepy
import pyogrio
from shapely.geometry import mapping

LAYERS = [("bubenec.gpkg", "buildings"), ("bubenec.gpkg", "plots"), ("tests.gpkg", "os")]


def main():
    out = Path(sys.argv[1] if len(sys.argv) > 1 else "/tmp/real")
    out.mkdir(parents=True, exist_ok=True)
    data = Path(momepy.__file__).parent / "datasets"
    n = 0
    for file, layer in LAYERS:
        frame = pyogrio.read_dataframe(data / file, layer=layer)
        for i, geom in enumerate(frame.geometry):
            feature = {"type": "Feature", "properties": {"layer": layer, "index": i},
                       "geometry": mapping(geom)}
            (out / f"{layer}_{i:03}.geojson").write_text(json.dumps(feature))
            n += 1
    print(f"wrote {n} footprints to {out}")


if __name__ == "__main__":
    main()
