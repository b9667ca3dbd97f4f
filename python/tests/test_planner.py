"""The planner from Python: the same optima as planner/tests/contact_plans.rs, arrays, check,
export, errors, and the GIL released during solves."""

import json
import threading

import numpy as np
import pytest

import strider

# steps.json plan 0 (README, "Plan 0 of steps.json"): J1 = 2971.31 on every backend and encoding.
STEPS_PLAN0 = 2971.31
# flat.json with N_f = 8: the Rust test flat_nf8_backends_and_gait_encodings_agree asserts that
# both backends and both encodings agree; the value it reaches (measured) is J1 = 31400.08.
FLAT_NF8 = 31400.08


def rel(a, b):
    return abs(a - b) / max(abs(a), abs(b), 1.0)


def test_flat_nf8_backends_agree_and_plan_checks(scenarios):
    s = strider.Scenario.from_file(scenarios / "flat.json").with_horizon(8, 1)
    objs = []
    for backend in ["outer-approximation", "branch-and-bound"]:
        p = strider.plan(s, backend=backend, rel_gap=1e-7)
        assert p.contact_statuses == ["optimal"]
        assert strider.check(s, p) == []
        objs.append(p.contact_objectives[0])
    assert rel(objs[0], objs[1]) <= 1e-4, objs
    assert objs[0] == pytest.approx(FLAT_NF8, abs=0.01)
    f = p.footsteps
    assert f.positions.shape == (4 + 8, 3)
    assert f.yaw.shape == (12,) and f.leg.shape == (12,) and f.region.shape == (12,)
    np.testing.assert_allclose(f.positions[:, 2], 0.0, atol=1e-6)  # flat ground
    np.testing.assert_allclose(f.yaw, 0.0, atol=1e-6)
    assert list(f.phase[:4]) == [0, 0, 0, 0]
    assert sorted(set(f.leg.tolist())) == [0, 1, 2, 3]
    assert f.leg_names == s.legs
    m = p.motion
    n = len(m.t)
    assert n > 0 and m.com.shape == (n, 3) and m.com_velocity.shape == (n, 3)
    assert m.angular_momentum.shape == (n, 3) and m.cwc_margin.shape == (n,)
    assert np.all(np.diff(m.t) >= 0)
    assert m.cwc_margin.min() >= -1e-6  # the robust plan keeps the margin


def test_steps_plan0_optimum_and_roundtrip(scenarios):
    s = strider.Scenario.from_file(scenarios / "steps.json").with_horizon(12, 1)
    p = strider.plan(s, backend="outer-approximation")
    assert p.contact_statuses == ["optimal"]
    assert p.contact_objectives[0] == pytest.approx(STEPS_PLAN0, abs=0.01)
    assert strider.check(s, p) == []
    text = p.to_json()
    back = strider.Plan.from_json(text)
    assert back.contact_objectives == p.contact_objectives
    d = json.loads(text)
    assert len(d["footsteps"]) == len(p.footsteps.yaw) == 4 + 12
    assert p.to_dict()["scenario"] == s.name
    # heights follow the platforms: some foot is off the ground
    assert p.footsteps.positions[:, 2].max() > 0.02
    # one swing path per planned footstep, landing on it, above both ends by the clearance
    assert len(p.swing) == 12
    for sw in p.swing:
        assert sw.positions.shape == (len(sw.t), 3)
        assert (sw.t[1:] > sw.t[:-1]).all()
        assert sw.positions[-1] == pytest.approx(p.footsteps.positions[sw.footstep])
        ends = max(sw.positions[0, 2], sw.positions[-1, 2])
        assert sw.positions[:, 2].max() >= ends + 0.01 - 1e-9


def test_scenario_from_dict_and_export(scenarios):
    d = json.loads((scenarios / "flat.json").read_text())
    s = strider.Scenario.from_dict(d).with_horizon(8, 1)
    assert s.steps == 8 and s.plans == 1
    mps = strider.export(s, "contact", 0, "mps")
    assert mps.startswith("NAME") or "ROWS" in mps
    text = strider.export(s, stage="contact", plan_index=0, format="text")
    assert "bigM" in text
    with pytest.raises(ValueError, match="plan_index"):
        strider.export(s, "contact", 5, "mps")
    with pytest.raises(ValueError, match="stage"):
        strider.export(s, "nope", 0, "mps")


def test_bad_scenarios_raise(scenarios, tmp_path):
    d = json.loads((scenarios / "flat.json").read_text())
    d["regions"][0]["vertices"] = [[0, 0, 0], [1, 1, 0], [1, 0, 0], [0, 1, 0]]  # not convex
    with pytest.raises(strider.PlannerError, match=r"regions\[0\]"):
        strider.Scenario.from_dict(d)
    with pytest.raises(strider.PlannerError, match="missing.json"):
        strider.Scenario.from_file(tmp_path / "missing.json")
    with pytest.raises(strider.PlannerError):
        strider.Scenario.from_json("{not json")
    s = strider.Scenario.from_file(scenarios / "flat.json")
    with pytest.raises(strider.PlannerError, match="horizon"):
        s.with_horizon(100000, 1)
    with pytest.raises(ValueError, match="unknown backend"):
        strider.plan(s, backend="gurobi")
    with pytest.raises(strider.PlannerError):
        strider.Plan.from_json('{"format": 1}')


