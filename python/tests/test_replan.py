"""Replanning from Python (strider.Replanner): the first call is the scenario's first plan, calls
with the same stance keep the model and agree with a replanner that declares every model, a
moved stance declares a new one, and bad input raises errors naming the field."""

import pytest

import strider


def rel(a, b):
    return abs(a - b) / max(abs(a), abs(b), 1.0)


def flat8(scenarios):
    return strider.Scenario.from_file(scenarios / "flat.json").with_horizon(8, 1)


def test_a_replan_from_the_start_is_the_first_plan(scenarios):
    s = flat8(scenarios)
    plan = strider.plan(s, backend="branch-and-bound")
    first = plan.footsteps.positions[:4].tolist()
    goal = s.to_dict()["goal"]
    r = strider.Replanner(s)
    res = r.replan(first, goal=(goal["position"][0], goal["position"][1], goal.get("yaw", 0.0)))
    assert res.status == "optimal"
    assert rel(res.objective, plan.contact_objectives[0]) <= 2e-4
    assert res.positions.shape == (4 + 8, 3)
    assert res.positions[:4].tolist() == first
    assert res.phases[:4] == [0, 0, 0, 0]
    assert res.legs[:4] == r.legs == s.legs
    assert not res.kept_model
    assert 0.0 < res.solve_seconds <= res.seconds


def test_same_stance_calls_keep_the_model_and_agree_with_declared_ones(scenarios):
    s = flat8(scenarios)
    stance = strider.plan(s, backend="branch-and-bound").footsteps.positions[:4].tolist()
    kept = strider.Replanner(s)
    declared = strider.Replanner(s, keep_model=False)
    flags = []
    for k in range(5):
        if k == 3:  # the robot stepped: every foot 3 cm ahead
            stance = [[p[0] + 0.03, p[1], p[2]] for p in stance]
        goal = (3.0, 0.013 + 0.01 * k, 0.0)
        a = kept.replan(stance, goal=goal)
        b = declared.replan(stance, goal=goal)
        assert a.status == b.status == "optimal"
        assert rel(a.objective, b.objective) <= 2e-4, (k, a.objective, b.objective)
        assert not b.kept_model
        flags.append(a.kept_model)
    assert flags == [False, True, True, False, True]
    assert kept.replans == 5 and kept.kept_model_replans == 3
    assert "5 replans" in repr(kept)


def test_bad_stances_and_goals_name_the_field(scenarios):
    s = flat8(scenarios)
    stance = strider.plan(s, backend="branch-and-bound").footsteps.positions[:4].tolist()
    r = strider.Replanner(s)
    with pytest.raises(strider.PlannerError, match="start.feet"):
        r.replan(stance[:3], goal=(3.0, 0.0, 0.0))
    with pytest.raises(ValueError, match=r"stance\[1\]"):
        r.replan([stance[0], stance[1][:2], stance[2], stance[3]], goal=(3.0, 0.0, 0.0))
    off = [list(p) for p in stance]
    off[2] = [50.0, 50.0, 0.0]
    with pytest.raises(strider.PlannerError, match="start.feet"):
        r.replan(off, goal=(3.0, 0.0, 0.0))
    with pytest.raises(strider.PlannerError, match=r"goal.position\[0\]"):
        r.replan(stance, goal=(1e9, 0.0, 0.0))
    with pytest.raises(ValueError, match="backend"):
        strider.Replanner(s, backend="cplex")
    assert r.replans == 0
    assert r.replan(stance, goal=(3.0, 0.0, 0.0)).status == "optimal"
