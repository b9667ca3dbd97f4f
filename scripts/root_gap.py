#!/usr/bin/env python3
"""Where is the root gap? Objective terms of an exported model at its continuous relaxation's
optimum and at its mixed-integer optimum, grouped by variable name (optional; never run by make test).

    scripts/root_gap.py MODEL.mps [MODEL.mps ...] [--rows N] [--time-limit S]

Export a stage-1 model with `strider export SCENARIO --plan K --format mps -o MODEL.mps`. The
objective is read from the MPS file itself (the objective row's coefficients, the QUADOBJ or
QMATRIX section, the objective constant from RHS) and each term is filed under the prefixes of
its variables' names (`delta[9]` under `delta`, `f[9].x * f[9].x` under `f*f`). SCIP
(pyscipopt from PyPI: `make scip-env`, or `pip install pyscipopt`) solves the model twice, with
integrality dropped and as given (relative gap 1e-6); the script prints both values and, for the
N groups whose contribution differs most (default 12), the root and optimal contributions. A
formulation's weak spot is the group that carries the gap: on steps.json the height-change
indicators (`delta`) carry 78-100 % of it (solvers/BENCHMARKS.md).
"""
import argparse
import collections
import re
import sys


def read_objective(path):
    """Linear coefficients, quadratic entries (col, col, value, section) and the constant."""
    lin = collections.defaultdict(float)
    quad = []
    obj_row, section, constant = None, None, 0.0
    with open(path) as f:
        for line in f:
            t = line.split()
            if not t or line.startswith("*"):
                continue
            if line[0] not in " \t":
                section = t[0]
                continue
            if section == "ROWS" and t[0] == "N" and obj_row is None:
                obj_row = t[1]
            elif section == "COLUMNS" and "'MARKER'" not in line:
                for k in range(1, len(t) - 1, 2):
                    if t[k] == obj_row:
                        lin[t[0]] += float(t[k + 1])
            elif section == "RHS":
                for k in range(1, len(t) - 1, 2):
                    if t[k] == obj_row:
                        constant -= float(t[k + 1])
            elif section in ("QUADOBJ", "QMATRIX"):
                quad.append((t[0], t[1], float(t[2]), section))
    return lin, quad, constant


def group(name):
    return re.split(r"[\[.]", name)[0]


def contributions(values, lin, quad):
    out = collections.defaultdict(float)
    for col, c in lin.items():
        out[group(col)] += c * values.get(col, 0.0)
    for a, b, v, section in quad:
        term = 0.5 * v * values.get(a, 0.0) * values.get(b, 0.0)
        # QUADOBJ lists each off-diagonal pair once (upper triangle); QMATRIX lists both.
        if section == "QUADOBJ" and a != b:
            term *= 2.0
        out[group(a) + "*" + group(b)] += term
    return out


def solve(path, relax, time_limit):
    from pyscipopt import Model

    m = Model()
    m.hideOutput()
    m.readProblem(path)
    if relax:
        for v in m.getVars():
            if v.vtype() != "CONTINUOUS":
                m.chgVarType(v, "C")
    m.setParam("limits/gap", 1e-6)
    m.setParam("limits/time", time_limit)
    m.optimize()
    if m.getStatus() not in ("optimal", "gaplimit"):
        raise RuntimeError(f"{path}: SCIP ended with {m.getStatus()}")
    return m.getObjVal(), {v.name: m.getVal(v) for v in m.getVars()}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("models", nargs="+", metavar="MODEL.mps")
    ap.add_argument("--rows", type=int, default=12)
    ap.add_argument("--time-limit", type=float, default=600.0)
    args = ap.parse_args()
    try:
        import pyscipopt  # noqa: F401
    except ImportError:
        sys.exit("pyscipopt is missing: `make scip-env` or `pip install pyscipopt`")
    for path in args.models:
        lin, quad, constant = read_objective(path)
        root, at_root = solve(path, True, args.time_limit)
        opt, at_opt = solve(path, False, args.time_limit)
        a, b = contributions(at_root, lin, quad), contributions(at_opt, lin, quad)
        print(f"{path}: relaxation {root:.4f}, optimum {opt:.4f}, gap {opt - root:.4f}")
        keys = sorted(set(a) | set(b), key=lambda k: -abs(b.get(k, 0.0) - a.get(k, 0.0)))
        print(f"  {'terms':24s} {'root':>12s} {'optimum':>12s} {'difference':>12s}")
        for k in keys[: args.rows]:
            ra, rb = a.get(k, 0.0), b.get(k, 0.0)
            print(f"  {k:24s} {ra:12.4f} {rb:12.4f} {rb - ra:12.4f}")
        print(f"  (sums with the constant: {sum(a.values()) + constant:.4f} / "
              f"{sum(b.values()) + constant:.4f})")


if __name__ == "__main__":
    main()
