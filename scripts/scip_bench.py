#!/usr/bin/env python3
"""Times SCIP on the models `strider bench --compare scip` exported (optional; never run by make test).

    scip_bench.py MANIFEST.json     solve every model of the manifest, one JSON line per model
    scip_bench.py --probe           print the SCIP version line only (is pyscipopt importable?)

The strider binary carries this file and writes it beside the manifest before calling it, so one
interpreter solves all the models of a bench run. MANIFEST.json is

    {"time_limit": S, "threads": 1, "repeats": R,
     "models": [{"id": "m0", "file": "m0.mps", "gap": 1e-4, "strider_objective": J}, ...]}

with `file` relative to the manifest's directory (free MPS, QUADOBJ for the quadratic objective).
Every model is read, then solved R times by SCIP with `limits/gap` = gap (relative), `limits/time`
= S and one thread; only `optimize()` is timed (`time.perf_counter`), the median of the R times is
reported. Output on stdout, JSON lines: first {"scip": "10.0.2", "pyscipopt": "6.3.0"}, then per
model {"id", "status", "objective" (null without a solution), "bound" (null when infinite),
"nodes", "seconds"}, or
{"id", "error"} when SCIP could not read or solve it. Exit 0 when the manifest was processed, 2 on
a usage or manifest error, 3 when pyscipopt cannot be imported (with {"error": ...} on stdout).
"""
import json
import math
import os
import statistics
import sys
import time


def fail(code, message):
    print(json.dumps({"error": message}), flush=True)
    return code


def version_line(pyscipopt):
    m = pyscipopt.Model()
    scip = f"{m.getMajorVersion()}.{m.getMinorVersion()}.{m.getTechVersion()}"
    return {"scip": scip, "pyscipopt": getattr(pyscipopt, "__version__", "unknown")}


def finite(x):
    """x, or None when it is infinite or NaN (JSON has no such numbers)."""
    return x if x is not None and math.isfinite(x) else None


def solve_once(pyscipopt, path, gap, time_limit, threads):
    m = pyscipopt.Model()
    m.hideOutput()
    m.readProblem(path)
    m.setParam("limits/time", time_limit)
    m.setParam("limits/gap", gap)
    m.setParam("parallel/maxnthreads", threads)
    m.setParam("lp/threads", threads)
    t0 = time.perf_counter()
    m.optimize()
    seconds = time.perf_counter() - t0
    has_sol = m.getNSols() > 0
    return {
        "status": m.getStatus(),
        "objective": finite(m.getObjVal()) if has_sol else None,
        "bound": finite(m.getDualbound()),
        "nodes": m.getNTotalNodes(),
        "seconds": seconds,
    }


def solve(pyscipopt, base, entry, manifest):
    path = os.path.join(base, entry["file"])
    repeats = max(1, int(manifest.get("repeats", 1)))
    runs = [
        solve_once(pyscipopt, path, float(entry["gap"]), float(manifest["time_limit"]),
                   int(manifest.get("threads", 1)))
        for _ in range(repeats)
    ]
    last = runs[-1]
    last["seconds"] = statistics.median(r["seconds"] for r in runs)
    return last


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        import pyscipopt
    except ImportError as e:
        return fail(3, f"pyscipopt cannot be imported by {sys.executable}: {e}")
    print(json.dumps(version_line(pyscipopt)), flush=True)
    if argv[1] == "--probe":
        return 0
    try:
        with open(argv[1]) as f:
            manifest = json.load(f)
        models = manifest["models"]
        manifest["time_limit"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        return fail(2, f"{argv[1]}: not a bench manifest: {e}")
    base = os.path.dirname(os.path.abspath(argv[1]))
    for entry in models:
        ident = entry.get("id", "?")
        try:
            rec = solve(pyscipopt, base, entry, manifest)
        except Exception as e:  # SCIP's read and solve errors arrive as plain exceptions
            rec = {"error": f"{type(e).__name__}: {e}"}
        print(json.dumps({"id": ident, **rec}), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
