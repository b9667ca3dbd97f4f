#!/usr/bin/env python3
"""Cross-checks strider's optima against SCIP on exported models (optional; never run by make test).

    scripts/scip_crosscheck.py DIR [DIR ...] [--time-limit S] [--tol T]

Each DIR holds `manifest.json` ([{"name", "file", "objective"}]) and the MPS files it names, as
written by `cargo run --release --example formulation_parts -- --export DIR` (yaw, gait and
terrain replacements) or `cargo run --release --example paper_eq7 -- --export DIR` (the paper's
eq. 7 trunk against S7's on flat.json and steps.json).
Each model is solved by SCIP (pyscipopt from PyPI: `pip install pyscipopt`; SCIP reads free MPS
with a QUADOBJ section) to a relative gap of 1e-9; the script prints one row per model (strider's
objective, SCIP's, the difference, SCIP's status and time) and exits 1 when a difference exceeds
`tol · max(1, |objective|)` (default 1e-4) or SCIP does not reach optimality.
"""
import argparse
import json
import os
import sys
import time


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dirs", nargs="+", metavar="DIR")
    ap.add_argument("--time-limit", type=float, default=600.0)
    ap.add_argument("--tol", type=float, default=1e-4)
    args = ap.parse_args()
    try:
        from pyscipopt import Model
    except ImportError:
        print("pyscipopt is not installed: pip install pyscipopt", file=sys.stderr)
        return 2
    manifest = []
    for d in args.dirs:
        with open(os.path.join(d, "manifest.json")) as f:
            manifest += [dict(entry, dir=d) for entry in json.load(f)]
    bad = 0
    print(f"{'model':<24} {'strider':>14} {'SCIP':>14} {'diff':>10} {'status':>10} {'SCIP s':>8}")
    for entry in manifest:
        m = Model()
        m.hideOutput()
        m.readProblem(os.path.join(entry["dir"], entry["file"]))
        m.setParam("limits/time", args.time_limit)
        m.setParam("limits/gap", 1e-9)
        t0 = time.perf_counter()
        m.optimize()
        seconds = time.perf_counter() - t0
        status = m.getStatus()
        scip = m.getObjVal() if m.getNSols() > 0 else float("nan")
        ours = entry["objective"]
        diff = abs(scip - ours)
        ok = status == "optimal" and diff <= args.tol * max(1.0, abs(ours))
        bad += not ok
        print(f"{entry['name']:<24} {ours:>14.6f} {scip:>14.6f} {diff:>10.2e} {status:>10} "
              f"{seconds:>8.2f}{'' if ok else '  MISMATCH'}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
