//! The runnable examples, run as tests: each example file is included as a module and its
//! `run()` called; the summary it returns is checked (objectives agree across backends, every
//! answer passes `Model::check`, customised plans obey their rules).

#[allow(dead_code)]
#[path = "../examples/dsl_tour.rs"]
mod dsl_tour;

#[allow(dead_code)]
#[path = "../examples/swap_backend.rs"]
mod swap_backend;

#[allow(dead_code)]
#[path = "../examples/custom_formulation.rs"]
mod custom_formulation;

use modeling::{ProblemClass, Status};

#[test]
fn dsl_tour_solves_and_checks_on_both_backends() {
    let s = dsl_tour::run().expect("dsl_tour runs");
    assert_eq!(s.class, ProblemClass::Misocp);
    assert!(s
        .model_dump
        .contains("switch (switch, implication): z = 1 => x <= 3  [derived M+=7]"));
    assert!(s.conic_dump.contains("switch <implication:bigM-upper> M=7"));
    assert_eq!(s.solves.len(), 2);
    for solve in &s.solves {
        assert_eq!(solve.status, Status::Optimal, "{}", solve.backend);
        assert!(
            solve.violations.is_empty(),
            "{}: {:?}",
            solve.backend,
            solve.violations
        );
        // z = 1, x = 3 (the implication binds), y = x on the first segment, w = x: −2.
        assert!(
            (solve.objective + 2.0).abs() < 1e-5,
            "{}: {}",
            solve.backend,
            solve.objective
        );
        let [x, z, y, w] = solve.point;
        assert!((x - 3.0).abs() < 1e-4 && (z - 1.0).abs() < 1e-6);
        assert!((y - 3.0).abs() < 1e-4 && (w - 3.0).abs() < 1e-4);
    }
}

#[test]
fn swap_backend_agrees_across_backends() {
    let s = swap_backend::run().expect("swap_backend runs");
    let rows = |model: &str| -> Vec<&swap_backend::Row> {
        s.rows.iter().filter(|r| r.model == model).collect()
    };
    let agree = |model: &str, backends: &[&str], rel: f64| {
        let solved: Vec<_> = rows(model)
            .into_iter()
            .filter(|r| backends.contains(&r.backend.as_str()))
            .collect();
        assert_eq!(solved.len(), backends.len(), "{model}: {solved:?}");
        for r in &solved {
            assert_eq!(r.status, "optimal", "{model} on {}", r.backend);
            assert_eq!(r.violations, Some(0), "{model} on {}", r.backend);
        }
        let reference = solved[0].objective;
        for r in &solved {
            assert!(
                (r.objective - reference).abs() <= rel * reference.abs().max(1.0),
                "{model}: {} gives {} against {reference}",
                r.backend,
                r.objective
            );
        }
    };
    agree(
        "facility",
        &[
            "highs",
            "good_lp",
            "branch-and-bound",
            "outer-approximation",
        ],
        1e-6,
    );
    agree(
        "contact",
        &[
            "branch-and-bound",
            "outer-approximation",
            "lp-branch-and-bound",
        ],
        2e-4,
    );
    // The portfolio's row is named after its winner.
    let reference = rows("contact")[0].objective;
    let raced: Vec<_> = rows("contact")
        .into_iter()
        .filter(|r| r.backend.starts_with("portfolio/"))
        .collect();
    assert_eq!(raced.len(), 1, "{:?}", rows("contact"));
    assert_eq!(raced[0].status, "optimal");
    assert_eq!(raced[0].violations, Some(0));
    assert!((raced[0].objective - reference).abs() <= 2e-4 * reference.abs().max(1.0));
    agree(
        "motion",
        &["clarabel", "branch-and-bound", "outer-approximation"],
        1e-5,
    );
    for model in ["contact", "motion"] {
        let highs = rows(model)
            .into_iter()
            .find(|r| r.backend == "highs")
            .expect("a highs row");
        assert_eq!(highs.status, "unsupported");
        let message = highs.error.as_deref().unwrap_or("");
        assert!(
            message.contains("OuterApproximation") || message.contains("Clarabel"),
            "{message}"
        );
    }
    assert!(rows("facility").iter().all(|r| r.class == "MILP"));
    assert!(rows("contact").iter().all(|r| r.class == "MIQP"));
    assert!(rows("motion").iter().all(|r| r.class == "SOCP"));
}

