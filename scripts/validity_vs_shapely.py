#!/usr/bin/env python3
"""Compare symcore's exact validity check with shapely's (GEOS) on generated polygons.

    python3 -m venv /tmp/venv && /tmp/venv/bin/pip install shapely
    cargo build --release --example validity_check
    /tmp/venv/bin/python scripts/validity_vs_shapely.py [--cases N] [--seed S] [--out FILE]

Every case is a list of polygons (a shell and its holes) with explicit roles, as GIS data
has them. symcore's verdict is `validate_polygon` on the rings together with the roles
checked against the nesting it computes (each hole's innermost container is its own shell;
a shell lies in no ring or in a hole: an island); shapely's is `is_valid` of the
(Multi)Polygon. For cases whose shells are all top-level the script also passes the roles
as the reference nesting (`validate_polygon_against`) and checks that gives the same verdict.

The two rules differ on purpose in one way: OGC (shapely) lets rings touch at single
points (a hole at its shell's vertex, two holes at a point, two shells at a point), which
symcore rejects (`touch` / `coincident_vertices` between two different rings). Every
disagreement is either explained so or listed as unexplained, with the case written to
--out for a look.
"""

import argparse
import json
import random
import subprocess
import sys
from collections import Counter
from pathlib import Path

from shapely.geometry import MultiPolygon, Polygon
from shapely.validation import explain_validity

ROOT = Path(__file__).resolve().parent.parent
EXE = ROOT / "target" / "release" / "examples" / "validity_check"

# --- case generators: each returns a list of polygons [[shell, hole, ...], ...] -----------


def square(x, y, s, cw=False):
    pts = [(x, y), (x + s, y), (x + s, y + s), (x, y + s)]
    return pts[::-1] if cw else pts


def grid_ring(rng, grid, n):
    pts = []
    for _ in range(n):
        p = (float(rng.randrange(grid)), float(rng.randrange(grid)))
        pts.append(p)
        if rng.random() < 0.2:  # a contracted edge
            pts.append(p)
    return pts


def grid_case(rng):
    grid = rng.randrange(3, 7)
    polys = []
    for _ in range(rng.randrange(1, 3)):
        poly = [grid_ring(rng, grid, rng.randrange(3, 8))]
        for _ in range(rng.choice([0, 0, 1, 2])):
            poly.append(grid_ring(rng, grid, rng.randrange(3, 6)))
        polys.append(poly)
    return polys


def nudge(rng, polys):
    """Relative 1e-15 moves or ulp steps on some coordinates, sometimes UTM-like offsets."""
    far = rng.random() < 0.5

    def c(x):
        if far:
            x = 500000.0 + 0.7 * x
        r = rng.random()
        if r < 0.25:
            return x * (1.0 + 1e-15)
        if r < 0.5:
            return x + sys.float_info.epsilon * max(abs(x), 1.0)
        return x

    return [[[(c(x), c(y)) for (x, y) in ring] for ring in poly] for poly in polys]


def float_case(rng):
    polys = []
    for _ in range(rng.randrange(1, 3)):
        poly = [[(rng.random(), rng.random()) for _ in range(rng.randrange(3, 9))]]
        polys.append(poly)
    return polys


def nested_case(rng):
    """Squares as shells and holes, touching, apart, nested: mostly the nesting rules."""
    polys = []
    for _ in range(rng.randrange(1, 3)):
        x, y, s = rng.randrange(8), rng.randrange(8), rng.randrange(3, 9)
        poly = [square(x, y, s)]
        for _ in range(rng.randrange(0, 3)):
            hx, hy, hs = rng.randrange(12), rng.randrange(12), rng.randrange(1, 4)
            poly.append(square(hx, hy, hs, cw=True))
        polys.append(poly)
    return polys


