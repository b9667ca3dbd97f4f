//! One test module per reformulation, mirroring `src/reform/` one to one (MathOptInterface's
//! `Bridges.runtests` shape): a small model in the DSL, its declared dump and its lowered rows
//! out as text, compared with an inline expected string; then the reformulation's own
//! `violation` through `Model::check` at points that keep and break the declared meaning.

mod custom;
mod implication;
mod integer_square;
mod product;
mod segment;

use modeling::{MilpForm, Model, Pass};

/// The constraint lines of the model dump (after `constraints N`), then the MILP form's rows
/// (after `rows`): what a bridge declares and what it lowers to.
pub fn bridge_text(m: &Model) -> String {
    let dump = m.dump();
    let declared = dump
        .split_once("constraints ")
        .map(|(_, rest)| rest.split_once('\n').map_or("", |(_, c)| c))
        .unwrap_or("");
    let milp = MilpForm::from_model(m).expect("lowering").dump();
    let rows = milp.split_once("\nrows\n").map_or("", |(_, r)| r);
    format!("{declared}--\n{rows}")
}

/// Name and pass of the reformulation declared as constraint `name`.
pub fn name_and_pass(m: &Model, name: &str) -> (&'static str, Pass) {
    let r = m
        .constraint_by_name(name)
        .expect("declared")
        .kind
        .reformulation()
        .expect("a reformulation");
    (r.name(), r.pass())
}

/// The kinds of the violations at `x` (tolerance 1e-9), with their amounts.
pub fn violations(m: &Model, x: &[f64]) -> Vec<(String, &'static str, f64)> {
    m.check_point(x, 1e-9)
        .into_iter()
        .map(|v| (v.name, v.kind, v.amount))
        .collect()
}
