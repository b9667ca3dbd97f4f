//! The fuzz harnesses of strider, one function per cargo-fuzz target.
//!
//! Each function takes arbitrary bytes, runs one of strider's input readers on them and checks
//! the reader's contract; a panic (from the reader or from a failed check below) is a finding.
//! The same functions are called by the corpus replay test (`tests/fuzz_corpus.rs` in the root
//! package, which includes this file by path), so every committed corpus and regression input
//! is re-run by `make test` without libFuzzer.
//!
//! Contracts checked (beyond "does not panic"):
//! - [`scenario_loader`]: `Scenario::from_json_str` returns `Ok` or an error with a non-empty
//!   message; an accepted scenario survives `to_json_value` → `from_json_value` unchanged; for
//!   small accepted scenarios the first stage-1 model is declared and lowered to its matrix form
//!   (the model size estimate the CLI prints), with consistent dimensions.
//! - [`plan_checker`]: a fuzzed plan.json is parsed (`serde_json` into [`Plan`]) and validated
//!   against the fixed scenario `fuzz/check_scenario.json`; an accepted plan survives a
//!   serialise/parse round trip with its shape (counts of footsteps, phases, samples).
//! - [`mps_reader`]: `read_mps` returns `Ok` or an error; an accepted form has consistent
//!   dimensions, no NaN anywhere, finite matrix and objective coefficients, and survives
//!   `write_mps` → `read_mps` unchanged (except the maximisation flag, which the writer folds
//!   into the negated objective by design).
//! - [`lp_reader`], [`cbf_reader`]: `read_lp` / `read_cbf` return `Ok` or an error with a
//!   message; an accepted model written back (`to_lp` / `to_cbf`) reads again with the same
//!   numbers of variables and constraints.
//!
//! Hand-written, because it is the glue between libFuzzer and strider's own API.

use modeling::format::mps::{read_mps, write_mps};
use modeling::MilpForm;
use planner::contact::{ContactFormulation, ContactModel, PlanInput};
use planner::scenario::Scenario;
use planner::Plan;

/// The scenario every fuzzed plan is checked against: `scenarios/flat.json` with 4 movable
/// steps and `dt = 0.5` s, so that its plans (the seed has 15 samples) are quick to check.
pub const CHECK_SCENARIO: &str = include_str!("../check_scenario.json");

/// Largest accepted scenario (movable steps, regions, legs) for which [`scenario_loader`] also
/// declares and lowers the stage-1 model; bigger ones are only loaded, to keep the fuzzer fast.
pub const MODEL_LIMITS: (usize, usize, usize) = (8, 8, 6);

/// Fuzz target `scenario_loader`: bytes → `Scenario::from_json_str` (+ round trip, + stage-1
/// model size for small scenarios).
pub fn scenario_loader(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let scenario = match Scenario::from_json_str(text) {
        Ok(s) => s,
        Err(e) => {
            assert!(!e.to_string().is_empty(), "empty error message");
            return;
        }
    };
    let value = scenario.to_json_value();
    match Scenario::from_json_value(&value) {
        Ok(again) => assert_eq!(again, scenario, "scenario changed in a JSON round trip"),
        Err(e) => panic!("an accepted scenario is rejected after a JSON round trip: {e}"),
    }
    let (max_steps, max_regions, max_legs) = MODEL_LIMITS;
    if scenario.horizon().steps > max_steps
        || scenario.regions().len() > max_regions
        || scenario.robot().legs.len() > max_legs
    {
        return;
    }
    let input = PlanInput {
        robot: scenario.robot(),
        regions: scenario.regions(),
        start: scenario.start_stance(),
        start_yaw: scenario.start().pose.yaw,
        goal: scenario.goal_stance(),
        goal_yaw: scenario.goal().yaw,
        steps: scenario.horizon().steps,
        settings: scenario.contact(),
        formulation: ContactFormulation::default(),
        last_swing: Vec::new(),
    };
    // A declared model may still be refused (e.g. an unbounded big-M side): that is an error,
    // not a finding. A lowered one must be self-consistent.
    if let Ok(cm) = ContactModel::build(&input) {
        if let Ok(form) = MilpForm::from_model(&cm.model) {
            check_form(&form);
        }
    }
}

