"""strider from Python, notebook style: run with `python python/examples/quickstart.py`
from the repository root (after `make test-python` or `pip install ./python`)."""

# %% The modeling DSL: a small MIQP solved on two backends
import pathlib

import numpy as np

import strider

m = strider.Model("quickstart")
x = m.continuous("x", 0, 10)
y = m.continuous("y", 0, 10)
z = m.binary("z")
m.add_constraint("cover", x + y >= 6)
m.add_implication("switch", z, x <= 3, on=1)  # z = 1 => x <= 3, M derived from x's bounds
m.add_constraint("yz", y - 10 * z <= 0)
m.minimize(strider.square(x - 4) + y + 0.5 * z)
print(m.dump())
for backend in ["branch-and-bound", "outer-approximation"]:
    sol = m.solve(backend=backend)
    print(backend, sol.status, sol.objective, sol.value(x), sol.value(y), sol.value(z))
    assert m.check(sol) == []

# %% The planner: the first plan of steps.json
root = pathlib.Path(__file__).resolve().parents[2]
scenario = strider.Scenario.from_file(root / "scenarios" / "steps.json").with_horizon(12, 1)
plan = strider.plan(scenario, backend="outer-approximation", time_limit=60)
print(plan, "J1 =", plan.contact_objectives)
f = plan.footsteps
for i in range(len(f.yaw)):
    print(f"{f.leg_names[f.leg[i]]:>3} phase {f.phase[i]:2d} on {f.region_names[f.region[i]]:<8}"
          f" at {np.round(f.positions[i], 3)}")
print("min CWC margin (robust):", plan.motion.cwc_margin.min())
print("min CWC margin (ZMP):   ", plan.zmp_baseline.cwc_margin.min())
assert strider.check(scenario, plan) == []

# %% Export the stage-1 model for another solver
mps = strider.export(scenario, stage="contact", plan_index=0, format="mps")
print(mps.splitlines()[0], "...", len(mps.splitlines()), "lines")
