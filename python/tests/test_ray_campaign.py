"""The Ray campaign example (python/examples/ray_campaign.py) on a local Ray instance with two
CPUs: 20 generated scenarios over every family and both robots, planned as Ray tasks, gathered
into summary.csv / summary.json with `strider batch`'s columns. Every scenario must end planned
(and checked) or with a message naming the stage that found no plan; no check failure, no crash.
With STRIDER_BIN set (make test sets it), `strider batch` plans two of the same scenario files
and must write the same header and the same statuses and margins."""

import csv
import importlib.util
import json
import os
import subprocess
from pathlib import Path

import pytest

ray = pytest.importorskip("ray")

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "ray_campaign.py"


def load_example():
    spec = importlib.util.spec_from_file_location("ray_campaign", EXAMPLE)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def campaign(tmp_path_factory):
    mod = load_example()
    out = tmp_path_factory.mktemp("ray-campaign")
    report = mod.run_campaign(20, str(out), workers=2, plans=1, time_limit=20.0)
    return mod, out, report


def test_twenty_scenarios_planned_on_ray(campaign):
    mod, out, report = campaign
    rows = report["rows"]
    assert report["scenarios"] == len(rows) == 20
    assert report["cpus"] == 2
    import strider

    assert {r["family"] for r in rows} == set(strider.FAMILIES)
    assert {r["robot"] for r in rows} == set(strider.ROBOTS)
    for r in rows:
        assert r["status"] in ("planned", "stalled", "no-plan"), r
        if r["status"] == "no-plan":
            assert "stage" in r["error"] or "plan" in r["error"], r
        else:
            assert r["check"] == "ok", r
            assert r["min_robust_margin"] >= -1e-6, r
            assert r["stage1_seconds"] > 0 and r["nodes"] >= 0
    planned = [r for r in rows if r["status"] == "planned"]
    assert len(planned) >= 15, report["statuses"]
    print(f"ray campaign: {report['statuses']}, {report['plans_per_second']:.2f} plans/s")


def test_summary_files_have_the_batch_columns(campaign):
    mod, out, report = campaign
    with open(out / "summary.csv") as f:
        table = list(csv.reader(f))
    assert table[0] == mod.COLUMNS
    assert len(table) == 21
    data = json.loads((out / "summary.json").read_text())
    assert [list(d) for d in data] == [mod.COLUMNS] * 20
    for d in data:
        assert os.path.isfile(d["file"])


def test_same_rows_as_strider_batch(campaign, tmp_path):
    bin_path = os.environ.get("STRIDER_BIN")
    if not bin_path:
        pytest.skip("STRIDER_BIN not set (make test sets it)")
    mod, out, report = campaign
    picked = [r for r in report["rows"] if r["status"] == "planned"][:2]
    assert picked
    files = [r["file"] for r in picked]
    batch_out = tmp_path / "batch"
    run = subprocess.run(
        [bin_path, "batch", *files, "--jobs", "1", "--time-limit", "20", "-o", str(batch_out)],
        capture_output=True, text=True, timeout=600,
    )
    assert run.returncode == 0, run.stderr
    with open(batch_out / "summary.csv") as f:
        header = next(csv.reader(f))
    assert header == mod.COLUMNS
    batch_rows = {d["file"]: d for d in json.loads((batch_out / "summary.json").read_text())}
    for r in picked:
        b = batch_rows[r["file"]]
        assert (b["status"], b["family"], b["seed"], b["robot"], b["backends"]) == (
            r["status"], r["family"], r["seed"], r["robot"], r["backends"])
        assert b["min_robust_margin"] == pytest.approx(r["min_robust_margin"], rel=1e-6, abs=1e-6)
