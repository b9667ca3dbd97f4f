//! The stage-2 models as named parts (planner::motion::parts): the robust list, a user part that
//! adds a per-sample acceleration limit through the context's accessors (planned through the
//! Pipeline, checked by `Plan::validate`), errors that name a missing part, and the ZMP
//! baselines' lists with one part replaced (the support margin, re-checked on the trajectory).

use modeling::Solver;
use planner::contact::ContactPlanner;
use planner::motion::parts::ZmpSupportPart;
use planner::motion::{MotionContext, MotionPart, MotionParts, SupportPolygonZmpPlanner};
use planner::scenario::{Horizon, Scenario};
use planner::schedule::Schedule;
use planner::{Pipeline, PlannerError};

fn flat() -> Scenario {
    let mut s = Scenario::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../scenarios/flat.json"
    ))
    .unwrap();
    s.set_horizon(Horizon { steps: 8, plans: 1 }).unwrap();
    s
}

/// `|r̈_k,a| ≤ limit` on every axis of every sample (an actuator limit).
struct AccelerationLimit {
    limit: f64,
}

impl MotionPart for AccelerationLimit {
    fn name(&self) -> &str {
        "acceleration_limit"
    }
    fn sample_rows(&self, cx: &mut MotionContext, k: usize) -> Result<(), PlannerError> {
        let (_, _, rdd) = cx.com(k)?;
        for (a, v) in rdd.into_iter().enumerate() {
            cx.model.add_constraint(
                format!("acc_limit[{k},{a}]"),
                modeling::LinExpr::from(v).in_range(-self.limit, self.limit),
            )?;
        }
        Ok(())
    }
}

fn max_acc(p: &planner::Plan) -> f64 {
    p.motion
        .samples
        .iter()
        .flat_map(|s| s.com_acceleration)
        .fold(0.0, |m: f64, a| m.max(a.abs()))
}

#[test]
fn a_user_part_limits_the_acceleration() {
    assert_eq!(
        MotionParts::robust().names(),
        [
            "com",
            "boundary",
            "ellipsoid",
            "momentum",
            "margin",
            "momentum_bound",
            "acceleration"
        ]
    );
    let s = flat();
    let (oa, clarabel) = (solvers::OuterApproximation::new(), solvers::Clarabel::new());
    let base = Pipeline::new(&oa, &clarabel).run(&s).unwrap();
    assert!(base.validate(&s).is_empty());
    let peak = max_acc(&base);
    let limit = 0.6 * peak;
    let mut pipeline = Pipeline::new(&oa, &clarabel);
    pipeline.motion_parts = Some(
        MotionParts::robust()
            .insert_after("acceleration", AccelerationLimit { limit })
            .unwrap(),
    );
    let limited = pipeline.run(&s).unwrap();
    let v = limited.validate(&s);
    assert!(v.is_empty(), "{v:#?}");
    assert!(
        max_acc(&limited) <= limit + 1e-6,
        "{} > {limit}",
        max_acc(&limited)
    );
    assert!(limited.motion.objective >= base.motion.objective - 1e-6);
    eprintln!(
        "peak |r̈| {peak:.4} -> {:.4} (limit {limit:.4}); objective {:.6} -> {:.6}",
        max_acc(&limited),
        base.motion.objective,
        limited.motion.objective
    );
}

#[test]
fn a_missing_part_is_an_error_that_names_it() {
    let s = flat();
    let (oa, clarabel) = (solvers::OuterApproximation::new(), solvers::Clarabel::new());
    let mut pipeline = Pipeline::new(&oa, &clarabel);
    pipeline.motion_parts = Some(MotionParts::robust().remove("momentum").unwrap());
    let e = pipeline.run(&s).unwrap_err().to_string();
    assert!(
        e.contains("part `margin` needs k_O of sample 0, which the `momentum` part declares"),
        "{e}"
    );
    let e = MotionParts::robust()
        .remove("moment")
        .unwrap_err()
        .to_string();
    assert!(e.contains("no part named `moment`"), "{e}");
}

/// §4.3's momentum bound as FORMULATION.md writes it: 8 cones of dimension 4 per sample,
/// `ω_σ·(k_O − m r̄ × ṙ) + ‖m A_c (ω_σ × ṙ)‖ ≤ s_k`, with the variables `s[k]` declared where the
/// standard part declares them (so both models have the same columns).
struct FourDimensionalMomentumBound;

