"""The modeling DSL from Python: operators, reformulations, two backends, formats, errors."""

import math

import numpy as np
import pytest

import strider


def small_miqp():
    # min (x-4)^2 + y  s.t. x + y >= 6, z=1 => x <= 3, y <= 10 z ... over x in [0,10], y in [0,10]
    m = strider.Model("small")
    x = m.continuous("x", 0, 10)
    y = m.continuous("y", 0, 10)
    z = m.binary("z")
    m.add_constraint("cover", x + y >= 6)
    m.add_implication("switch", z, x <= 3, on=1)
    m.add_constraint("yz", y - 10 * z <= 0)
    m.minimize(strider.square(x - 4) + y + 0.5 * z)
    return m, x, y, z


def test_miqp_on_three_backends_agree_and_check():
    # z = 0 forces y = 0, so x >= 6 and the objective is (6-4)^2 = 4;
    # z = 1 gives x <= 3: x = 3, y = 3, objective 1 + 3 + 0.5 = 4.5. Optimum 4 at x=6, y=0, z=0.
    results = {}
    for backend in ["branch-and-bound", "outer-approximation", "lp-branch-and-bound"]:
        m, x, y, z = small_miqp()
        sol = m.solve(backend=backend)
        assert sol.status == "optimal", backend
        assert sol.objective == pytest.approx(4.0, abs=1e-5)
        assert sol.value(x) == pytest.approx(6.0, abs=1e-4)
        assert sol.value(y) == pytest.approx(0.0, abs=1e-4)
        assert sol.value(z) == pytest.approx(0.0, abs=1e-6)
        assert m.check(sol) == []
        # the objective re-evaluated from the values
        assert sol.value(strider.square(x - 4) + y + 0.5 * z) == pytest.approx(sol.objective, abs=1e-6)
        results[backend] = sol.objective
    assert results["branch-and-bound"] == pytest.approx(results["outer-approximation"], abs=1e-6)
    assert results["lp-branch-and-bound"] == pytest.approx(results["outer-approximation"], abs=1e-6)


def test_the_portfolio_races_two_engines():
    m, x, y, z = small_miqp()
    sol = m.solve(backend="portfolio", threads=2)
    assert sol.status == "optimal"
    assert sol.objective == pytest.approx(4.0, abs=1e-5)
    assert m.check(sol) == []


def test_milp_on_highs_and_good_lp():
    for backend in ["highs", "good-lp"]:
        m = strider.Model("milp")
        a = m.integer("a", 0, 10)
        b = m.integer("b", 0, 10)
        m.add_constraint("cap", 3 * a + 2 * b <= 12)
        m.add_constraint("pair", a - b <= 1)
        m.maximize(5 * a + 4 * b)
        sol = m.solve(backend=backend)
        assert sol.status == "optimal"
        # a=2, b=3: 6+6=12 <= 12, objective 22 (a=3,b=1: 19; a=0,b=6: 24 but 12<=12 ok!)
        # enumerate to be sure
        best = max(5 * i + 4 * j for i in range(11) for j in range(11) if 3 * i + 2 * j <= 12 and i - j <= 1)
        assert sol.objective == pytest.approx(best)
        assert 3 * sol.value(a) + 2 * sol.value(b) <= 12 + 1e-6
        assert m.check(sol) == []


def test_cone_on_clarabel_and_branch_and_bound():
    # min t s.t. ||(x - 3, y - 4)|| <= t, x + y = 0 -> distance from (3,4) to the line x+y=0 = 7/sqrt(2)
    for backend in ["clarabel", "branch-and-bound"]:
        m = strider.Model("cone")
        x = m.continuous("x", -10, 10)
        y = m.continuous("y", -10, 10)
        t = m.continuous("t", 0, 100)
        m.add_constraint("line", x + y == 0)
        m.add_cone("dist", t, [x - 3, y - 4])
        m.minimize(t)
        sol = m.solve(backend=backend)
        assert sol.status in ("optimal", "almost-optimal")
        assert sol.objective == pytest.approx(7 / math.sqrt(2), abs=1e-5)
        assert m.check(sol, tol=1e-5) == []


