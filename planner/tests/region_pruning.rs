//! Per-step region pruning (issue 9, part 3): the pruned stage-1 model has the optimum of the
//! unpruned one (stepping-stone grids, steps.json plan 0), the reach boxes contain every step of
//! plans pushed to the extremes of the reach, and a step that can reach no region is an error
//! naming it. The stone grids are built here (a terrain generator module is written elsewhere).

use modeling::{Options, Solution, Solver};
use planner::contact::{ContactFormulation, ContactModel, ContactPlanner, PlanInput};
use planner::error::PlannerError;
use planner::scenario::{Horizon, Region, Scenario};
use serde_json::json;

pub(crate) fn scenario(name: &str) -> Scenario {
    let path = format!("{}/../scenarios/{name}.json", env!("CARGO_MANIFEST_DIR"));
    match Scenario::from_file(&path) {
        Ok(s) => s,
        Err(e) => panic!("{path}: {e}"),
    }
}

/// splitmix64: a seeded, dependency-free generator for the height jitter.
struct Mix(u64);
impl Mix {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A grid of 0.05 m square stones at 0.07 m pitch over the steps.json corridor: `cols` columns
/// from x = −0.14 and one row per entry of `rows` (y of the row), heights jittered in [0, 1 cm].
pub(crate) fn stone_grid(
    rows: &[f64],
    cols: usize,
    seed: u64,
    steps: usize,
    plans: usize,
) -> Scenario {
    let mut rng = Mix(seed);
    let mut regions = Vec::new();
    for k in 0..cols {
        let cx = -0.14 + 0.07 * k as f64;
        for (m, &cy) in rows.iter().enumerate() {
            let z = 0.01 * rng.unit();
            let h = 0.025;
            regions.push(json!({
                "name": format!("stone_{k}_{m}"),
                "vertices": [[cx - h, cy - h, z], [cx + h, cy - h, z], [cx + h, cy + h, z], [cx - h, cy + h, z]],
            }));
        }
    }
    let v = json!({
        "name": format!("grid{}", regions.len()),
        "robot": "littledog",
        "friction": 0.5,
        "regions": regions,
        "start": {"position": [0.0, 0.0], "yaw": 0.0},
        "goal": {"position": [1.1, 0.0], "yaw": 0.0},
        "horizon": {"steps": steps, "plans": plans},
        "contact": {"mip_gap": 1e-7},
    });
    match Scenario::from_json_value(&v) {
        Ok(s) => s,
        Err(e) => panic!("grid scenario: {e}"),
    }
}

pub(crate) const ROWS_2: [f64; 2] = [-0.07, 0.07];
const ROWS_4: [f64; 4] = [-0.14, -0.07, 0.07, 0.14];
pub(crate) const ROWS_8: [f64; 8] = [-0.28, -0.21, -0.14, -0.07, 0.07, 0.14, 0.21, 0.28];

fn formulation(pruning: bool) -> ContactFormulation {
    ContactFormulation {
        region_pruning: pruning,
        ..ContactFormulation::default()
    }
}

fn solve(cm: &ContactModel, solver: &dyn Solver, gap: f64) -> Solution {
    let o = Options::default().threads(1).rel_gap(gap);
    let sol = match solver.solve(&cm.model, &o) {
        Ok(s) => s,
        Err(e) => panic!("solve: {e}"),
    };
    assert!(sol.has_point(), "no solution: {}", sol.status);
    let v = cm.model.check(&sol, 1e-5);
    assert!(
        v.is_empty(),
        "violations: {:?}",
        v.first().map(ToString::to_string)
    );
    sol
}

fn integers(cm: &ContactModel) -> usize {
    cm.model
        .vars()
        .filter(|&v| cm.model.var_data(v).is_some_and(|d| d.kind.is_integral()))
        .count()
}

/// The next plan's input: last stance, yaw and last swing of `sol` (as the planner does).
fn advance(input: &mut PlanInput, cm: &ContactModel, sol: &Solution) {
    let n = cm.legs;
    input.start = (cm.steps - n..cm.steps)
        .map(|i| cm.feet[i].map(|v| sol.value(v)))
        .collect();
    input.start_yaw = cm.yaw.last().map(|&v| sol.value(v)).unwrap_or(0.0);
    let phases: Vec<i64> = cm
        .phase
        .iter()
        .map(|e| e.eval(&sol.values).round() as i64)
        .collect();
    let last = phases.iter().copied().max().unwrap_or(0);
    input.last_swing = (0..cm.steps)
        .filter(|&i| phases[i] == last)
        .map(|i| i % n)
        .collect();
}

/// Solves every plan of `s` pruned and unpruned from the same start (the pruned chain's) and
/// asserts one optimum per plan; returns (pruned objective, pruned binaries, unpruned binaries)
/// per plan.
fn compare(s: &Scenario, solver: &dyn Solver) -> Vec<(f64, usize, usize)> {
    let planner = ContactPlanner::new(solver);
    let mut input = planner.first_input(s);
    let gap = s.contact().mip_gap;
    let mut out = Vec::new();
    for k in 0..s.horizon().plans {
        input.formulation = formulation(true);
        let pruned = ContactModel::build(&input).expect("pruned model");
        input.formulation = formulation(false);
        let full = ContactModel::build(&input).expect("unpruned model");
        let sp = solve(&pruned, solver, gap);
        let sf = solve(&full, solver, gap);
        eprintln!(
            "{} plan {k}: {:.3} s / {} nodes pruned, {:.3} s / {} nodes unpruned",
            s.name(),
            sp.stats.seconds,
            sp.stats.nodes,
            sf.stats.seconds,
            sf.stats.nodes
        );
        let rel = (sp.objective - sf.objective).abs() / sf.objective.abs().max(1.0);
        assert!(
            rel <= 1e-6,
            "{} plan {k}: pruned {} vs unpruned {} (rel {rel:e})",
            s.name(),
            sp.objective,
            sf.objective
        );
        // The unpruned optimum's regions are among the pruned step's regions.
        let reach = pruned.reachability.as_ref().expect("pruning on");
        for i in 0..full.steps {
            let r = full.region_of(i, &sf);
            assert!(
                reach.steps[i].regions.contains(&r),
                "{} plan {k} step {i}: region {r} used but pruned",
                s.name()
            );
        }
        out.push((sp.objective, integers(&pruned), integers(&full)));
        advance(&mut input, &pruned, &sp);
    }
    out
}

#[test]
fn pruning_keeps_the_optimum_on_stone_grids() {
    let oa = solvers::OuterApproximation::new();
    // (stones, movable steps, plans): kept small so the unpruned solves stay fast.
    let sizes = [(40usize, 8usize, 2usize), (80, 8, 1), (160, 4, 1)];
    for ((rows, seed), (count, steps, plans)) in
        [(&ROWS_2[..], 1u64), (&ROWS_4[..], 2), (&ROWS_8[..], 3)]
            .into_iter()
            .zip(sizes)
    {
        let s = stone_grid(rows, 20, seed, steps, plans);
        assert_eq!(s.regions().len(), count);
        let res = compare(&s, &oa);
        assert_eq!(res.len(), plans);
        for (k, (obj, pruned, full)) in res.iter().enumerate() {
            eprintln!(
                "grid {count} plan {k}: J1 = {obj:.6}, integers {pruned} pruned / {full} unpruned"
            );
            // Pruning removes most of the region binaries: the unpruned model has all of them.
            assert!(
                full - pruned >= steps * count / 2,
                "{count}: {pruned} vs {full}"
            );
        }
    }
}

#[test]
fn pruning_keeps_the_steps_plan0_optimum() {
    let s = steps_plan0();
    let oa = solvers::OuterApproximation::new();
    let res = compare(&s, &oa);
    assert!((res[0].0 - 2971.31).abs() < 0.01, "J1 = {}", res[0].0);
    // Regions per step (R1..R5 = 0..4), derived by hand from the reach: block 1 stays on R1;
    // block 2's front feet (x ≤ 0.0667 + 0.2 + yaw slack) reach R2, block 3's back feet too.
    let planner = ContactPlanner::new(&oa);
    let cm = planner.first_model(&s).expect("model");
    let reach = cm.reachability.expect("pruning is the default");
    let ids: Vec<Vec<usize>> = reach.steps.iter().map(|r| r.regions.clone()).collect();
    let expected: Vec<Vec<usize>> = vec![
        vec![0],
        vec![0],
        vec![0],
        vec![0],
        vec![0, 1],
        vec![0, 1],
        vec![0],
        vec![0],
        vec![0, 1],
        vec![0, 1],
        vec![0, 1],
        vec![0, 1],
    ];
    assert_eq!(ids, expected);
    assert_eq!(reach.binaries(), 12);
}

/// Plans pushed against the reach in eight directions (far goals, turning goal yaws) on the flat
/// scenario, solved without pruning: every step lies in its pruned box.
#[test]
fn reach_boxes_contain_plans_pushed_to_the_limit() {
    let mut s = scenario("flat");
    s.set_horizon(Horizon { steps: 8, plans: 1 })
        .expect("horizon");
    let oa = solvers::OuterApproximation::new();
    let planner = ContactPlanner::new(&oa);
    let base = planner.first_input(&s);
    let mut widest: f64 = 0.0;
    for d in 0..8 {
        let a = std::f64::consts::PI * d as f64 / 4.0;
        let (gx, gy) = (3.0 * a.cos(), 3.0 * a.sin());
        let goal_yaw = if d % 2 == 0 { 1.5 } else { -1.5 };
        let mut input = base.clone();
        input.goal = base
            .start
            .iter()
            .map(|p| [p[0] + gx, p[1] + gy, p[2]])
            .collect();
        input.goal_yaw = goal_yaw;
        input.formulation = formulation(true);
        let pruned = ContactModel::build(&input).expect("pruned");
        input.formulation = formulation(false);
        let full = ContactModel::build(&input).expect("unpruned");
        let sol = solve(&full, &oa, 1e-6);
        let reach = pruned.reachability.as_ref().expect("pruning on");
        for i in 0..full.steps {
            let p = full.feet[i].map(|v| sol.value(v));
            let b = &reach.steps[i];
            for (axis, iv) in [b.x, b.y, b.z].iter().enumerate() {
                assert!(
                    p[axis] >= iv.lo - 1e-6 && p[axis] <= iv.hi + 1e-6,
                    "direction {d}, step {i}, axis {axis}: {} outside [{}, {}]",
                    p[axis],
                    iv.lo,
                    iv.hi
                );
            }
            widest = widest.max(b.x.width()).max(b.y.width());
        }
        // The same optimum with pruning (a single region: no region binary at all).
        let sp = solve(&pruned, &oa, 1e-6);
        assert_eq!(integers(&full) - integers(&pruned), 8);
        let rel = (sp.objective - sol.objective).abs() / sol.objective.abs();
        assert!(
            rel <= 1e-5,
            "direction {d}: {} vs {}",
            sp.objective,
            sol.objective
        );
    }
    // Two blocks of reach: the boxes are wider than one reach box but bounded.
    assert!(widest > 0.2 && widest < 1.0, "widest box {widest}");
}

#[test]
fn a_step_reaching_no_region_is_an_error_naming_it() {
    let s = scenario("flat");
    let far = Region::new(
        "far",
        vec![
            [2.0, -0.1, 0.0],
            [2.2, -0.1, 0.0],
            [2.2, 0.1, 0.0],
            [2.0, 0.1, 0.0],
        ],
        None,
    )
    .expect("region");
    let near_but_high = Region::new(
        "tower",
        vec![
            [-0.2, -0.2, 0.5],
            [0.2, -0.2, 0.5],
            [0.2, 0.2, 0.5],
            [-0.2, 0.2, 0.5],
        ],
        None,
    )
    .expect("region");
    let regions = vec![far, near_but_high];
    let oa = solvers::OuterApproximation::new();
    let planner = ContactPlanner::new(&oa);
    let mut input = planner.first_input(&s);
    input.regions = &regions;
    match ContactModel::build(&input) {
        Err(PlannerError::Unreachable {
            step, leg, nearest, ..
        }) => {
            assert_eq!(step, 4);
            assert_eq!(leg, "FL");
            // The tower is under the foot but 0.5 m up: the nearest in xy.
            assert_eq!(nearest, "tower");
        }
        Err(e) => panic!("unexpected error {e}"),
        Ok(_) => panic!("an unreachable step was accepted"),
    }
    let msg = ContactModel::build(&input)
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(
        msg.contains("step 4 (leg FL)") && msg.contains("`tower`"),
        "{msg}"
    );
    // Without pruning the model builds (and would be infeasible).
    input.formulation = formulation(false);
    assert!(ContactModel::build(&input).is_ok());
}

/// The root relaxation's objective of `cm` (integrality relaxed, Clarabel through OA).
fn root_bound(cm: &ContactModel) -> f64 {
    let o = Options::default().threads(1).relax_integrality(true);
    let oa = solvers::OuterApproximation::new();
    match oa.solve(&cm.model, &o) {
        Ok(s) if s.has_point() => s.objective,
        Ok(s) => panic!("relaxation: {}", s.status),
        Err(e) => panic!("relaxation: {e}"),
    }
}

/// steps.json with one plan of 12 movable steps.
pub(crate) fn steps_plan0() -> Scenario {
    let mut steps = scenario("steps");
    steps
        .set_horizon(Horizon {
            steps: 12,
            plans: 1,
        })
        .expect("horizon");
    steps
}

/// One plan's default and `strong` models from `input`, solved and relaxed: asserts the same
/// optimum (each solution checked in its own model) and a root at least the default's; returns
/// (default solution, default root, strong root, added columns).
fn same_optimum(
    input: &mut PlanInput,
    strong: ContactFormulation,
    label: &str,
) -> (Solution, f64, f64, usize) {
    let oa = solvers::OuterApproximation::new();
    let gap = input.settings.mip_gap;
    input.formulation = ContactFormulation::default();
    let plain = ContactModel::build(input).expect("default model");
    input.formulation = strong;
    let model = ContactModel::build(input).expect("strong model");
    let added = model.model.num_vars() - plain.model.num_vars();
    let (sp, ss) = (solve(&plain, &oa, gap), solve(&model, &oa, gap));
    let (rp, rs) = (root_bound(&plain), root_bound(&model));
    eprintln!(
        "{label}: J1 {:.6} / {:.6}, root {rp:.4} / {rs:.4}, nodes {} / {}, +{added} columns",
        sp.objective, ss.objective, sp.stats.nodes, ss.stats.nodes
    );
    let rel = (sp.objective - ss.objective).abs() / sp.objective.abs().max(1.0);
    assert!(rel <= 1e-6, "{label}: {} vs {}", sp.objective, ss.objective);
    assert!(
        rs >= rp - 1e-6 * rp.abs().max(1.0),
        "{label}: root {rs} < {rp}"
    );
    input.formulation = ContactFormulation::default();
    (sp, rp, rs, added)
}

/// The region-transition formulation is exact (same optimum as the default on every plan of
/// two grids and steps.json plan 0) and its root relaxation is never weaker; on the grids it is
/// much stronger.
#[test]
fn region_transitions_keep_the_optimum() {
    let oa = solvers::OuterApproximation::new();
    let cases = [
        (stone_grid(&ROWS_2, 20, 1, 8, 2), true),
        (stone_grid(&ROWS_4, 20, 2, 8, 1), true),
        (steps_plan0(), false),
    ];
    let strong = ContactFormulation {
        region_transitions: true,
        ..ContactFormulation::default()
    };
    for (s, grid) in cases {
        let mut input = ContactPlanner::new(&oa).first_input(&s);
        for k in 0..s.horizon().plans {
            let label = format!("{} plan {k}", s.name());
            let (sp, rp, rs, added) = same_optimum(&mut input, strong, &label);
            if grid {
                // At least a fifth of the root gap closes on the grids (measured: 65-74 %).
                assert!(
                    rs - rp >= 0.2 * (sp.objective - rp),
                    "{label}: root {rp} -> {rs}, optimum {}",
                    sp.objective
                );
                assert!(added > 0, "{label}: no transition columns");
            }
            let plain = ContactModel::build(&input).expect("default model");
            advance(&mut input, &plain, &sp);
        }
    }
}

/// The transition rows imply the `height_link` rows: with the links off and the transitions on,
/// steps.json (steps with one region next to steps with two, heights apart) and a stone grid keep
/// the default optimum and a root at least the default's, including the steps where one side
/// has a single region.
#[test]
fn region_transitions_replace_the_height_links() {
    let oa = solvers::OuterApproximation::new();
    let strong = ContactFormulation {
        region_transitions: true,
        height_links: false,
        ..ContactFormulation::default()
    };
    for s in [steps_plan0(), stone_grid(&ROWS_2, 20, 4, 8, 1)] {
        let mut input = ContactPlanner::new(&oa).first_input(&s);
        input.formulation = strong;
        let dump = ContactModel::build(&input).expect("model").model.dump();
        assert!(
            !dump.contains("height_link["),
            "{}: links still declared",
            s.name()
        );
        same_optimum(&mut input, strong, s.name());
    }
}