/// Fuzz target `plan_checker`: bytes → plan.json parse → `Plan::validate` against
/// [`CHECK_SCENARIO`] (+ serialise/parse round trip of its shape).
pub fn plan_checker(data: &[u8]) {
    let scenario = match Scenario::from_json_str(CHECK_SCENARIO) {
        Ok(s) => s,
        Err(e) => panic!("fuzz/check_scenario.json does not load: {e}"),
    };
    let plan: Plan = match serde_json::from_slice(data) {
        Ok(p) => p,
        Err(e) => {
            assert!(!e.to_string().is_empty(), "empty error message");
            return;
        }
    };
    let violations = plan.validate(&scenario);
    assert!(
        violations.iter().all(|v| !v.is_empty()),
        "empty violation message"
    );
    let text = match serde_json::to_string(&plan) {
        Ok(t) => t,
        Err(e) => panic!("an accepted plan does not serialise: {e}"),
    };
    // Not compared for equality: serde_json (without its `float_roundtrip` feature) may parse a
    // float 1 ulp away from the one it wrote, so the check is that the shape survives.
    match serde_json::from_str::<Plan>(&text) {
        Ok(again) => {
            let shape = |p: &Plan| {
                (
                    p.footsteps.len(),
                    p.phases.len(),
                    p.contact_solves.len(),
                    p.motion.samples.len(),
                    p.zmp_baseline.samples.len(),
                )
            };
            assert_eq!(
                shape(&again),
                shape(&plan),
                "plan shape changed in a JSON round trip"
            );
        }
        Err(e) => panic!("an accepted plan is rejected after a JSON round trip: {e}"),
    }
}

/// Fuzz target `mps_reader`: bytes → `read_mps` (+ consistency, + write/read round trip).
pub fn mps_reader(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let form = match read_mps(text) {
        Ok(f) => f,
        Err(e) => {
            assert!(!e.to_string().is_empty(), "empty error message");
            return;
        }
    };
    check_form(&form);
    let written = write_mps(&form);
    let again = match read_mps(&written) {
        Ok(f) => f,
        Err(e) => panic!("written MPS does not read back: {e}\n{written}"),
    };
    // The writer writes the minimisation form: a maximised model comes back as the
    // minimisation of the negated objective, which is what `form` stores already.
    let mut expected = form;
    expected.negated = false;
    assert_eq!(again, expected, "MPS round trip changed the form");
}

/// Dimensions agree, no NaN anywhere, matrix and objective coefficients finite.
fn check_form(f: &MilpForm) {
    let (m, n) = (f.row_lo.len(), f.c.len());
    assert_eq!((f.a.nrows, f.a.ncols), (m, n), "matrix shape");
    assert_eq!(f.row_hi.len(), m);
    assert_eq!(f.row_names.len(), m);
    assert_eq!(f.row_origin.len(), m);
    assert_eq!(f.col_lo.len(), n);
    assert_eq!(f.col_hi.len(), n);
    assert_eq!(f.integrality.len(), n);
    assert_eq!(f.col_names.len(), n);
    assert_eq!(f.a.col_ptr.len(), n + 1);
    assert_eq!(f.a.row_idx.len(), f.a.values.len());
    assert!(f.a.row_idx.iter().all(|&i| i < m), "row index out of range");
    assert!(f.q.iter().all(|&(i, j, _)| i <= j && j < n), "Q index");
    let finite =
        f.c.iter()
            .chain(&f.a.values)
            .chain(f.q.iter().map(|(_, _, v)| v))
            .chain(std::iter::once(&f.offset));
    for v in finite {
        assert!(v.is_finite(), "non-finite coefficient {v}");
    }
    for v in f
        .row_lo
        .iter()
        .chain(&f.row_hi)
        .chain(&f.col_lo)
        .chain(&f.col_hi)
    {
        assert!(!v.is_nan(), "NaN bound");
    }
}

/// Fuzz target `lp_reader`: bytes → `read_lp`; an accepted model is written back with
/// `Model::to_lp` and must read again with the same numbers of variables and constraints.
pub fn lp_reader(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match modeling::format::lp::read_lp(text) {
        Ok(model) => {
            let written = match model.to_lp() {
                Ok(w) => w,
                Err(e) => {
                    assert!(!e.to_string().is_empty(), "empty error message");
                    return;
                }
            };
            let again = modeling::format::lp::read_lp(&written)
                .unwrap_or_else(|e| panic!("written LP does not read back: {e}\n{written}"));
            assert_eq!(
                (again.num_vars(), again.num_constraints()),
                (model.num_vars(), model.num_constraints()),
                "LP round trip changed the shape"
            );
        }
        Err(e) => assert!(!e.to_string().is_empty(), "empty error message"),
    }
}

/// Fuzz target `cbf_reader`: bytes → `read_cbf`; an accepted model is written back with
/// `Model::to_cbf` and must read again with the same numbers of variables and constraints.
pub fn cbf_reader(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match modeling::format::cbf::read_cbf(text) {
        Ok(model) => {
            let written = match model.to_cbf() {
                Ok(w) => w,
                Err(e) => {
                    assert!(!e.to_string().is_empty(), "empty error message");
                    return;
                }
            };
            let again = modeling::format::cbf::read_cbf(&written)
                .unwrap_or_else(|e| panic!("written CBF does not read back: {e}\n{written}"));
            assert_eq!(
                (again.num_vars(), again.num_constraints()),
                (model.num_vars(), model.num_constraints()),
                "CBF round trip changed the shape"
            );
        }
        Err(e) => assert!(!e.to_string().is_empty(), "empty error message"),
    }
}
