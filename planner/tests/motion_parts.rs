//! The robust stage-2 SOCP as named parts (planner::motion::parts): the standard list, a user
//! part that adds a per-sample acceleration limit through the context's accessors (planned
//! through the Pipeline, checked by `Plan::validate`), and errors that name a missing part.

use planner::motion::{MotionContext, MotionPart, MotionParts};
use planner::scenario::{Horizon, Scenario};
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
