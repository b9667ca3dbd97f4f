//! Stage 1 on the scenario library: the outcomes of FORMULATION.md §10 and the acceptance tests
//! of the stage-1 issue. Full runs are solved with `OuterApproximation` (one of the two engines
//! of the `auto` default, and the fastest on these models when the test was written) once per
//! test binary and shared through `OnceLock`; the cross-checks against
//! `BranchAndBound`, both gait encodings and the plain formulation use small instances.

use modeling::{Options, Solver};
use planner::contact::{ContactFormulation, ContactPlan, ContactPlanner, Footstep, GaitEncoding};
use planner::scenario::{Horizon, Scenario};
use std::f64::consts::PI;
use std::sync::OnceLock;

/// A foot changes height in a step when |Δz| exceeds this (the model's threshold is 5 mm; every
/// platform step of the scenarios is ≥ 3 cm, so any value in between separates the two cases).
const HEIGHT_CHANGE: f64 = 5e-4;

fn scenario(name: &str) -> Scenario {
    let path = format!("{}/../scenarios/{name}.json", env!("CARGO_MANIFEST_DIR"));
    Scenario::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn with_horizon(mut s: Scenario, steps: usize, plans: usize) -> Scenario {
    s.set_horizon(Horizon { steps, plans })
        .expect("valid horizon");
    s
}

fn plan(s: &Scenario, solver: &dyn Solver) -> ContactPlan {
    ContactPlanner::new(solver)
        .with_options(Options::default())
        .plan(s)
        .unwrap_or_else(|e| panic!("{}: {e}", s.name()))
}

/// Options for the agreement tests: a gap far below the 1e-4 the objectives are compared at.
fn tight() -> Options {
    Options {
        rel_gap: 1e-7,
        abs_gap: 1e-7,
        ..Options::default()
    }
}

fn plan_with(s: &Scenario, solver: &dyn Solver, f: ContactFormulation) -> ContactPlan {
    ContactPlanner::new(solver)
        .with_options(tight())
        .with_formulation(f)
        .plan(s)
        .unwrap_or_else(|e| panic!("{} ({f:?}): {e}", s.name()))
}

/// A full scenario (its own horizon) solved once with outer approximation.
fn solved(name: &'static str) -> &'static (Scenario, ContactPlan) {
    static FLAT: OnceLock<(Scenario, ContactPlan)> = OnceLock::new();
    static STEPS: OnceLock<(Scenario, ContactPlan)> = OnceLock::new();
    static BLOCKS: OnceLock<(Scenario, ContactPlan)> = OnceLock::new();
    static TILTED: OnceLock<(Scenario, ContactPlan)> = OnceLock::new();
    let cell = match name {
        "flat" => &FLAT,
        "steps" => &STEPS,
        "blocks" => &BLOCKS,
        "tilted" => &TILTED,
        _ => unreachable!("no such scenario {name}"),
    };
    cell.get_or_init(|| {
        let s = scenario(name);
        let oa = solvers::OuterApproximation::new();
        let p = plan(&s, &oa);
        for sv in &p.solves {
            eprintln!(
                "{name} plan {}: {} objective {:.6} bound {:.6} in {:.3} s, {} nodes",
                sv.plan, sv.status, sv.objective, sv.best_bound, sv.seconds, sv.nodes
            );
        }
        eprintln!("{name} gait: {}", p.gait_string());
        (s, p)
    })
}

/// Checks shared by every scenario: footholds inside their region and on its plane, |Δz| ≤ dz,
/// swing groups allowed by the robot.
fn assert_feasible_geometry(s: &Scenario, p: &ContactPlan) {
    let robot = s.robot();
    for f in &p.footsteps {
        let r = s
            .regions()
            .iter()
            .find(|r| r.name() == f.region)
            .expect("region exists");
        for h in r.halfspaces() {
            assert!(
                h.violation(f.position[0], f.position[1]) <= 1e-5,
                "step {} outside {}",
                f.index,
                f.region
            );
        }
        assert!(
            r.plane_distance(f.position).abs() <= 1e-5,
            "step {} off the plane of {}",
            f.index,
            f.region
        );
        if let Some(prev) = p.previous_of(f.index) {
            assert!(
                (f.position[2] - prev.position[2]).abs() <= robot.max_step_height_change + 1e-6
            );
        }
    }
    for ph in &p.phases {
        let idx: Vec<usize> = ph
            .swing
            .iter()
            .map(|n| robot.leg_index(n).expect("leg"))
            .collect();
        assert!(
            idx.len() == 1 || robot.can_swing_together(&idx),
            "phase {} swings {:?}",
            ph.index,
            ph.swing
        );
    }
}

/// The footsteps landing in `phase`.
fn landing(p: &ContactPlan, phase: usize) -> Vec<&Footstep> {
    p.footsteps.iter().filter(|f| f.phase == phase).collect()
}

fn height_change(p: &ContactPlan, f: &Footstep) -> f64 {
    let prev = p.previous_of(f.index).expect("a planned step");
    f.position[2] - prev.position[2]
}

/// The largest halfspace violation of `p` in region `r` (0 inside).
fn violation(r: &planner::scenario::Region, p: [f64; 3]) -> f64 {
    r.halfspaces()
        .iter()
        .map(|h| h.violation(p[0], p[1]))
        .fold(0.0, f64::max)
}

fn block_centroid(p: &ContactPlan, b: usize) -> [f64; 2] {
    let blk = p.block(b);
    let n = blk.len() as f64;
    [
        blk.iter().map(|f| f.position[0]).sum::<f64>() / n,
        blk.iter().map(|f| f.position[1]).sum::<f64>() / n,
    ]
}

// ---------------------------------------------------------------------------------------------
// Flat ground (§9.1, §10 stage 1 flat)

#[test]
fn flat_nf12_is_a_trot() {
    let s = with_horizon(scenario("flat"), 12, 1);
    let bnb = solvers::BranchAndBound::new();
    let p = plan(&s, &bnb);
    assert_feasible_geometry(&s, &p);
    assert_eq!(p.phase_sum(), 42, "gait {}", p.gait_string());
    assert_eq!(p.phases.len(), 6);
    for (k, ph) in p.phases.iter().enumerate() {
        let want: &[&str] = if k % 2 == 0 {
            &["FL", "BR"]
        } else {
            &["FR", "BL"]
        };
        assert_eq!(ph.swing, want, "phase {}", k + 1);
    }
    for f in &p.footsteps {
        assert!(f.position[2].abs() < 1e-6);
        assert!(f.yaw.abs() < 1e-3);
    }
    // Block centroids move forward, by at most l_bnd + d_lim each.
    for b in 1..p.num_blocks() {
        let cx = |b: usize| p.block(b).iter().map(|f| f.position[0]).sum::<f64>() / 4.0;
        let d = cx(b) - cx(b - 1);
        assert!(d > 0.0 && d <= 0.11 + 1e-6, "block {b} advances {d}");
    }
}

/// flat.json as shipped (N_f = 16): the trot of §10 (a)–(d).
#[test]
fn flat_nf16_is_a_symmetric_trot_on_the_nominal_rectangle() {
    let (s, p) = solved("flat");
    assert_eq!(
        s.horizon(),
        Horizon {
            steps: 16,
            plans: 1
        }
    );
    assert_feasible_geometry(s, p);
    assert_eq!(p.solves[0].status, "optimal");
    // (a) trot, Σ t = 72.
    assert_eq!(p.phases.len(), 8, "gait {}", p.gait_string());
    for (k, ph) in p.phases.iter().enumerate() {
        let want: &[&str] = if k % 2 == 0 {
            &["FL", "BR"]
        } else {
            &["FR", "BL"]
        };
        assert_eq!(ph.swing, want, "phase {}: gait {}", k + 1, p.gait_string());
    }
    assert_eq!(p.phase_sum(), 72, "gait {}", p.gait_string());
    // (b) z ≡ 0, yaw ≈ 0, y symmetric about 0 in every block.
    for f in &p.footsteps {
        assert!(
            f.position[2].abs() < 1e-9,
            "step {} at z = {}",
            f.index,
            f.position[2]
        );
        assert!(f.yaw.abs() < 1e-3, "step {} with yaw {}", f.index, f.yaw);
    }
    let robot = s.robot();
    let (fl, fr, bl, br) = (
        robot.leg_index("FL").unwrap(),
        robot.leg_index("FR").unwrap(),
        robot.leg_index("BL").unwrap(),
        robot.leg_index("BR").unwrap(),
    );
    let mut worst_sym = 0.0f64;
    let mut worst_nominal = 0.0f64;
    for b in 0..p.num_blocks() {
        let blk = p.block(b);
        let y = |l: usize| blk[l].position[1];
        let [cx, cy] = block_centroid(p, b);
        for (asym, what) in [
            (cy, "centroid y"),
            (y(fl) + y(fr), "y_FL + y_FR"),
            (y(bl) + y(br), "y_BL + y_BR"),
        ] {
            worst_sym = worst_sym.max(asym.abs());
            assert!(asym.abs() <= 1e-4, "block {b}: {what} = {asym:.3e}");
        }
        // (d) every stance within 1 cm of the nominal rectangle about its centroid, with its yaw.
        let nominal = robot.nominal_stance([cx, cy], blk[0].yaw);
        for (l, f) in blk.iter().enumerate() {
            let d = ((f.position[0] - nominal[l][0]).powi(2)
                + (f.position[1] - nominal[l][1]).powi(2))
            .sqrt();
            worst_nominal = worst_nominal.max(d);
            assert!(
                d <= 0.01 + 1e-6,
                "block {b} leg {}: {d:.4} m from nominal",
                f.leg
            );
        }
    }
    // (c) block centroids increase monotonically in x, each by ≤ l_bnd + d_lim.
    for b in 1..p.num_blocks() {
        let d = block_centroid(p, b)[0] - block_centroid(p, b - 1)[0];
        assert!(d > 0.0 && d <= 0.11 + 1e-6, "block {b} advances {d}");
    }
    eprintln!(
        "flat N_f=16: objective {:.4}, worst y asymmetry {worst_sym:.2e}, worst distance from nominal {worst_nominal:.2e} m, final centroid x {:.4}",
        p.solves[0].objective,
        block_centroid(p, p.num_blocks() - 1)[0]
    );
}

// ---------------------------------------------------------------------------------------------
// Rough terrain (§9.2, §10 stage 1 rough)

#[test]
fn steps_first_plan_changes_gait_at_height_changes() {
    let s = with_horizon(scenario("steps"), 12, 1);
    let bnb = solvers::BranchAndBound::new();
    let p = plan(&s, &bnb);
    assert_feasible_geometry(&s, &p);
    let changes = |name: &str, phase: usize| {
        p.footsteps
            .iter()
            .filter(|f| f.phase == phase && f.leg == name)
            .any(|f| {
                let prev = p.previous_of(f.index).expect("movable");
                (f.position[2] - prev.position[2]).abs() > 5e-4
            })
    };
    for ph in &p.phases {
        let n_changing = ph.swing.iter().filter(|l| changes(l, ph.index)).count();
        assert!(
            n_changing <= 1,
            "phase {} swings {} height-changing legs",
            ph.index,
            n_changing
        );
    }
}

/// LP/NLP-based branch-and-bound (HiGHS LPs over outer-approximation cuts) reaches outer
/// approximation's optimum on the first steps.json plan, with footholds that pass the geometry
/// checks.
#[test]
fn lp_nlp_branch_and_bound_agrees_on_the_first_steps_plan() {
    let s = with_horizon(scenario("steps"), 12, 1);
    let oa = solvers::OuterApproximation::new();
    let lp = solvers::BranchAndBound::lp_nlp();
    let want = plan_with(&s, &oa, ContactFormulation::default());
    let got = plan_with(&s, &lp, ContactFormulation::default());
    assert_feasible_geometry(&s, &got);
    let (a, b) = (got.solves[0].objective, want.solves[0].objective);
    assert_eq!(got.solves[0].status, "optimal");
    assert_eq!(got.solves[0].backend, "lp-branch-and-bound");
    assert!(
        (a - b).abs() <= 1e-4 * b.abs().max(1.0),
        "lp-branch-and-bound {a} vs outer approximation {b}"
    );
}

/// steps.json as shipped (4 plans of 12): §10 rough (a)–(d).
#[test]
fn steps_full_footholds_and_gait_follow_the_terrain() {
    let (s, p) = solved("steps");
    assert_eq!(
        s.horizon(),
        Horizon {
            steps: 12,
            plans: 4
        }
    );
    assert_eq!(p.footsteps.len(), 4 + 4 * 12);
    assert!(
        p.solves.iter().all(|sv| sv.status == "optimal"),
        "{:?}",
        p.solves
    );
    let robot = s.robot();
    // (c) every foothold inside its assigned region and on its plane; (d) |Δz| ≤ 0.05.
    for f in &p.footsteps {
        let r = s
            .regions()
            .iter()
            .find(|r| r.name() == f.region)
            .unwrap_or_else(|| panic!("step {}: unknown region {}", f.index, f.region));
        for h in r.halfspaces() {
            let v = h.violation(f.position[0], f.position[1]);
            assert!(
                v <= 1e-5,
                "step {} ({:?}) outside {} by {v:.2e}",
                f.index,
                f.position,
                f.region
            );
        }
        let d = r.plane_distance(f.position);
        assert!(
            d.abs() <= 1e-5,
            "step {} is {d:.2e} m off the plane of {}",
            f.index,
            f.region
        );
        if f.phase > 0 {
            let dz = height_change(p, f);
            assert!(
                dz.abs() <= robot.max_step_height_change + 1e-6,
                "step {}: |Δz| = {dz:.4}",
                f.index
            );
        }
    }
    assert_feasible_geometry(s, p);
    // The terrain is actually crossed: some steps go up and some go down.
    let dzs: Vec<f64> = p
        .footsteps
        .iter()
        .filter(|f| f.phase > 0)
        .map(|f| height_change(p, f))
        .collect();
    assert!(
        dzs.iter().any(|&d| d > 0.02) && dzs.iter().any(|&d| d < -0.02),
        "Δz {dzs:?}"
    );
    // Gait rules: (a) no phase swings two height-changing legs; (b) single-leg phases appear, and
    // every phase in which no swinging leg changes height is a diagonal pair.
    let mut described = Vec::new();
    let mut single = 0;
    for ph in &p.phases {
        let steps = landing(p, ph.index);
        assert_eq!(steps.len(), ph.swing.len(), "phase {}", ph.index);
        let changing: Vec<&str> = steps
            .iter()
            .filter(|f| height_change(p, f).abs() > HEIGHT_CHANGE)
            .map(|f| f.leg.as_str())
            .collect();
        described.push(format!(
            "{}:{{{}}}{}",
            ph.index,
            ph.swing.join(","),
            if changing.is_empty() {
                String::new()
            } else {
                format!("Δz[{}]", changing.join(","))
            }
        ));
        assert!(
            changing.len() <= 1,
            "phase {} swings {:?}, of which {:?} change height",
            ph.index,
            ph.swing,
            changing
        );
        if ph.swing.len() == 1 {
            single += 1;
        }
        if changing.is_empty() {
            let idx: Vec<usize> = ph
                .swing
                .iter()
                .map(|l| robot.leg_index(l).unwrap())
                .collect();
            assert!(
                idx.len() == 2 && robot.can_swing_together(&idx),
                "phase {} swings {:?} and nothing changes height, but it is not a trot pair; gait {}",
                ph.index,
                ph.swing,
                described.join(" ")
            );
        }
    }
    eprintln!("steps gait with height changes: {}", described.join(" "));
    assert!(single >= 1, "no single-leg phase: gait {}", p.gait_string());
}

// ---------------------------------------------------------------------------------------------
// Reference scenes (§9.3)

#[test]
fn blocks_every_foot_on_a_box_or_a_stone_and_final_yaw_is_pi_over_8() {
    let (s, p) = solved("blocks");
    assert!(
        p.solves.iter().all(|sv| sv.status == "optimal"),
        "{:?}",
        p.solves
    );
    assert_feasible_geometry(s, p);
    let mut worst = 0.0f64;
    for f in &p.footsteps {
        assert!(
            f.region.starts_with("box_") || f.region.starts_with("stone_"),
            "step {} on region {}",
            f.index,
            f.region
        );
        let r = &s.regions()[s.region_index(&f.region).expect("a scenario region")];
        // Inside within the solver's feasibility tolerance (`Region::contains_xy` allows only 1e-9).
        let v = violation(r, f.position);
        worst = worst.max(v);
        assert!(
            v <= 1e-6,
            "step {} outside {} by {v:.2e}",
            f.index,
            f.region
        );
        assert!(
            (f.position[2] - 0.5).abs() < 1e-6,
            "step {} at z = {}",
            f.index,
            f.position[2]
        );
    }
    let stones = p
        .footsteps
        .iter()
        .filter(|f| f.region.starts_with("stone_"))
        .count();
    let last = p.footsteps.last().expect("footsteps");
    eprintln!(
        "blocks: final yaw {:.5} (π/8 = {:.5}), {stones} footholds on stones, worst region violation {worst:.1e} m, regions {:?}",
        last.yaw,
        PI / 8.0,
        p.footsteps
            .iter()
            .map(|f| f.region.as_str())
            .collect::<Vec<_>>()
    );
    assert!(
        (last.yaw - PI / 8.0).abs() <= 0.05,
        "final yaw {}",
        last.yaw
    );
    for f in p.block(p.num_blocks() - 1) {
        assert!(
            (f.yaw - PI / 8.0).abs() <= 0.05,
            "final block leg {}: yaw {}",
            f.leg,
            f.yaw
        );
    }
}

#[test]
fn tilted_footholds_lie_on_each_tilted_board() {
    let (s, p) = solved("tilted");
    assert!(
        p.solves.iter().all(|sv| sv.status == "optimal"),
        "{:?}",
        p.solves
    );
    assert_feasible_geometry(s, p);
    let tilted: Vec<usize> = (0..s.regions().len())
        .filter(|&r| s.regions()[r].normal()[2] < 1.0 - 1e-9)
        .collect();
    assert_eq!(tilted.len(), 2, "tilted.json has two boards");
    for &ri in &tilted {
        let r = &s.regions()[ri];
        let n = r.normal();
        let o = r.origin();
        let on: Vec<&Footstep> = p
            .footsteps
            .iter()
            .filter(|f| f.phase > 0 && f.region == r.name())
            .collect();
        eprintln!(
            "tilted: {} (n = {n:?}) holds planned steps {:?}",
            r.name(),
            on.iter().map(|f| f.index).collect::<Vec<_>>()
        );
        assert!(
            !on.is_empty(),
            "no planned foothold on tilted region {}",
            r.name()
        );
        for f in on {
            let d: f64 = (0..3).map(|a| n[a] * (f.position[a] - o[a])).sum();
            assert!(
                d.abs() < 1e-5,
                "step {}: n·p − n·o = {d:.2e} on {}",
                f.index,
                r.name()
            );
            let v = violation(r, f.position);
            assert!(
                v <= 1e-6,
                "step {} outside {} by {v:.2e}",
                f.index,
                r.name()
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Agreement between backends, gait encodings and formulations

fn assert_same_objective(what: &str, a: f64, b: f64) {
    let rel = (a - b).abs() / a.abs().max(b.abs()).max(1.0);
    assert!(rel <= 1e-4, "{what}: {a} vs {b} (rel {rel:.2e})");
}

/// BranchAndBound and OuterApproximation, each with both gait encodings: one optimum.
fn assert_backends_and_encodings_agree(s: &Scenario) -> f64 {
    let bnb = solvers::BranchAndBound::new();
    let oa = solvers::OuterApproximation::new();
    let mut objs = Vec::new();
    for gait in [GaitEncoding::Patterns, GaitEncoding::Matrix] {
        let f = ContactFormulation {
            gait,
            ..ContactFormulation::default()
        };
        for (name, solver) in [
            ("branch-and-bound", &bnb as &dyn Solver),
            ("outer-approximation", &oa),
        ] {
            let p = plan_with(s, solver, f);
            assert_eq!(p.solves.len(), 1);
            assert_eq!(p.solves[0].status, "optimal", "{name} {gait:?}");
            assert_feasible_geometry(s, &p);
            eprintln!(
                "{} N_f={}: {name} {gait:?}: objective {:.6} in {:.3} s, {} nodes; gait {}",
                s.name(),
                s.horizon().steps,
                p.solves[0].objective,
                p.solves[0].seconds,
                p.solves[0].nodes,
                p.gait_string()
            );
            objs.push((format!("{name} {gait:?}"), p.solves[0].objective));
        }
    }
    for (what, o) in &objs[1..] {
        assert_same_objective(&format!("{} vs {what}", objs[0].0), objs[0].1, *o);
    }
    objs[0].1
}

#[test]
fn flat_nf8_backends_and_gait_encodings_agree() {
    let s = with_horizon(scenario("flat"), 8, 1);
    assert_backends_and_encodings_agree(&s);
}

#[test]
fn steps_first_plan_backends_and_gait_encodings_agree() {
    let s = with_horizon(scenario("steps"), 12, 1);
    let obj = assert_backends_and_encodings_agree(&s);
    // The first plan of the full run starts from the same stance: same optimum.
    let (_, full) = solved("steps");
    assert_same_objective(
        "first plan vs the full run's plan 0",
        obj,
        full.solves[0].objective,
    );
}

#[test]
fn flat_nf8_plain_formulation_has_the_same_optimum() {
    let s = with_horizon(scenario("flat"), 8, 1);
    let bnb = solvers::BranchAndBound::new();
    let oa = solvers::OuterApproximation::new();
    for (name, solver) in [
        ("branch-and-bound", &bnb as &dyn Solver),
        ("outer-approximation", &oa),
    ] {
        let strong = plan_with(&s, solver, ContactFormulation::default());
        let plain = plan_with(&s, solver, ContactFormulation::plain());
        eprintln!(
            "flat N_f=8 {name}: default {:.6} ({} nodes), plain {:.6} ({} nodes)",
            strong.solves[0].objective,
            strong.solves[0].nodes,
            plain.solves[0].objective,
            plain.solves[0].nodes
        );
        assert_eq!(plain.solves[0].status, "optimal");
        assert_same_objective(name, strong.solves[0].objective, plain.solves[0].objective);
        assert_eq!(plain.gait_string(), strong.gait_string());
    }
}

/// The optional "no empty phases" rows (matrix encoding) remove only dominated gaits: the first
/// steps plan keeps its optimum on both backends.
#[test]
fn no_empty_phases_keeps_the_optimum() {
    let s = with_horizon(scenario("steps"), 12, 1);
    let (_, full) = solved("steps");
    let f = ContactFormulation {
        gait: GaitEncoding::Matrix,
        no_empty_phases: true,
        ..ContactFormulation::default()
    };
    let oa = solvers::OuterApproximation::new();
    let p = plan_with(&s, &oa, f);
    assert_same_objective(
        "no empty phases vs default",
        p.solves[0].objective,
        full.solves[0].objective,
    );
    // Phases are used without holes.
    let mut used: Vec<usize> = p
        .footsteps
        .iter()
        .filter(|f| f.phase > 0)
        .map(|f| f.phase)
        .collect();
    used.sort_unstable();
    used.dedup();
    assert_eq!(used, (1..=used.len()).collect::<Vec<_>>());
}
