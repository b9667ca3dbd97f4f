//! The `auto` stage-1 backend (`planner::contact::EngineByRegions`): the region binaries it
//! counts are the pruned model's, it sends few-region models to its first engine and
//! many-region ones to its second, and its answers are those engines' answers (cross-checked
//! against another engine on the same model).

use super::region_pruning::{steps_plan0, stone_grid, ROWS_2, ROWS_8};
use modeling::{Options, Session, Solution, Solver};
use planner::contact::{ContactModel, ContactPlanner, EngineByRegions, RegionCount};
use planner::scenario::{Horizon, Scenario};

fn auto() -> EngineByRegions {
    EngineByRegions::new(
        Box::new(solvers::BranchAndBound::lp_nlp()),
        Box::new(solvers::OuterApproximation::new()),
    )
}

/// Plan 0's default (pruned) model of `s`.
fn plan0(s: &Scenario) -> ContactModel {
    let oa = solvers::OuterApproximation::new();
    let input = ContactPlanner::new(&oa).first_input(s);
    match ContactModel::build(&input) {
        Ok(m) => m,
        Err(e) => panic!("{}: {e}", s.name()),
    }
}

/// Region binaries and their distinct regions from the reachability analysis: a step with two
/// or more reachable regions has one binary per region, a step with one has none.
fn binaries_from_reach(cm: &ContactModel) -> (usize, usize) {
    let reach = cm.reachability.as_ref().expect("pruning is the default");
    let with_binaries: Vec<&Vec<usize>> = reach
        .steps
        .iter()
        .map(|s| &s.regions)
        .filter(|r| r.len() > 1)
        .collect();
    let mut distinct: Vec<usize> = with_binaries
        .iter()
        .flat_map(|r| r.iter().copied())
        .collect();
    distinct.sort_unstable();
    distinct.dedup();
    (with_binaries.iter().map(|r| r.len()).sum(), distinct.len())
}

fn solve(solver: &dyn Solver, cm: &ContactModel, gap: f64) -> Solution {
    let o = Options::default().threads(1).rel_gap(gap);
    let sol = match solver.solve(&cm.model, &o) {
        Ok(s) => s,
        Err(e) => panic!("{}: {e}", solver.name()),
    };
    assert!(sol.has_point(), "{}: {}", solver.name(), sol.status);
    let v = cm.model.check(&sol, 1e-5);
    assert!(v.is_empty(), "{}: {:?}", solver.name(), v.first());
    sol
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(1.0)
}

#[test]
fn region_count_is_the_pruned_models_region_binaries() {
    // The third: ten stones, each step may reach most of them — many binaries per step over
    // few regions (as blocks.json's later plans), which stays with the first engine.
    let cases = [
        (steps_plan0(), false),
        (stone_grid(&ROWS_2, 20, 1, 12, 1), true),
        (stone_grid(&ROWS_2, 5, 1, 12, 1), false),
        (stone_grid(&ROWS_8, 20, 1, 12, 1), true),
    ];
    let choice = auto();
    for (s, many) in cases {
        let cm = plan0(&s);
        let c = RegionCount::of(&cm.model);
        eprintln!(
            "{}: {} region binaries over {} regions and {} movable steps",
            s.name(),
            c.region_binaries,
            c.regions,
            c.movable_steps
        );
        assert_eq!(c.movable_steps, cm.steps, "{}", s.name());
        let (binaries, regions) = binaries_from_reach(&cm);
        assert_eq!(c.region_binaries, binaries, "{}", s.name());
        assert_eq!(c.regions, regions, "{}", s.name());
        assert_eq!(choice.takes_many_regions(&cm.model), many, "{}", s.name());
        let engine = choice.engine_for(&cm.model).name().to_string();
        let expected = if many {
            "outer-approximation"
        } else {
            "lp-branch-and-bound"
        };
        assert_eq!(engine, expected, "{}", s.name());
    }
    // A model that is not stage 1 has no region binaries and goes to the first engine.
    let mut m = modeling::Model::new("not stage 1");
    let x = m.binary("x").expect("binary");
    m.minimize(-1.0 * x).expect("objective");
    assert_eq!(RegionCount::of(&m).per_step(), 0.0);
    assert!(!choice.takes_many_regions(&m));
}

#[test]
fn auto_answers_are_the_chosen_engines_and_agree_across_engines() {
    let choice = auto();
    // Few regions: steps.json plan 0, against outer approximation.
    let steps = steps_plan0();
    let cm = plan0(&steps);
    let gap = steps.contact().mip_gap;
    let a = solve(&choice, &cm, gap);
    assert_eq!(a.backend, "lp-branch-and-bound");
    let oa = solve(&solvers::OuterApproximation::new(), &cm, gap);
    assert!(
        rel(a.objective, oa.objective) <= 1e-4,
        "{} vs {}",
        a.objective,
        oa.objective
    );
    assert!((a.objective - 2971.3146).abs() < 1e-3, "{}", a.objective);
    // Many regions: a 40-stone grid, 8 steps, against LP/NLP branch-and-bound.
    let grid = stone_grid(&ROWS_2, 20, 1, 8, 1);
    let cg = plan0(&grid);
    assert!(choice.takes_many_regions(&cg.model), "grid40, 8 steps");
    let b = solve(&choice, &cg, 1e-6);
    assert_eq!(b.backend, "outer-approximation");
    let lp = solve(&solvers::BranchAndBound::lp_nlp(), &cg, 1e-6);
    assert!(
        rel(b.objective, lp.objective) <= 1e-5,
        "{} vs {}",
        b.objective,
        lp.objective
    );
}

#[test]
fn auto_sessions_keep_the_chosen_engines_session() {
    // Branch-and-bound on Clarabel keeps presolve and relaxation across identical models.
    let choice = EngineByRegions::new(
        Box::new(solvers::BranchAndBound::new()),
        Box::new(solvers::OuterApproximation::new()),
    );
    let mut flat = super::region_pruning::scenario("flat");
    flat.set_horizon(Horizon { steps: 8, plans: 1 })
        .expect("horizon");
    let cm = plan0(&flat);
    let o = Options::default().threads(1);
    let mut session = Session::open(&choice);
    let first = session.solve(&cm.model, &o).expect("first solve");
    let second = session.solve(&cm.model, &o).expect("second solve");
    assert_eq!(second.backend, "branch-and-bound");
    assert!(rel(first.objective, second.objective) <= 1e-6);
    assert!(session.reuses() >= 1, "reuses {}", session.reuses());
    // The thresholds are settings: with none allowed, every model with a region binary goes to
    // the many-regions engine.
    let steps = plan0(&steps_plan0());
    let mut strict = auto();
    assert_eq!(
        strict.engine_for(&steps.model).name(),
        "lp-branch-and-bound"
    );
    strict.max_per_step = 0.0;
    strict.max_regions = 0;
    assert_eq!(
        strict.engine_for(&steps.model).name(),
        "outer-approximation"
    );
}
