"""Symmetrize a city of building footprints on a Dask cluster.

Each partition of a dask-geopandas frame goes through ``symmetry.geopandas.symmetrize``
(one geometry per core: the partition runs on one thread of its worker process), so the
same code runs on a laptop's ``LocalCluster`` or on a cluster of many machines (give the
scheduler's address). The answer is identical to the serial run, partition by partition.

    python examples/python/dask_footprints.py --n 20000 --workers 2
    python examples/python/dask_footprints.py --input city.gpkg --output sym.gpkg \\
        --scheduler tcp://scheduler:8786

Needs: ``pip install ./crates/sympy dask-geopandas distributed pyogrio``.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

import symmetry
import symmetry.geopandas


def symmetrize_dask(gdf, client, npartitions: int, **opts):
    """The frame symmetrized partition by partition on ``client``'s workers."""
    import dask_geopandas

    ddf = dask_geopandas.from_geopandas(gdf, npartitions=npartitions)
    # Each task is one core's work: one thread per partition, many partitions per worker.
    opts.setdefault("threads", 1)
    meta = symmetry.geopandas.symmetrize(gdf.iloc[:0], **opts)
    out = ddf.map_partitions(symmetry.geopandas.symmetrize, meta=meta, **opts)
    return client.compute(out).result()


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--input", help="a GeoPackage / GeoJSON / any file geopandas reads")
    ap.add_argument("--output", help="write the symmetrized layer here (format by extension)")
    ap.add_argument("--n", type=int, default=10_000, help="synthetic footprints (no --input)")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    ap.add_argument("--partitions", type=int, default=0, help="default: 8 per worker")
    ap.add_argument("--scheduler", help="address of an existing Dask scheduler")
    args = ap.parse_args(argv)

    import geopandas as gpd
    from distributed import Client, LocalCluster

    if args.input:
        gdf = gpd.read_file(args.input)
    else:
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import footprints

        gdf = footprints.frame(args.n)
    if args.scheduler:
        client, cluster = Client(args.scheduler), None
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True)
        client = Client(cluster)
    try:
        nworkers = max(1, len(client.scheduler_info()["workers"]))
        parts = args.partitions or 8 * nworkers
        t0 = time.perf_counter()
        out = symmetrize_dask(gdf, client, parts)
        dt = time.perf_counter() - t0
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    ok = int(out["sym_status"].isin(list(symmetry.SUCCESS)).sum())
    print(
        f"{len(out)} footprints ({ok} symmetrized) on {nworkers} workers in {dt:.2f} s: "
        f"{len(out) / dt:,.0f} footprints/s, {len(out) / dt / nworkers:,.0f} per worker"
    )
    if args.output:
        out.to_file(args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