impl MotionPart for FourDimensionalMomentumBound {
    fn name(&self) -> &str {
        "momentum_bound"
    }
    fn sample_vars(&self, cx: &mut MotionContext, k: usize) -> Result<(), PlannerError> {
        cx.model.continuous(format!("s[{k}]"), 0.0, f64::INFINITY)?;
        Ok(())
    }
    fn sample_rows(&self, cx: &mut MotionContext, k: usize) -> Result<(), PlannerError> {
        use modeling::{sum, LinExpr};
        let (mass, ac, w) = (
            cx.scenario.robot().mass,
            cx.scenario.motion().com_ellipsoid,
            cx.scenario.motion().momentum_norm_weights,
        );
        let (_, rd, _) = cx.com(k)?;
        let (ko, _) = cx.momentum(k)?;
        let s = cx
            .model
            .var_by_name(&format!("s[{k}]"))
            .expect("declared in sample_vars");
        let rb = cx.schedule.samples[k].r_bar;
        for (q, sx) in [1.0, -1.0].into_iter().enumerate() {
            for (p, sy) in [1.0, -1.0].into_iter().enumerate() {
                for (o, sz) in [1.0, -1.0].into_iter().enumerate() {
                    let om = nalgebra::Vector3::new(w[0] * sx, w[1] * sy, w[2] * sz);
                    let c = om.cross(&rb);
                    let lin = s - sum((0..3).map(|a| om[a] * ko[a]))
                        + mass * sum((0..3).map(|a| c[a] * rd[a]));
                    let cross: [LinExpr; 3] = [
                        om[1] * rd[2] - om[2] * rd[1],
                        om[2] * rd[0] - om[0] * rd[2],
                        om[0] * rd[1] - om[1] * rd[0],
                    ];
                    let entries = (0..3).map(|a| (mass * ac[a]) * cross[a].clone()).collect();
                    cx.model
                        .add_soc(format!("kG4[{k},{}]", 4 * q + 2 * p + o), lin, entries)?;
                }
            }
        }
        Ok(())
    }
    fn finish(&self, cx: &mut MotionContext) -> Result<(), PlannerError> {
        let weight = cx.scenario.motion().momentum_weight;
        let s: Vec<_> = (0..cx.samples())
            .map(|k| cx.model.var_by_name(&format!("s[{k}]")).expect("declared"))
            .collect();
        cx.add_objective((weight * modeling::sum(s)).into());
        Ok(())
    }
}

/// The standard `momentum_bound` part writes each cone with the 2 × 3 factor of its rank-2 map
/// (dimension 3); FORMULATION.md writes dimension 4. Same columns, same optimum, and each
/// model's optimum is feasible in the other model.
#[test]
fn the_three_dimensional_momentum_cones_are_the_four_dimensional_ones() {
    let s = flat();
    let bnb = solvers::BranchAndBound::new();
    let clarabel = solvers::Clarabel::new();
    let contact = ContactPlanner::new(&bnb).plan(&s).unwrap();
    let schedule = Schedule::new(&contact, &s).unwrap();
    let planner = planner::motion::MotionPlanner::new(&clarabel);
    let three = planner.model(&schedule, &s).unwrap();
    let four = planner::motion::MotionPlanner::new(&clarabel)
        .with_parts(
            MotionParts::robust()
                .replace("momentum_bound", FourDimensionalMomentumBound)
                .unwrap(),
        )
        .model(&schedule, &s)
        .unwrap();
    let names = |m: &modeling::Model| {
        m.vars()
            .map(|v| m.var_name(v).to_string())
            .collect::<Vec<_>>()
    };
    assert_eq!(
        names(&three),
        names(&four),
        "the same columns in the same order"
    );
    let n = schedule.samples.len();
    let (c3, c4) = (
        modeling::ConicForm::from_model(&three).unwrap(),
        modeling::ConicForm::from_model(&four).unwrap(),
    );
    assert_eq!(
        c4.a.nrows - c3.a.nrows,
        8 * n,
        "one cone row fewer per cone"
    );
    let options = modeling::Options::default();
    let (x3, x4) = (
        clarabel.solve(&three, &options).unwrap(),
        clarabel.solve(&four, &options).unwrap(),
    );
    let gap = (x3.objective - x4.objective).abs();
    assert!(
        gap <= 1e-6 * (1.0 + x4.objective.abs()),
        "{} vs {}",
        x3.objective,
        x4.objective
    );
    for (name, model, x) in [("four", &four, &x3), ("three", &three, &x4)] {
        let v = model.check_point(&x.values, 1e-6);
        assert!(
            v.is_empty(),
            "the other optimum in the {name}-dimensional model: {v:?}"
        );
    }
    eprintln!(
        "objectives {:.10} / {:.10}, rows {} / {}",
        x3.objective, x4.objective, c3.a.nrows, c4.a.nrows
    );
}

