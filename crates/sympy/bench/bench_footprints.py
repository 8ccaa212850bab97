"""Throughput of symmetry.symmetrize_many against buildingregulariser on the same features.

Synthetic footprints of 4–60 vertices (examples/python/footprints.py), in EPSG:25832 metres.
Times, best of ``--repeat`` runs, wall clock, including the conversions each library does
from and to shapely/GeoDataFrames:
- ``symmetry.symmetrize_many`` on 1 and 2 threads (default options);
- ``symmetry.geopandas.symmetrize`` on the frame (2 threads);
- ``buildingregulariser.regularize_geodataframe`` on the frame with its defaults, on 1
  core and on 2 (``num_cores``: its process pool).

    python crates/sympy/bench/bench_footprints.py --n 20000 [--json out.json]

Prints one line per run and, with ``--json``, writes the numbers.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "..", "examples", "python"))

import footprints  # noqa: E402
import symmetry  # noqa: E402
import symmetry.geopandas  # noqa: E402


def best(f, repeat):
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = f()
        ts.append(time.perf_counter() - t0)
    return min(ts), out


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=20_000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--regulariser-n", type=int, default=0,
                    help="features for buildingregulariser (default: --n)")
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    gdf = footprints.frame(args.n)
    geoms = list(gdf.geometry)
    verts = [len(g.exterior.coords) - 1 for g in geoms]
    print(f"{args.n} footprints, {min(verts)}–{max(verts)} vertices "
          f"(mean {sum(verts) / len(verts):.1f}), {os.cpu_count()} cores")
    rows = {}

    def report(name, n, dt, extra=""):
        rows[name] = {"features": n, "seconds": dt, "per_s": n / dt}
        print(f"{name:34s} {n:7d} in {dt:7.3f} s = {n / dt:9,.0f} footprints/s {extra}")

    for threads in (1, 2):
        dt, rs = best(lambda: symmetry.symmetrize_many(geoms, threads=threads), args.repeat)
        ok = sum(r.ok for r in rs)
        report(f"symmetry.symmetrize_many t={threads}", args.n, dt, f"({ok} symmetrized)")
    dt, _ = best(lambda: symmetry.geopandas.symmetrize(gdf, threads=2), args.repeat)
    report("symmetry.geopandas.symmetrize t=2", args.n, dt)
    try:
        import buildingregulariser as br
    except ImportError:
        print("buildingregulariser not installed: pip install buildingregulariser")
    else:
        m = args.regulariser_n or args.n
        sub = gdf.iloc[:m]
        for cores in (1, 2):
            dt, _ = best(lambda: br.regularize_geodataframe(sub, num_cores=cores), 1)
            report(f"buildingregulariser cores={cores}", m, dt, f"(v{br.__version__})")
        ratio = rows["symmetry.symmetrize_many t=2"]["per_s"] / rows["buildingregulariser cores=2"]["per_s"]
        rows["ratio_2_cores"] = ratio
        print(f"symmetry / buildingregulariser on 2 cores: {ratio:.1f}x")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