def ulp_case(rng):
    """A rotated, offset rectangle and a triangular hole with one vertex put on a shell edge
    as floats round it, then moved by 0-2 ulps: touching, just inside or just crossing,
    decided by the last bits."""
    import math

    a = rng.uniform(0, math.pi)
    ox, oy = (500000.0, 5000000.0) if rng.random() < 0.5 else (0.0, 0.0)
    w, h = rng.uniform(5, 50), rng.uniform(5, 50)
    rot = lambda x, y: (ox + x * math.cos(a) - y * math.sin(a), oy + x * math.sin(a) + y * math.cos(a))
    shell = [rot(0, 0), rot(w, 0), rot(w, h), rot(0, h)]
    t = rng.random()
    (x0, y0), (x1, y1) = shell[0], shell[1]
    px, py = x0 + t * (x1 - x0), y0 + t * (y1 - y0)
    for _ in range(rng.randrange(3)):
        px = math.nextafter(px, rng.choice([-math.inf, math.inf]))
        py = math.nextafter(py, rng.choice([-math.inf, math.inf]))
    c1, c2 = rot(t * w + 1.0, h / 2), rot(t * w - 1.0, h / 2)
    return [[shell, [(px, py), c1, c2]]]


def structured_cases():
    """Hand-made: each degeneracy the module names."""
    sq = square(0, 0, 4)
    return [
        ("valid square with hole", [[sq, square(1, 1, 1, cw=True)]]),
        ("hole touching shell at a vertex", [[sq, [(0, 0), (1, 2), (2, 1)]]]),
        ("hole touching shell edge (T)", [[sq, [(2, 0), (3, 1), (1, 1)]]]),
        ("hole sharing a shell edge", [[sq, [(0, 1), (0, 2), (1, 2), (1, 1)]]]),
        ("hole outside shell", [[sq, square(5, 5, 1, cw=True)]]),
        ("nested holes", [[sq, square(0.5, 0.5, 3, cw=True), square(1, 1, 1, cw=True)]]),
        ("shell in shell", [[sq], [square(1, 1, 1)]]),
        ("island in hole", [[sq, square(0.5, 0.5, 3, cw=True)], [square(1, 1, 1)]]),
        ("shells touching at a point", [[sq], [square(4, 4, 1)]]),
        ("shells sharing an edge", [[sq], [square(4, 0, 2)]]),
        ("spike", [[[(0, 0), (4, 0), (4, 4), (2, 4), (2, 6), (2, 4), (0, 4)]]]),
        ("contracted edges", [[[(0, 0), (0, 0), (4, 0), (4, 4), (4, 4), (0, 4)]]]),
        ("bowtie", [[[(0, 0), (1, 1), (1, 0), (0, 1)]]]),
        ("two distinct points", [[[(0, 0), (1, 1), (1, 1)]]]),
        ("collinear ring", [[[(0, 0), (1, 0), (2, 0)]]]),
        ("pinched ring", [[[(0, 0), (2, 1), (0, 2), (0, 0), (-2, -1), (0, -2)]]]),
        ("near-degenerate crossing", [[[(0, 0), (1, 1e-300), (1, 1), (0, 1), (0.5, -1e-300)]]]),
    ]


# --- the two verdicts -------------------------------------------------------------------


def rings_and_roles(polys):
    rings, role, owner = [], [], []
    for k, poly in enumerate(polys):
        for j, ring in enumerate(poly):
            rings.append({"closed": True, "points": [list(p) for p in ring]})
            role.append("shell" if j == 0 else "hole")
            owner.append(len(rings) - 1 - j)  # the ring index of this polygon's shell
    return rings, role, owner


def roles_ok(parent, role, owner):
    for i, r in enumerate(role):
        p = parent[i]
        if r == "hole" and p != owner[i]:
            return False
        if r == "shell" and p is not None and role[p] != "hole":
            return False
    return True


def shapely_verdict(polys):
    try:
        geoms = [Polygon(poly[0], poly[1:]) for poly in polys]
        g = geoms[0] if len(geoms) == 1 else MultiPolygon(geoms)
        return g.is_valid, explain_validity(g)
    except Exception as e:  # too few points for a ring, etc.
        return False, f"construction failed: {e}"


