//! The stage-1 model as named parts (planner::contact::parts): the standard list declares
//! exactly the model `ContactModel::build` declares; a list with a part missing or misnamed
//! fails with an error naming the parts, never a panic; a user part reaches every variable
//! through typed accessors and its objective terms are minimised with J₁.

use modeling::{LinExpr, QuadExpr};
use planner::contact::{ContactContext, ContactModel, ContactPart, ContactParts, ContactPlanner};
use planner::scenario::{Horizon, Scenario};
use planner::PlannerError;

fn flat(steps: usize) -> Scenario {
    let mut s = Scenario::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../scenarios/flat.json"
    ))
    .unwrap();
    s.set_horizon(Horizon { steps, plans: 1 }).unwrap();
    s
}

#[test]
fn the_standard_parts_declare_the_model_of_contact_model_build() {
    let s = flat(8);
    let oa = solvers::OuterApproximation::new();
    let input = ContactPlanner::new(&oa).first_input(&s);
    let a = ContactModel::build(&input).unwrap();
    let b = ContactParts::from_formulation(&input.formulation)
        .build(&input)
        .unwrap();
    assert_eq!(a.model.dump(), b.model.dump());
    assert_eq!(a.cos.len(), 1 + 8 / 4);
    assert_eq!(a.dz.len(), 8);
    assert!(a.gait.is_some());
}

#[test]
fn missing_and_unknown_parts_are_errors_that_name_them() {
    let s = flat(4);
    let oa = solvers::OuterApproximation::new();
    let input = ContactPlanner::new(&oa).first_input(&s);
    let parts = ContactParts::from_formulation(&input.formulation);
    let e = parts
        .clone()
        .remove("yaw")
        .unwrap()
        .build(&input)
        .unwrap_err();
    assert!(
        e.to_string()
            .contains("part `reachability` needs the yaw grid, which the `yaw` part declares"),
        "{e}"
    );
    let e = parts
        .clone()
        .remove("terrain")
        .unwrap()
        .build(&input)
        .unwrap_err();
    assert!(e.to_string().contains("the `terrain` part declares"), "{e}");
    let e = parts
        .replace("yaws", planner::contact::parts::ObjectivePart)
        .unwrap_err();
    assert!(e.to_string().contains("no part named `yaws`"), "{e}");
}

/// Keeps the trunk of every block at y ≥ `min_y` and rewards forward trunk motion.
struct KeepLeft {
    min_y: f64,
}

impl ContactPart for KeepLeft {
    fn name(&self) -> &str {
        "keep_left"
    }
    fn declare(&self, cx: &mut ContactContext) -> Result<(), PlannerError> {
        for b in 1..=cx.blocks() {
            let [_, py] = cx.trunk(b)?;
            cx.model
                .add_constraint(format!("keep_left[{b}]"), py.geq(self.min_y))?;
        }
        let [px, _] = cx.trunk(cx.blocks())?;
        cx.add_objective(QuadExpr::from(-1.0 * px));
        // Typed accessors reach the other parts' variables.
        let _: LinExpr = cx.cos(1)? + cx.sin(1)?;
        let _ = (cx.dz(0)?, cx.delta(0)?, cx.phase(0)?, cx.gait()?);
        Ok(())
    }
}

#[test]
fn a_user_part_constrains_and_adds_to_the_objective() {
    let s = flat(8);
    let oa = solvers::OuterApproximation::new();
    let planner = ContactPlanner::new(&oa);
    let base = planner.plan(&s).unwrap();
    let parts = ContactParts::from_formulation(&Default::default())
        .insert_after("objective", KeepLeft { min_y: 0.02 })
        .unwrap();
    let custom = ContactPlanner::new(&oa).with_parts(parts).plan(&s).unwrap();
    let n = 4;
    for blk in custom.footsteps.chunks(n).skip(1) {
        let y = blk.iter().map(|f| f.position[1]).sum::<f64>() / n as f64;
        assert!(y >= 0.02 - 1e-6, "trunk y {y}");
    }
    let y_base = base
        .footsteps
        .chunks(n)
        .last()
        .unwrap()
        .iter()
        .map(|f| f.position[1])
        .sum::<f64>()
        / n as f64;
    assert!(y_base < 0.02, "the rule must bind: base trunk y {y_base}");
}

