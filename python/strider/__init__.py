"""strider: mixed-integer convex legged-locomotion planning and its modeling DSL, from Python.

The planner::

    import strider
    s = strider.Scenario.from_file("scenarios/steps.json")
    plan = strider.plan(s, backend="outer-approximation", time_limit=60)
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

Every solve releases the GIL. Errors are ``StriderError`` subclasses carrying the Rust messages.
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
