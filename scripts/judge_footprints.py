#!/usr/bin/env python3
"""Symmetrize every footprint in a folder (default: assets/footprints/) and judge the outputs.

    cargo build --release -p symcli && cargo build --release --example validity_check
    /tmp/venv/bin/python scripts/judge_footprints.py [--sym PATH] [--dir DIR] [--out DIR] [-- FLAGS]

For each footprint file it runs `sym symmetrize FILE -o OUT.json --report OUT.report.json`
(FLAGS appended, e.g. `-- --max-move 0.5`) and then counts:
- outputs that are invalid by the exact check (`examples/validity_check`) and by shapely's
  `is_valid` (the footprint's first ring as the shell, the others as its holes);
- the report's `self_intersections` pairs that are real (the exact check reports a violation
  of those two edges) and false (it does not);
- invalid outputs whose report lists no self-intersection (faults the old check misses);
- the largest distance a vertex moved, recomputed from the input (as `sym convert` reads it)
  and the output through the report's `vertex_map`, and whether it exceeds `--max-move`.
Needs shapely (pip install shapely). Prints a table and a summary; writes the outputs and a
`summary.json` to --out.
"""

import argparse
import json
import math
import subprocess
import sys
from collections import Counter
from pathlib import Path

from shapely.geometry import Polygon
from shapely.validation import explain_validity

ROOT = Path(__file__).resolve().parent.parent


def shapely_check(rings):
    try:
        g = Polygon(rings[0], rings[1:])
        return g.is_valid, explain_validity(g)
    except Exception as e:  # too few points etc.
        return False, f"construction failed: {e}"


def max_moved(input_json, output_rings, vertex_map):
    """The largest distance from an input vertex to its output vertex (global ids, rings in
    order, as symcore numbers them)."""
    inp = [p for ring in json.loads(input_json.read_text())["rings"] for p in ring["points"]]
    out = [p for ring in output_rings for p in ring]
    return max(math.dist(inp[i], out[m]) for i, m in enumerate(vertex_map))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sym", default=str(ROOT / "target" / "release" / "sym"))
    ap.add_argument("--check", default=str(ROOT / "target" / "release" / "examples" / "validity_check"))
    ap.add_argument("--dir", default=str(ROOT / "assets" / "footprints"))
    ap.add_argument("--glob", default="fp*.geojson")
    ap.add_argument("--out", default="/tmp/footprints_judged")
    ap.add_argument("extra", nargs="*", help="extra sym symmetrize flags")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    files = sorted(Path(args.dir).glob(args.glob))
    bound = None
    for i, flag in enumerate(args.extra):
        if flag == "--max-move":
            bound = float(args.extra[i + 1])
        elif flag.startswith("--max-move="):
            bound = float(flag.split("=", 1)[1])
    rows = []
    for f in files:
        o, rep = out / (f.stem + ".json"), out / (f.stem + ".report.json")
        run = subprocess.run([args.sym, "symmetrize", str(f), "-o", str(o), "--report", str(rep),
                              "-q", *args.extra], capture_output=True, text=True)
        if run.returncode != 0:
            rows.append({"id": f.stem, "error": run.stderr.strip(), "code": run.returncode})
            continue
        inp = out / (f.stem + ".input.json")
        subprocess.run([args.sym, "convert", str(f), str(inp)], check=True,
                       capture_output=True)
        rows.append({"id": f.stem, "output": str(o), "input": str(inp),
                     "report": json.loads(rep.read_text())})
    done = [r for r in rows if "output" in r]
    checked = subprocess.run([args.check, *[r["output"] for r in done]], capture_output=True,
                             text=True, check=True)
    for r, line in zip(done, checked.stdout.splitlines()):
        r["ours"] = json.loads(line)["report"]
        rings = [ring["points"] for ring in json.loads(Path(r["output"]).read_text())["rings"]]
        r["shapely"] = shapely_check(rings)
        # (Reports before the vertex map existed kept the input's numbering.)
        vmap = r["report"].get("vertex_map") or list(range(sum(len(g) for g in rings)))
        r["moved"] = max_moved(Path(r["input"]), rings, vmap)

    inv_ours = inv_shapely = both = reported = real = false = missed = over = 0
    moved = []
    kinds = Counter()
    print(f"{'footprint':24} {'status':10} {'pairs':>5} {'ours':8} {'shapely':8} "
          f"{'reported':>8} {'false':>5}  violations")
    for r in rows:
        if "error" in r:
            print(f"{r['id']:24} error {r['code']}: {r['error']}")
            continue
        ours, (sv, why) = r["ours"], r["shapely"]
        moved.append(r["moved"])
        over += bound is not None and r["moved"] > bound + 1e-9
        pairs = {tuple(v["edges"]) for v in ours.get("violations", []) if len(v["edges"]) == 2}
        rep = r["report"]["self_intersections"]
        f_here = sum(1 for a, b in rep if (min(a, b), max(a, b)) not in pairs)
        reported += len(rep)
        false += f_here
        real += len(rep) - f_here
        ok = ours.get("valid", False)
        inv_ours += not ok
        inv_shapely += not sv
        both += (not ok) and (not sv)
        missed += (not ok) and not rep
        c = Counter(v["kind"] for v in ours.get("violations", []))
        kinds.update(c)
        print(f"{r['id']:24} {r['report']['status']:10} {len(r['report']['pairs']):5} "
              f"{'valid' if ok else 'INVALID':8} {'valid' if sv else 'INVALID':8} "
              f"{len(rep):8} {f_here:5}  {dict(c) if c else ''}"
              + ("" if sv else f"  [{why}]"))
    n = len(done)
    summary = {
        "footprints": len(files), "symmetrized": n,
        "invalid_by_exact_check": inv_ours, "invalid_by_shapely": inv_shapely,
        "invalid_by_both": both,
        "reported_self_intersection_pairs": reported, "real": real, "false": false,
        "outputs_with_a_false_pair": sum(
            1 for r in done if any((min(a, b), max(a, b)) not in
                                   {tuple(v["edges"]) for v in r["ours"].get("violations", [])}
                                   for a, b in r["report"]["self_intersections"])),
        "invalid_outputs_reporting_no_self_intersection": missed,
        "violation_kinds": dict(kinds),
        "max_moved": max(moved, default=0.0),
        "max_move": bound, "over_max_move": over,
        "sym_flags": args.extra,
    }
    print(json.dumps(summary, indent=1))
    (out / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