def test_segment_selection_tent():
    m = strider.Model("tent")
    x = m.continuous("x", 0, 10)
    y = m.continuous("y", -10, 10)
    sel = m.add_segment_selection("tent", x, y, [(0, 5, 1, 0), (5, 10, -1, 10)])
    assert [s.name for s in sel] == [s.name for s in sel] and len(sel) == 2
    m.maximize(y)
    sol = m.solve(backend="highs")
    assert sol.status == "optimal"
    assert sol.objective == pytest.approx(5.0, abs=1e-6)
    assert sol.value(x) == pytest.approx(5.0, abs=1e-6)
    assert m.check(sol) == []


def test_python_sum_and_strider_sum():
    m = strider.Model("sums")
    xs = [m.continuous(f"x[{i}]", 0, 1) for i in range(4)]
    m.add_constraint("total", sum(xs) == 2)
    m.add_constraint("first", strider.sum(xs[:2]) <= 0.5)
    m.maximize(strider.sum(i * x for i, x in enumerate(xs)))
    sol = m.solve(backend="highs")
    # x3 = 1, x2 = 1 (sum 2, first two 0) -> objective 5
    assert sol.objective == pytest.approx(5.0)
    np.testing.assert_allclose(sol.values, [0, 0, 1, 1], atol=1e-8)


def test_dump_mps_lp():
    m, x, y, z = small_miqp()
    dump = m.dump()
    assert "switch" in dump and "cover" in dump
    mps = m.to_mps()
    assert "QUADOBJ" in mps and "cover" in mps
    assert "cover" in m.to_lp()
    assert "bigM" in m.dump_milp()
    assert m.num_vars == 3 and m.num_constraints == 3
    assert "QP" in m.problem_class


def test_bad_input_raises_not_crashes():
    m = strider.Model("bad")
    x = m.continuous("x", 0, 10)
    free = m.continuous("free")
    z = m.binary("z")
    with pytest.raises(strider.ModelError, match="x"):
        m.continuous("x", 0, 1)  # duplicate name
    with pytest.raises(strider.ModelError):
        m.continuous("empty", 2, 1)  # empty bounds
    with pytest.raises(strider.ModelError, match="free"):
        m.add_implication("imp", z, free <= 3)  # big-M over an unbounded variable
    with pytest.raises(ValueError, match="on=2"):
        m.add_implication("imp2", z, x <= 3, on=2)
    with pytest.raises(strider.ModelError, match="quadratic"):
        m.add_constraint("q", x * x <= 3)
    with pytest.raises(TypeError, match="strict"):
        x < 3
    with pytest.raises(TypeError):
        x * x * x
    with pytest.raises(TypeError):
        x + "a"
    with pytest.raises(ValueError, match="unknown backend"):
        m.solve(backend="gurobi")
    with pytest.raises(ValueError, match="time_limit"):
        m.solve(time_limit=-1)
    with pytest.raises(strider.ModelError):
        m.minimize(-strider.square(x))  # non-convex
    other = strider.Model("other")
    y = other.continuous("y", 0, 1)
    with pytest.raises(strider.ModelError, match="another model"):
        m.add_product("p", z, y)
    m.add_constraint("ok", x >= 1)
    m.minimize(x)
    sol = m.solve(backend="highs")
    assert sol.objective == pytest.approx(1.0)
    with pytest.raises(ValueError, match="another model"):
        sol.value(y)
    with pytest.raises(strider.ModelError):
        strider.Model("nan").continuous("x", float("nan"), 1)


def test_solve_error_names_alternatives():
    m, x, y, z = small_miqp()
    with pytest.raises(strider.SolveError) as e:
        m.solve(backend="highs")  # HiGHS refuses MIQP
    assert "BranchAndBound" in str(e.value) or "branch-and-bound" in str(e.value)


def test_infeasible_has_no_point():
    m = strider.Model("inf")
    x = m.continuous("x", 0, 1)
    m.add_constraint("c", x >= 2)
    m.minimize(x)
    sol = m.solve(backend="highs")
    assert sol.status == "infeasible"
    assert not sol.has_point
    with pytest.raises(ValueError, match="no point"):
        sol.value(x)