def test_gil_is_released_during_a_plan(scenarios):
    """A Python thread keeps counting while another thread is inside a solve.

    The switch interval is raised to 1 s, so a thread holding the GIL keeps it for the whole
    solve (~0.1 s): the counter could then not advance between `before` and `after`. It does
    only because the solve releases the GIL.
    """
    import sys

    s = strider.Scenario.from_file(scenarios / "flat.json").with_horizon(8, 1)
    done = threading.Event()
    counts = {"n": 0}

    def counter():
        while not done.is_set():
            counts["n"] += 1

    old = sys.getswitchinterval()
    sys.setswitchinterval(1.0)
    t = threading.Thread(target=counter)
    try:
        t.start()
        before = counts["n"]
        p = strider.plan(s, backend="branch-and-bound")
        after = counts["n"]
    finally:
        done.set()
        t.join()
        sys.setswitchinterval(old)
    assert p.contact_statuses == ["optimal"]
    assert after - before > 100, (before, after)


def test_generate_family_seed_and_errors():
    a = strider.generate("stairs", 3)
    b = strider.generate("stairs", 3)
    assert a.to_dict() == b.to_dict()  # deterministic per seed
    assert len(a.regions) >= 2
    with pytest.raises(strider.PlannerError, match="unknown family"):
        strider.generate("nope", 1)
    with pytest.raises(strider.PlannerError, match="params"):
        strider.generate("stairs", 1, no_such_param=1.0)


def test_terrain_from_heightmap_finds_the_two_treads_of_a_step():
    # 0.8 m x 0.5 m at 5 mm: z = 0 for x < 0.4 m, z = 0.03 m beyond (row 0 = smallest y).
    res = 0.005
    z = np.zeros((100, 160))
    z[:, 80:] = 0.03
    regions = strider.terrain_from_heightmap(z, res, origin=(-0.2, -0.25))
    assert len(regions) == 2, regions
    heights = sorted({round(v[2], 3) for r in regions for v in r["vertices"]})
    assert heights == [0.0, 0.03]
    edge = -0.2 + 80 * res
    for r in regions:
        xs = [v[0] for v in r["vertices"]]
        zs = {round(v[2], 3) for v in r["vertices"]}
        # No region crosses the step edge; each lies on its own side.
        assert (max(xs) < edge) if zs == {0.0} else (min(xs) > edge), r
    # The regions are a scenario's "regions".
    d = {
        "name": "step",
        "robot": "littledog",
        "friction": 1.0,
        "regions": regions,
        "start": {"position": [-0.05, 0.0], "yaw": 0.0},
        "goal": {"position": [0.35, 0.0], "yaw": 0.0},
        "horizon": {"steps": 8, "plans": 1},
    }
    assert len(strider.Scenario.from_dict(d).regions) == 2


def test_terrain_from_heightmap_bad_input_raises():
    with pytest.raises(strider.PlannerError, match="resolution"):
        strider.terrain_from_heightmap(np.zeros((10, 10)), -1.0)
    with pytest.raises(strider.PlannerError):
        strider.terrain_from_heightmap(np.full((20, 20), np.nan), 0.01)
    with pytest.raises(TypeError):
        strider.terrain_from_heightmap(np.zeros(10), 0.01)


def test_region_transitions_are_exact(scenarios):
    # The exact region-transition rows (README "Many regions"): more rows, the same stage-1 optimum.
    s = strider.Scenario.from_file(str(scenarios / "steps.json")).with_horizon(8, 1)
    plain = strider.export(s, "contact", 0, "lp")
    strong = strider.export(s, "contact", 0, "lp", region_transitions=True)
    assert "transition_" not in plain
    assert "transition_delta" in strong and "transition_step" in strong
    a = strider.plan(s, backend="lp-branch-and-bound")
    b = strider.plan(s, backend="lp-branch-and-bound", region_transitions=True)
    assert strider.check(s, b) == []
    ja, jb = a.contact_objectives[0], b.contact_objectives[0]
    assert abs(ja - jb) <= 2e-4 * abs(ja), (ja, jb)


def test_auto_backend_is_the_default_and_records_its_engine(scenarios):
    # backend="auto" (README "Backends"): LP/NLP branch-and-bound on steps.json's few regions,
    # the same optimum as outer approximation; the chosen engine is named in plan.json.
    assert "auto" in strider.BACKENDS
    s = strider.Scenario.from_file(str(scenarios / "steps.json")).with_horizon(8, 1)
    a = strider.plan(s)
    b = strider.plan(s, backend="outer-approximation")
    assert strider.check(s, a) == []
    assert json.loads(a.to_json())["contact_solves"][0]["backend"] == "lp-branch-and-bound"
    assert a.contact_backends == ["lp-branch-and-bound"]
    assert b.contact_backends == ["outer-approximation"]
    assert rel(a.contact_objectives[0], b.contact_objectives[0]) <= 1e-4
