#!/usr/bin/env python3
"""Times pymatgen's PointGroupAnalyzer on a multi-frame XYZ file of molecules and checks
its point groups against the textbook ones (the JSON lines `cargo run --example molecules`
writes); `sym detect FILE --approx --json` is timed on the same file by the caller.

    python scripts/pymatgen_compare.py MOLECULES.xyz GROUPS.jsonl [SYM_JSONL]

With SYM_JSONL (the output of `sym detect MOLECULES.xyz --approx --json`), it also compares
sym's groups (grouping 0, the atoms themselves) with the textbook ones. Needs pymatgen
(`pip install pymatgen`); PointGroupAnalyzer runs with its defaults (tolerance 0.3,
eigen_tolerance 0.01)."""

import json
import sys
import time

from pymatgen.core import Molecule
from pymatgen.symmetry.analyzer import PointGroupAnalyzer


def frames(path):
    lines = open(path).read().splitlines()
    k = 0
    while k < len(lines):
        if not lines[k].strip():
            k += 1
            continue
        n = int(lines[k])
        atoms = [l.split() for l in lines[k + 2 : k + 2 + n]]
        yield [a[0] for a in atoms], [[float(x) for x in a[1:4]] for a in atoms]
        k += 2 + n


# pymatgen writes the linear groups as C*v and D*h.
def norm(g):
    return g.replace("*", "∞")


def main():
    xyz, groups = sys.argv[1], sys.argv[2]
    want = [json.loads(l)["group"] for l in open(groups)]
    mols = [Molecule(s, c) for s, c in frames(xyz)]
    t0 = time.perf_counter()
    got = [norm(PointGroupAnalyzer(m).sch_symbol) for m in mols]
    t = time.perf_counter() - t0
    agree = sum(a == b for a, b in zip(got, want))
    print(f"pymatgen: {len(mols)} molecules in {t * 1000:.1f} ms "
          f"({t / len(mols) * 1000:.2f} ms each); textbook group on {agree}/{len(mols)}")
    for (a, b, m) in zip(got, want, mols):
        if a != b:
            print(f"  pymatgen {a} vs textbook {b}: {m.composition.formula}")
    if len(sys.argv) > 3:
        sym = [json.loads(l) for l in open(sys.argv[3])]
        sg = [s["groupings"][0]["group"]["point_group_3d"] for s in sym]
        agree = sum(a == b for a, b in zip(sg, want))
        print(f"sym: textbook group on {agree}/{len(sg)}")


if __name__ == "__main__":
    main()