#[test]
fn custom_formulation_rules_are_obeyed_and_change_the_plan() {
    let s = custom_formulation::run().expect("custom_formulation runs");
    let get = |rule: &str| {
        s.variants
            .iter()
            .find(|v| v.rule == rule)
            .unwrap_or_else(|| panic!("variant {rule}"))
    };
    let (base, penalty, band, strip) = (
        get("none"),
        get("yaw-change penalty"),
        get("yaw band"),
        get("forbidden strip"),
    );
    // The unmodified plan breaks both hard rules, so they are not vacuous.
    assert!(base.max_yaw_offset > custom_formulation::YAW_BAND + 1e-3);
    assert!(base.feet_in_strip > 0);
    // Rule 1: yaw changes shrink.
    assert!(penalty.yaw_change_sq < base.yaw_change_sq - 1e-4);
    assert!(penalty.max_yaw_offset < base.max_yaw_offset);
    // Rule 2: every block's yaw stays in the band.
    assert!(
        band.max_yaw_offset <= custom_formulation::YAW_BAND + 1e-6,
        "{band:?}"
    );
    // Rule 3: no foothold in the strip.
    let (a, b) = custom_formulation::STRIP;
    assert_eq!(strip.feet_in_strip, 0, "{strip:?}");
    assert!(strip.foot_x.iter().all(|&x| x <= a + 1e-6 || x >= b - 1e-6));
    // Adding a rule never lowers the optimum (each only adds terms or constraints).
    for v in [penalty, band, strip] {
        assert!(
            v.objective >= base.objective - 1e-4 * base.objective.abs(),
            "{}",
            v.rule
        );
        assert_eq!(v.foot_x.len(), base.foot_x.len());
    }
}

#[allow(dead_code)]
#[path = "../examples/formulation_parts.rs"]
mod formulation_parts;

/// Replacing the `yaw` part by 8 chords keeps ‖(cos, sin)‖ ≤ 1 where the paper's grid exceeds
/// 1; inserting the slope-aware gait rule after `gait` removes every two-leg phase that lands a
/// foot on a tilted board, with the same optimum on both gait encodings.
#[test]
fn formulation_parts_replace_the_yaw_and_extend_the_gait() {
    let s = formulation_parts::run().expect("formulation_parts runs");
    assert_eq!(
        s.names,
        [
            "yaw",
            "reachability",
            "footholds",
            "trunk",
            "reach_shape",
            "regions",
            "terrain",
            "height_links",
            "region_transitions",
            "gait",
            "objective"
        ]
    );
    let [standard, chords] = &s.yaw;
    assert!(
        standard.max_cos_sin_norm > 1.0 + 1e-3,
        "{}",
        standard.max_cos_sin_norm
    );
    assert!(
        chords.max_cos_sin_norm <= 1.0 + 1e-6,
        "{}",
        chords.max_cos_sin_norm
    );
    assert!(
        (standard.objective - chords.objective).abs() <= 1e-3 * standard.objective,
        "{} vs {}",
        standard.objective,
        chords.objective
    );
    let tilted = planner::scenario::Scenario::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/tilted.json"
    ))
    .unwrap();
    let steep: Vec<&str> = tilted
        .regions()
        .iter()
        .filter(|r| r.normal()[2] < formulation_parts::STEEP_DEGREES.to_radians().cos())
        .map(|r| r.name())
        .collect();
    assert_eq!(steep, ["board_a", "board_b"]);
    // Two-leg phases that land a foot on a steep region.
    let steep_pairs = |v: &formulation_parts::Variant| {
        v.plan
            .phases
            .iter()
            .filter(|ph| ph.swing.len() > 1)
            .filter(|ph| {
                v.plan
                    .footsteps
                    .iter()
                    .any(|f| f.phase == ph.index && steep.contains(&f.region.as_str()))
            })
            .count()
    };
    assert_eq!(s.slope.len(), 4);
    for pair in s.slope.chunks(2) {
        let (plain, aware) = (&pair[0], &pair[1]);
        assert!(
            steep_pairs(plain) > 0,
            "{}: the rule would not bind",
            plain.parts
        );
        assert_eq!(steep_pairs(aware), 0, "{}", aware.parts);
        assert!(aware.objective >= plain.objective - 1e-6);
    }
    // The paper's terrain term (δ ∈ {0, γ_z}) replaces the code's (δ ∈ {0, 1}): the plan still
    // walks the platforms, and its terrain cost all but vanishes.
    let [code, paper] = &s.terrain;
    assert_eq!(
        (code.parts.as_str(), paper.parts.as_str()),
        ("code-s17", "paper-eq9")
    );
    assert!(code.plan.footsteps.iter().any(|f| f.position[2] > 0.02));
    assert!(paper.plan.footsteps.iter().any(|f| f.position[2] > 0.02));
    assert!(
        paper.objective < code.objective - 100.0,
        "{} vs {}",
        paper.objective,
        code.objective
    );
    // Both encodings give the same optimum, with and without the rule.
    for k in 0..2 {
        let (a, b) = (&s.slope[k], &s.slope[k + 2]);
        assert!(
            (a.objective - b.objective).abs() <= 1e-4 * a.objective.abs(),
            "{} {} vs {} {}",
            a.parts,
            a.objective,
            b.parts,
            b.objective
        );
    }
}

#[allow(dead_code)]
#[path = "../examples/replan_latency.rs"]
mod replan_latency;

