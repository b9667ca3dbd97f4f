//! Stage-1 model declaration: sizes and the canonical dump of the flat N_f = 4 model.

use planner::contact::{ContactFormulation, ContactModel, ContactPlanner, GaitEncoding};
use planner::scenario::Scenario;

fn scenario(name: &str) -> Scenario {
    let path = format!("{}/../scenarios/{name}.json", env!("CARGO_MANIFEST_DIR"));
    match Scenario::from_file(&path) {
        Ok(s) => s,
        Err(e) => panic!("{path}: {e}"),
    }
}

struct NoSolver;
impl modeling::Solver for NoSolver {
    fn name(&self) -> &str {
        "none"
    }
    fn capabilities(&self) -> modeling::Capabilities {
        modeling::Capabilities { classes: vec![] }
    }
    fn solve(
        &self,
        _: &modeling::Model,
        _: &modeling::Options,
    ) -> Result<modeling::Solution, modeling::SolveError> {
        Err(modeling::SolveError::Backend {
            backend: "none".into(),
            message: "not a solver".into(),
        })
    }
}

fn flat_model(steps: usize) -> ContactModel {
    flat_model_with(
        steps,
        ContactFormulation {
            gait: GaitEncoding::Matrix,
            ..ContactFormulation::default()
        },
    )
}

fn flat_model_with(steps: usize, f: ContactFormulation) -> ContactModel {
    let mut s = scenario("flat");
    let h = planner::scenario::Horizon { steps, plans: 1 };
    s.set_horizon(h).expect("valid horizon");
    let solver = NoSolver;
    ContactPlanner::new(&solver)
        .with_formulation(f)
        .first_model(&s)
        .expect("model builds")
}

#[test]
fn flat_nf4_dump_snapshot() {
    let cm = flat_model(4);
    assert_eq!(cm.model.class(), modeling::ProblemClass::Miqp);
    insta::assert_snapshot!("flat_nf4_model", cm.model.dump());
}

#[test]
fn flat_nf4_pattern_encoding_dump_snapshot() {
    let cm = flat_model_with(4, ContactFormulation::default());
    insta::assert_snapshot!("flat_nf4_model_patterns", cm.model.dump());
}

#[test]
fn flat_model_sizes_grow_with_horizon() {
    let a = flat_model(8);
    let b = flat_model(16);
    assert!(b.model.num_vars() > a.model.num_vars());
    let ints = |cm: &ContactModel| {
        cm.model
            .vars()
            .filter(|&v| {
                cm.model
                    .var_data(v)
                    .map(|d| d.kind.is_integral())
                    .unwrap_or(false)
            })
            .count()
    };
    eprintln!(
        "flat nf=8: {} vars, {} ints, {} constraints",
        a.model.num_vars(),
        ints(&a),
        a.model.num_constraints()
    );
    eprintln!(
        "flat nf=16: {} vars, {} ints, {} constraints",
        b.model.num_vars(),
        ints(&b),
        b.model.num_constraints()
    );
    // Every M of the model is finite and small: the regions' bounding box is 10 m wide.
    let milp = modeling::MilpForm::from_model(&b.model).expect("lowers");
    let max_m = milp
        .row_origin
        .iter()
        .filter_map(|o| o.big_m)
        .fold(0.0f64, f64::max);
    assert!(max_m <= 10.0 + 1e-9, "largest big-M {max_m}");
}