def point_touch_only(violations):
    """Every violation is a single-point contact of two different rings (OGC allows it)."""
    return bool(violations) and all(
        v["kind"] in ("touch", "coincident_vertices") and len(v["rings"]) == 2 for v in violations
    )


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cases", type=int, default=4000, help="random cases per family")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default="/tmp/validity_disagreements.jsonl")
    args = ap.parse_args()
    if not EXE.exists():
        sys.exit(f"build it first: cargo build --release --example validity_check ({EXE})")
    rng = random.Random(args.seed)
    cases = [("structured: " + name, polys) for name, polys in structured_cases()]
    for _ in range(args.cases):
        cases.append(("grid", grid_case(rng)))
        cases.append(("nearly degenerate", nudge(rng, grid_case(rng))))
        cases.append(("float", float_case(rng)))
        cases.append(("nested squares", nested_case(rng)))
        cases.append(("ulp touch", ulp_case(rng)))

    lines, refs = [], []
    for _, polys in cases:
        rings, role, owner = rings_and_roles(polys)
        lines.append(json.dumps({"rings": rings}))
        # The roles as a reference nesting, when no shell sits in a hole (islands need the
        # true tree, which only the geometry tells).
        parent = [None if r == "shell" else owner[i] for i, r in enumerate(role)]
        refs.append(json.dumps({"rings": rings, "parent": parent}))
    run = subprocess.run([str(EXE)], input="\n".join(lines + refs), capture_output=True,
                         text=True, check=True)
    out = [json.loads(l) for l in run.stdout.splitlines()]
    plain, against = out[: len(cases)], out[len(cases):]

    table = Counter()
    ref_checked = ref_mismatch = 0
    unexplained = []
    for (family, polys), rep, ref in zip(cases, plain, against):
        fam = "structured" if family.startswith("structured") else family
        rings, role, owner = rings_and_roles(polys)
        # A report without violations always has the nesting.
        ours = rep["valid"] and roles_ok(rep["nesting"]["parent"], role, owner)
        theirs, why = shapely_verdict(polys)
        if ours == theirs:
            table[(fam, "agree", "valid" if ours else "invalid")] += 1
        elif not ours and point_touch_only(rep["violations"]):
            table[(fam, "ours invalid, shapely valid", "OGC point touch between rings")] += 1
        else:
            label = "ours invalid, shapely valid" if not ours else "ours valid, shapely invalid"
            table[(fam, label, "unexplained")] += 1
            unexplained.append({"family": family, "polygons": polys, "ours": rep,
                                "shapely": why})
        # Where the roles are the whole nesting (no islands), the reference check agrees.
        if rep["valid"]:
            parent = rep["nesting"]["parent"]
            islands = any(r == "shell" and parent[i] is not None for i, r in enumerate(role))
            if not islands:
                ref_checked += 1
                if ref["valid"] != roles_ok(parent, role, owner):
                    ref_mismatch += 1
        if family.startswith("structured"):
            print(f"  {family[12:]:34} ours {'valid' if ours else 'invalid':8} "
                  f"shapely {'valid' if theirs else 'invalid':8} ({why})")

    print(f"\n{len(cases)} cases (shapely {__import__('shapely').__version__}, GEOS "
          f"{'.'.join(map(str, __import__('shapely').geos_version))})")
    for key in sorted(table):
        print(f"  {key[0]:18} {key[1]:28} {key[2]:32} {table[key]:6}")
    print(f"reference-nesting check: {ref_checked} intrinsically valid cases, "
          f"{ref_mismatch} verdicts differ from the role check")
    if unexplained:
        with open(args.out, "w") as f:
            for u in unexplained:
                f.write(json.dumps(u) + "\n")
        print(f"{len(unexplained)} unexplained disagreements written to {args.out}")
    else:
        print("no unexplained disagreement")
    return 1 if unexplained or ref_mismatch else 0


if __name__ == "__main__":
    sys.exit(main())
