"""A campaign on Ray: generate scenarios, plan each one as a Ray task, gather one summary.

The same rows as ``strider batch`` (``summary.csv`` and ``summary.json``, the same columns and
statuses): every scenario gets the robust plan and both ZMP baselines, each scored by the CWC
margin, and the plan is re-checked (``strider.check``, what ``strider check`` runs).

    python ray_campaign.py --count 20 --workers 2 --out out/ray-campaign
    python ray_campaign.py --address auto ...     # an existing Ray cluster (``ray start --head``)

Scenarios cycle over ``strider.FAMILIES`` x ``strider.ROBOTS`` with seeds 1, 2, ...; the driver
generates them (cheap) and writes each to ``OUT/scenarios/NAME.json`` (the ``file`` column), the
tasks plan them wherever Ray schedules them, and the driver writes the summary. Ray is the
scheduler: nothing here queues, retries or balances work by hand. No pandas: ``csv`` and
``json`` from the standard library.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import sys
import time
from typing import Any, Optional

import ray

import strider

# The columns of `strider batch`'s summary.csv, in its order (src/cli/batch.rs, BatchRow).
COLUMNS = [
    "scenario", "file", "family", "seed", "robot", "status", "stage1_seconds", "stage2_seconds",
    "total_seconds", "nodes", "min_robust_margin", "min_zmp_tracking_margin",
    "min_zmp_support_margin", "check", "goal_reached", "error", "backends",
]


def scenario_specs(count: int, families: list[str], robots: list[str]) -> list[tuple[str, str, int]]:
    """The first `count` (family, robot, seed) triples: families x robots, then the next seed."""
    out = []
    seed = 1
    while len(out) < count:
        for family in families:
            for robot in robots:
                if len(out) < count:
                    out.append((family, robot, seed))
        seed += 1
    return out


def _min(values) -> Optional[float]:
    values = [float(v) for v in values]
    return min(values) if values else None


def plan_row(scenario_dict: dict[str, Any], row: dict[str, Any], backend: str,
             time_limit: Optional[float]) -> dict[str, Any]:
    """Plans one scenario and fills in its summary row (runs inside a Ray task)."""
    start = time.perf_counter()
    row = dict(row)
    try:
        s = strider.Scenario.from_dict(scenario_dict)
    except strider.StriderError as e:
        row.update(status="bad-input", error=str(e), total_seconds=time.perf_counter() - start)
        return row
    row["scenario"] = s.name
    try:
        p = strider.plan(s, backend=backend, time_limit=time_limit, allow_partial=True,
                         zmp="both")
    except strider.StriderError as e:
        row.update(status="no-plan", error=str(e), total_seconds=time.perf_counter() - start)
        return row
    violations = strider.check(s, p)
    support = p.zmp_support_polygon
    row.update(
        stage1_seconds=sum(p.contact_seconds),
        stage2_seconds=p.motion.seconds,
        nodes=sum(p.contact_nodes),
        min_robust_margin=_min(p.motion.cwc_margin),
        min_zmp_tracking_margin=_min(p.zmp_baseline.cwc_margin),
        min_zmp_support_margin=_min(support.cwc_margin) if support is not None else None,
        check="ok" if not violations else f"{len(violations)} violation(s): {violations[0]}",
        goal_reached=p.goal_reached,
        backends="+".join(dict.fromkeys(p.contact_backends)),
    )
    if violations:
        row["status"] = "check-failed"
    elif p.shortfall_reason == "stalled":
        row["status"] = "stalled"
    else:
        row["status"] = "planned"
    row["total_seconds"] = time.perf_counter() - start
    return row


@ray.remote(num_cpus=1)
def plan_task(scenario_dict, row, backend, time_limit):
    """`plan_row` as a Ray task: one CPU, the solver single-threaded."""
    return plan_row(scenario_dict, row, backend, time_limit)


def _cell(v: Any) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    return str(v)


def write_summary(rows: list[dict[str, Any]], out: str) -> None:
    """`summary.csv` and `summary.json` in `out`, with `strider batch`'s columns."""
    with open(os.path.join(out, "summary.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(COLUMNS)
        for r in rows:
            w.writerow([_cell(r.get(c)) for c in COLUMNS])
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump([{c: r.get(c) for c in COLUMNS} for r in rows], f, indent=2)


def run_campaign(count: int, out: str, *, workers: Optional[int] = None,
                 address: Optional[str] = None, plans: int = 1, steps: int = 0,
                 time_limit: Optional[float] = 20.0, backend: str = "auto",
                 families: Optional[list[str]] = None,
                 robots: Optional[list[str]] = None) -> dict[str, Any]:
    """Generates `count` scenarios, plans them on Ray, writes the summary; returns a report.

    `workers` is the local Ray instance's CPU count (ignored with `address`, which joins an
    existing cluster). Shuts Ray down only if it started it.
    """
    families = families or list(strider.FAMILIES)
    robots = robots or list(strider.ROBOTS)
    os.makedirs(os.path.join(out, "scenarios"), exist_ok=True)
    jobs = []
    for family, robot, seed in scenario_specs(count, families, robots):
        params = {"plans": float(plans)}
        if steps:
            params["steps"] = float(steps)
        s = strider.generate(family, seed, robot=robot, **params)
        d = s.to_dict()
        path = os.path.join(out, "scenarios", f"{family}-{robot}-{seed}.json")
        with open(path, "w") as f:
            json.dump(d, f, indent=2)
        row = {c: None for c in COLUMNS}
        row.update(scenario=s.name, file=path, family=family, seed=seed, robot=robot)
        jobs.append((d, row))
    started = not ray.is_initialized()
    if started:
        if address:
            ray.init(address=address, log_to_driver=False)
        else:
            ray.init(num_cpus=workers or os.cpu_count() or 1, include_dashboard=False,
                     log_to_driver=False)
    try:
        cpus = int(ray.cluster_resources().get("CPU", 0))
        t0 = time.perf_counter()
        refs = [plan_task.remote(d, row, backend, time_limit) for d, row in jobs]
        rows = ray.get(refs)
        wall = time.perf_counter() - t0
    finally:
        if started:
            ray.shutdown()
    write_summary(rows, out)
    statuses: dict[str, int] = {}
    for r in rows:
        statuses[r["status"]] = statuses.get(r["status"], 0) + 1
    return {
        "scenarios": len(rows),
        "cpus": cpus,
        "wall_seconds": wall,
        "plans_per_second": len(rows) / wall if wall > 0 else math.inf,
        "statuses": statuses,
        "rows": rows,
    }


def main(argv: Optional[list[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--count", type=int, default=20, help="scenarios to generate and plan")
    ap.add_argument("--workers", type=int, default=None,
                    help="CPUs of the local Ray instance (default: all)")
    ap.add_argument("--address", default=None,
                    help="join an existing Ray cluster (e.g. auto or ray://HOST:10001)")
    ap.add_argument("--out", default="out/ray-campaign", help="output directory")
    ap.add_argument("--plans", type=int, default=1, help="receding plans per scenario")
    ap.add_argument("--steps", type=int, default=0, help="steps per plan (0: the family's)")
    ap.add_argument("--time-limit", type=float, default=20.0, help="stage-1 limit per plan (s)")
    ap.add_argument("--backend", default="auto", choices=strider.BACKENDS)
    args = ap.parse_args(argv)
    report = run_campaign(args.count, args.out, workers=args.workers, address=args.address,
                          plans=args.plans, steps=args.steps, time_limit=args.time_limit,
                          backend=args.backend)
    print(f"{report['scenarios']} scenarios on {report['cpus']} Ray CPU(s) in "
          f"{report['wall_seconds']:.1f} s: {report['plans_per_second']:.2f} plans/s; "
          f"statuses {report['statuses']}")
    print(f"wrote {os.path.join(args.out, 'summary.csv')} and summary.json")
    bad = [r for r in report["rows"] if r["status"] in ("check-failed", "panic")]
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