/// The replanning benchmark's loop on three backends (branch-and-bound on Clarabel nodes and on
/// HiGHS nodes, outer approximation), warm-started, branch-and-bound cold, and branch-and-bound
/// declaring every model: the same goals and stances give the same optima (to the 1e-4 gap),
/// every latency is measured, the backend's solve is part of it; the kept-model loops keep the
/// model on the calls that do not move the stance (3 of every 4).
#[test]
fn replan_latency_loops_agree_across_backends() {
    let bnb = solvers::BranchAndBound::new();
    let bnb_highs =
        solvers::BranchAndBound::with_relaxation(Box::new(solvers::highs::HighsRelaxations::new()));
    let oa = solvers::OuterApproximation::new();
    let a = replan_latency::run(&bnb, 12, 4, (true, true)).expect("branch-and-bound loop");
    let b = replan_latency::run(&oa, 12, 4, (true, true)).expect("outer-approximation loop");
    let c = replan_latency::run(&bnb_highs, 12, 4, (true, true))
        .expect("branch-and-bound on HiGHS loop");
    let d = replan_latency::run(&bnb, 12, 4, (false, true)).expect("cold branch-and-bound loop");
    let e = replan_latency::run(&bnb, 12, 4, (true, false)).expect("declared branch-and-bound");
    assert_eq!(a.objective.len(), 12);
    for (k, ((((x, y), z), w), v)) in a
        .objective
        .iter()
        .zip(&b.objective)
        .zip(&c.objective)
        .zip(&d.objective)
        .zip(&e.objective)
        .enumerate()
    {
        for other in [y, z, w, v] {
            assert!(
                (x - other).abs() <= 2e-4 * x.abs().max(1.0),
                "replan {k}: {x} vs {other}"
            );
        }
    }
    assert_eq!((a.kept, b.kept, e.kept), (9, 9, 0));
    for l in [&a, &b, &c, &d, &e] {
        assert!(l
            .total
            .iter()
            .zip(&l.solve)
            .all(|(t, s)| *t >= *s && *s > 0.0));
    }
    assert!(replan_latency::quantile(&a.total, 0.5) <= replan_latency::quantile(&a.total, 0.99));
}

#[allow(dead_code)]
#[path = "../examples/paper_eq7.rs"]
mod paper_eq7;

/// The paper's eq. 7 trunk (the mean of the feet in support, bilinear in the gait, written with
/// exact products) replaces the `trunk` part: at every solution the trunk equals the mean of
/// the support feet re-evaluated outside the solver from the solution's phases and feet, on
/// both gait encodings (same optimum); the standard S7 trunk does not, and the optimum moves.
#[test]
fn paper_eq7_trunk_is_the_mean_of_the_support_feet() {
    // One block of 4 movable steps (the example itself and the README's table use 8).
    let s = paper_eq7::run_with_steps(4).expect("paper_eq7 runs");
    let labels: Vec<&str> = s.variants.iter().map(|v| v.label.as_str()).collect();
    assert_eq!(
        labels,
        [
            "flat/s7/patterns",
            "flat/eq7/patterns",
            "flat/s7/matrix",
            "flat/eq7/matrix",
            "steps/s7/patterns",
            "steps/eq7/patterns"
        ]
    );
    for v in &s.variants {
        assert_eq!(v.violations, 0, "{}", v.label);
        assert_eq!(v.trunk_vs_support.len(), 4, "{}", v.label);
        if v.eq7 {
            assert!(v.products > 0, "{}", v.label);
            for (j, (p, mean)) in v.trunk_vs_support.iter().enumerate() {
                for a in 0..2 {
                    assert!(
                        (p[a] - mean[a]).abs() <= 1e-6,
                        "{} step {j}: p {p:?} vs support mean {mean:?}",
                        v.label
                    );
                }
            }
        } else {
            // S7's block centroid is not the support mean: the eq. 7 rows bind.
            assert!(v.eq7_residual > 1e-2, "{}: {}", v.label, v.eq7_residual);
        }
    }
    let by = |label: &str| s.variants.iter().find(|v| v.label == label).unwrap();
    for (a, b) in [
        ("flat/s7/patterns", "flat/s7/matrix"),
        ("flat/eq7/patterns", "flat/eq7/matrix"),
    ] {
        let (a, b) = (by(a), by(b));
        assert!(
            (a.objective - b.objective).abs() <= 1e-5 * a.objective.abs(),
            "{} {} vs {} {}",
            a.label,
            a.objective,
            b.label,
            b.objective
        );
    }
    for (std7, eq7) in [
        ("flat/s7/patterns", "flat/eq7/patterns"),
        ("steps/s7/patterns", "steps/eq7/patterns"),
    ] {
        let (a, b) = (by(std7), by(eq7));
        assert!(
            (a.objective - b.objective).abs() > 1.0,
            "{} vs {}",
            a.objective,
            b.objective
        );
    }
    // The pruning analysis assumes S7's trunk: eq. 7 with pruning on is an error naming it.
    let scenario = paper_eq7::scenario("flat", 4).unwrap();
    let oa = solvers::OuterApproximation::new();
    let fm = planner::contact::ContactFormulation::default();
    let input = paper_eq7::planner_for(&oa, fm, None).first_input(&scenario);
    let e = paper_eq7::paper_eq7_parts(&fm)
        .unwrap()
        .build(&input)
        .unwrap_err();
    assert!(e.to_string().contains("region_pruning off"), "{e}");
}
