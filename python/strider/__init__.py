"""strider: mixed-integer convex legged-locomotion planning and its modeling DSL, from Python.

The planner::

    import strider
    s = strider.Scenario.from_file("scenarios/steps.json")
    plan = strider.plan(s, time_limit=60)
    plan.footsteps.positions      # N x 3 NumPy array
    plan.motion.com               # samples x 3
    assert strider.check(s, plan) == []

The modeling DSL::

    m = strider.Model("demo")
    x = m.continuous("x", 0, 10)
    z = m.binary("z")
    m.add_constraint("c", x + 2 * z >= 3)
    m.add_implication("switch", z, x <= 3, on=1)
    m.minimize(strider.square(x - 4) + z)
    sol = m.solve(backend="branch-and-bound")
    sol.status, sol.objective, sol.value(x)

Replanning from the stance the robot measures (about a millisecond per call on flat ground; the
model and the solver are kept while the stance stays the same)::

    r = strider.Replanner(s.with_horizon(8, 1))
    res = r.replan(stance, goal=(3.0, 0.1, 0.0), yaw=0.0)   # stance: one [x, y, z] per leg
    res.positions, res.phases, res.objective, res.seconds, res.kept_model

Every solve releases the GIL (a replan holds it). Errors are ``StriderError`` subclasses carrying the Rust messages.
"""

from ._strider import (  # noqa: F401
    BACKENDS,
    FAMILIES,
    ROBOTS,
    Constraint,
    Expr,
    Footsteps,
    Model,
    ModelError,
    Motion,
    Plan,
    PlannerError,
    Replan,
    Replanner,
    Scenario,
    Solution,
    SolveError,
    StriderError,
    Swing,
    Var,
    check,
    export,
    generate,
    plan,
    square,
    sum,
    terrain_from_heightmap,
)

__all__ = [
    "BACKENDS",
    "FAMILIES",
    "ROBOTS",
    "Constraint",
    "Expr",
    "Footsteps",
    "Model",
    "ModelError",
    "Motion",
    "Plan",
    "PlannerError",
    "Replan",
    "Replanner",
    "Scenario",
    "Solution",
    "SolveError",
    "StriderError",
    "Swing",
    "Var",
    "check",
    "export",
    "generate",
    "plan",
    "square",
    "sum",
    "terrain_from_heightmap",
]