/// Inward distance of `z` from the boundary of the convex polygon `feet` (≥ 3 feet, in any
/// order) and the polygon's depth (the smallest distance from the feet's mean to an edge).
fn inside_distance(feet: &[[f64; 2]], z: [f64; 2]) -> (f64, f64) {
    let n = feet.len() as f64;
    let c = feet
        .iter()
        .fold([0.0, 0.0], |a, f| [a[0] + f[0] / n, a[1] + f[1] / n]);
    let mut ccw = feet.to_vec();
    ccw.sort_by(|a, b| {
        let ta = (a[1] - c[1]).atan2(a[0] - c[0]);
        let tb = (b[1] - c[1]).atan2(b[0] - c[0]);
        ta.total_cmp(&tb)
    });
    let (mut dist, mut depth) = (f64::INFINITY, f64::INFINITY);
    for i in 0..ccw.len() {
        let (a, b) = (ccw[i], ccw[(i + 1) % ccw.len()]);
        let d = [b[0] - a[0], b[1] - a[1]];
        let len = d[0].hypot(d[1]);
        let inward = |p: [f64; 2]| (-d[1] * (p[0] - a[0]) + d[0] * (p[1] - a[1])) / len;
        dist = dist.min(inward(z));
        depth = depth.min(inward(c));
    }
    (dist, depth)
}

/// The smallest `distance − required` over the samples with three or more feet, where the ZMP
/// `z = r_xy − (h_c / g₀) r̈_xy` is re-evaluated from the plan and `required = min(margin,
/// depth / 2)`.
fn support_slack(
    s: &Scenario,
    sch: &Schedule,
    plan: &planner::motion::MotionPlan,
    margin: f64,
) -> f64 {
    let g0 = s.motion().gravity;
    let mut worst = f64::INFINITY;
    for (ms, ss) in plan.samples.iter().zip(&sch.samples) {
        if ss.contacts.len() < 3 {
            continue;
        }
        let stance_z =
            ss.contacts.iter().map(|c| c.position.z).sum::<f64>() / ss.contacts.len() as f64;
        let hc = ss.r_bar.z - stance_z;
        let z = [0, 1].map(|a| ms.com[a] - hc / g0 * ms.com_acceleration[a]);
        let feet: Vec<[f64; 2]> = ss
            .contacts
            .iter()
            .map(|c| [c.position.x, c.position.y])
            .collect();
        let (dist, depth) = inside_distance(&feet, z);
        worst = worst.min(dist - margin.min(depth / 2.0));
    }
    worst
}

#[test]
fn the_zmp_baselines_are_part_lists_and_a_replaced_part_changes_the_plan() {
    assert_eq!(
        MotionParts::zmp_tracking().names(),
        [
            "com",
            "boundary",
            "ellipsoid",
            "zmp_tracking",
            "acceleration_squares"
        ]
    );
    assert_eq!(
        MotionParts::zmp_support_polygon().names(),
        [
            "com",
            "boundary",
            "ellipsoid",
            "zmp_support",
            "acceleration_squares"
        ]
    );
    let s = flat();
    let oa = solvers::OuterApproximation::new();
    let cp = ContactPlanner::new(&oa).plan(&s).unwrap();
    let sch = Schedule::new(&cp, &s).unwrap();
    let clarabel = solvers::Clarabel::new();
    let standard = SupportPolygonZmpPlanner::new(&clarabel)
        .plan(&sch, &s)
        .unwrap();
    let wide = 0.03;
    let parts = MotionParts::zmp_support_polygon()
        .replace("zmp_support", ZmpSupportPart { margin: Some(wide) })
        .unwrap();
    let widened = SupportPolygonZmpPlanner::new(&clarabel)
        .with_parts(parts)
        .plan(&sch, &s)
        .unwrap();
    let default_margin = s.motion().zmp_support_margin;
    // Each plan keeps its own margin (re-evaluated from the trajectory, not read from the model)…
    assert!(support_slack(&s, &sch, &standard, default_margin) >= -1e-6);
    assert!(support_slack(&s, &sch, &widened, wide) >= -1e-6);
    // … the standard plan does not keep the wider one, and keeping it costs acceleration.
    let standard_wide = support_slack(&s, &sch, &standard, wide);
    assert!(
        standard_wide < -1e-3,
        "standard plan already {standard_wide} inside"
    );
    assert!(widened.objective > standard.objective + 1e-9);
    eprintln!(
        "support-polygon ZMP: objective {:.6e} (margin {default_margin}) -> {:.6e} (margin {wide}); standard plan's slack to the wide margin {standard_wide:.4}",
        standard.objective, widened.objective
    );
}
