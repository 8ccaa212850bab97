#!/usr/bin/env python3
"""Records every engine's JSON output on the shared shapes, point sets and our assets, and
compares two recordings field by field, ignoring timing fields.

    scripts/outputs.py record SYM_BINARY OUT_DIR   # run each engine, one JSON file per run
    scripts/outputs.py compare OLD_DIR NEW_DIR     # exit 1 and list the differences

Used to show that a refactor changes no output: record with the old binary, record with
the new one, compare. Runs: `symmetrize` (default and `--paper`), `detect --exact`,
`detect --approx` (automatic tolerance, and the set's own `eps` for the shared point sets)
and `rectify`. Paths are relative to the repository root; the shared data is `../shared`.
"""
import json
import math
import os
import subprocess
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
SHARED = os.path.normpath(os.path.join(ROOT, "..", "shared"))

# Fields whose value is a measured time: never compared.
TIMING = {"time_ms", "elapsed_ms", "time_s", "seconds"}


def shapes():
    paper = os.path.join(SHARED, "data", "paper")
    out = [os.path.join(paper, f) for f in sorted(os.listdir(paper)) if f.endswith(".obj")]
    out.append(os.path.join(SHARED, "anchors", "miqp", "gear192.obj"))
    for f in sorted(os.listdir(os.path.join(ROOT, "assets"))):
        if f.endswith((".obj", ".svg", ".wkt", ".geojson", ".txt")) and "points" not in f:
            out.append(os.path.join(ROOT, "assets", f))
    return out


def point_sets():
    d = os.path.join(SHARED, "data", "pointsets")
    out = [os.path.join(d, f) for f in sorted(os.listdir(d)) if f.endswith(".json")]
    for f in sorted(os.listdir(os.path.join(ROOT, "assets"))):
        if "points" in f:
            out.append(os.path.join(ROOT, "assets", f))
    return out


def rel(path):
    """A path relative to the repository root (where the runs start), so that recordings made
    in different checkouts compare equal."""
    return os.path.relpath(path, ROOT)


def runs():
    """(name, argv) of every recorded run."""
    for s in map(rel, shapes()):
        base = os.path.basename(s)
        yield f"{base}.symmetrize", ["symmetrize", s, "--report", "-"]
        yield f"{base}.symmetrize-paper", ["symmetrize", s, "--paper", "--report", "-"]
        yield f"{base}.exact", ["detect", s, "--exact", "--json"]
    for p in map(rel, point_sets()):
        base = os.path.basename(p)
        yield f"{base}.exact", ["detect", p, "--exact", "--json"]
        yield f"{base}.approx", ["detect", p, "--approx", "--json"]
        if p.endswith(".json"):
            with open(os.path.join(ROOT, p)) as fh:
                eps = json.load(fh).get("eps")
            if eps is not None:
                yield f"{base}.approx-eps", ["detect", p, "--approx", "--eps", str(eps), "--json"]
        yield f"{base}.rectify", ["rectify", p, "-o", "-", "--to", "json"]


def record(binary, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    for name, argv in runs():
        r = subprocess.run([binary] + argv, cwd=ROOT, capture_output=True, text=True)
        rec = {"argv": argv, "exit": r.returncode}
        try:
            rec["stdout"] = json.loads(r.stdout) if r.stdout.strip() else None
        except json.JSONDecodeError:
            rec["stdout_text"] = r.stdout
        if r.returncode != 0:
            rec["stderr"] = r.stderr.strip().splitlines()[-1:] if r.stderr else []
        with open(os.path.join(out_dir, name + ".json"), "w") as fh:
            json.dump(rec, fh, indent=1, sort_keys=True)
        print(f"{r.returncode}  {name}", flush=True)


def diff(a, b, path, out):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if k in TIMING:
                continue
            if k not in a or k not in b:
                out.append(f"{path}.{k}: only in {'new' if k in b else 'old'}")
                continue
            diff(a[k], b[k], f"{path}.{k}", out)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            out.append(f"{path}: length {len(a)} vs {len(b)}")
            return
        for i, (x, y) in enumerate(zip(a, b)):
            diff(x, y, f"{path}[{i}]", out)
    elif isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return
    elif a != b or type(a) is not type(b):
        out.append(f"{path}: {a!r} vs {b!r}")


def compare(old_dir, new_dir):
    bad = 0
    names = sorted(set(os.listdir(old_dir)) | set(os.listdir(new_dir)))
    for n in names:
        pa, pb = os.path.join(old_dir, n), os.path.join(new_dir, n)
        if not (os.path.exists(pa) and os.path.exists(pb)):
            print(f"{n}: missing in {'new' if os.path.exists(pa) else 'old'}")
            bad += 1
            continue
        with open(pa) as fa, open(pb) as fb:
            a, b = json.load(fa), json.load(fb)
        out = []
        diff(a, b, "", out)
        if out:
            bad += 1
            print(f"{n}: {len(out)} differences")
            for line in out[:12]:
                print(f"   {line}")
    print(f"{len(names)} runs compared, {bad} differ")
    return 1 if bad else 0


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "record":
        record(os.path.abspath(sys.argv[2]), sys.argv[3])
    elif len(sys.argv) == 4 and sys.argv[1] == "compare":
        sys.exit(compare(sys.argv[2], sys.argv[3]))
    else:
        sys.exit(__doc__)