/// The convex-hull encoding of S13 (`RegionHullPart` in place of `regions`) is an exact
/// reformulation: on tilted.json (steps with several reachable regions) it declares one copy of
/// the foot per region; branch-and-bound finds the big-M model's optimum within the scenario's
/// gap (1e-4), each model's proven bound is at most the other's optimum, and every foothold is
/// inside its region and on its plane.
#[test]
fn the_convex_hull_regions_give_the_big_m_optimum() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../scenarios/tilted.json");
    let mut s = Scenario::from_file(path).unwrap();
    s.set_horizon(Horizon { steps: 8, plans: 1 }).unwrap();
    let bnb = solvers::BranchAndBound::lp_nlp();
    let hull = ContactParts::from_formulation(&Default::default())
        .replace("regions", planner::contact::parts::RegionHullPart)
        .unwrap();
    let input = ContactPlanner::new(&bnb).first_input(&s);
    let cm = hull.build(&input).unwrap();
    assert!(
        cm.region.iter().any(|h| h.len() >= 2),
        "no step has a choice"
    );
    assert!(
        cm.model.dump().contains("hull["),
        "no region copies declared"
    );
    let base = ContactPlanner::new(&bnb).plan(&s).unwrap();
    let custom = ContactPlanner::new(&bnb).with_parts(hull).plan(&s).unwrap();
    let (a, b) = (&base.solves[0], &custom.solves[0]);
    let tol = 1e-4 * a.objective.abs();
    assert!(
        (a.objective - b.objective).abs() <= tol,
        "big-M {a:?} vs hull {b:?}"
    );
    let slack = 1e-9 * a.objective.abs();
    assert!(
        a.best_bound <= b.objective + slack,
        "big-M bound above the hull optimum: {a:?} {b:?}"
    );
    assert!(
        b.best_bound <= a.objective + slack,
        "hull bound above the big-M optimum: {a:?} {b:?}"
    );
    for f in &custom.footsteps {
        let r = s
            .regions()
            .iter()
            .find(|r| r.name() == f.region)
            .unwrap_or_else(|| panic!("no region {}", f.region));
        let [x, y, z] = f.position;
        assert!(r.contains_xy(x, y), "{f:?} outside {}", f.region);
        let nrm = r.normal();
        let off = nrm[0] * x + nrm[1] * y + nrm[2] * z - r.plane_offset();
        assert!(
            off.abs() <= 1e-6,
            "{f:?} off the plane of {} by {off}",
            f.region
        );
    }
}

/// A `regions` part that declares a binary for every region of the map, ignoring the pruned
/// lists (and no rows): enough to show a layout the transition rows cannot use.
struct EveryRegionBinaries;

impl ContactPart for EveryRegionBinaries {
    fn name(&self) -> &str {
        "regions"
    }
    fn declare(&self, cx: &mut ContactContext) -> Result<(), PlannerError> {
        let (n, count) = (cx.legs(), cx.input.regions.len());
        let mut vars = Vec::new();
        for i in 0..cx.steps() {
            let h = (0..count)
                .map(|r| cx.model.binary(format!("H[{},{r}]", n + i)))
                .collect::<Result<Vec<_>, _>>()?;
            vars.push(h);
        }
        let ids = vec![(0..count).collect(); cx.steps()];
        cx.set_regions(vars, ids);
        Ok(())
    }
}

/// The region-transition rows refuse region binaries that are not the pruned lists: an error
/// naming the part and the step, not a panic or silently misplaced rows.
#[test]
fn region_transitions_reject_a_foreign_region_layout() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../scenarios/tilted.json");
    let mut s = Scenario::from_file(path).unwrap();
    s.set_horizon(Horizon { steps: 8, plans: 1 }).unwrap();
    let fm = planner::contact::ContactFormulation {
        region_transitions: true,
        height_links: false,
        ..Default::default()
    };
    let parts = ContactParts::from_formulation(&fm)
        .replace("regions", EveryRegionBinaries)
        .unwrap();
    let bnb = solvers::BranchAndBound::lp_nlp();
    let mut input = ContactPlanner::new(&bnb).first_input(&s);
    input.formulation = fm;
    let msg = match parts.build(&input) {
        Ok(_) => panic!("a foreign layout was accepted"),
        Err(e) => e.to_string(),
    };
    assert!(
        msg.contains("region_transitions") && msg.contains("movable step 0"),
        "{msg}"
    );
}
