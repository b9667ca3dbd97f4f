//! The README's "DSL in five minutes", runnable: variables, linear rows, a second-order cone, an
//! implication with a derived big-M, a piecewise-linear segment selection, an exact product and a
//! convex objective — then the declared model's dump, its Clarabel-shaped lowering with
//! provenance, and one solve on each mixed-integer conic backend (the model has binaries and a
//! cone, so it is an MISOCP), each answer re-checked in the original model with `Model::check`.
//!
//! `cargo run --release --example dsl_tour`

use modeling::{
    square, sum, Activation, Cone, Model, ModelError, Options, Segment, SegmentFormulation, Solver,
    Var, Violation,
};
use std::error::Error;

/// One backend's answer to the tutorial model.
#[derive(Clone, Debug)]
pub struct TourSolve {
    /// Backend name.
    pub backend: String,
    /// Solver status.
    pub status: modeling::Status,
    /// Objective value.
    pub objective: f64,
    /// Branch-and-bound nodes (or HiGHS master nodes for outer approximation).
    pub nodes: u64,
    /// Wall-clock seconds of the solve.
    pub seconds: f64,
    /// `model.check(&solution, 1e-6)`: empty when the point satisfies the declared model.
    pub violations: Vec<Violation>,
    /// `(x, z, y, w)` at the solution.
    pub point: [f64; 4],
}

/// What the tour produced.
#[derive(Clone, Debug)]
pub struct Summary {
    /// The model's problem class (`MISOCP`).
    pub class: modeling::ProblemClass,
    /// `Model::dump`.
    pub model_dump: String,
    /// `ConicForm::dump`.
    pub conic_dump: String,
    /// One entry per backend.
    pub solves: Vec<TourSolve>,
}

/// The handles the tour reads back from a solution.
struct Handles {
    x: Var,
    z: Var,
    y: Var,
    w: Var,
    selectors: Vec<Var>,
}

/// The README snippet, line for line.
fn declare() -> Result<(Model, Handles), ModelError> {
    let mut m = Model::new("tutorial");
    // Variables are Copy handles; names are structured and unique.
    let x = m.continuous("x", 0.0, 10.0)?;
    let t = m.add_var_vec("t", 3, modeling::VarKind::Continuous, -1.0, 1.0)?; // t[0], t[1], t[2]
    let z = m.binary("z")?;

    // Linear constraints are a function in a set: ≤, ≥, =, ranges. The group is the name prefix.
    m.add_constraint("reach[0].x", (x - 2.0 * t[0]).leq(4.0))?;
    m.add_constraint("sum", sum(t.iter().copied()).equals(0.5))?;

    // Second-order cone ‖(t0, t1)‖ ≤ x.
    m.add_cone("ball", Cone::soc(x, vec![t[0].into(), t[1].into()]))?;

    // z = 1 ⇒ x ≤ 3. M is derived from the bounds of x (here M = 7) and shown in the dump;
    // an unbounded x would be an error naming x and the implication.
    m.add_implication("switch", z, Activation::OnOne, x.leq(3.0))?;

    // A piecewise-linear function y = f(x) with one binary per segment.
    let y = m.continuous("y", -10.0, 10.0)?;
    let segs = [
        Segment::new(0.0, 5.0, 1.0, 0.0),
        Segment::new(5.0, 10.0, -1.0, 10.0),
    ];
    let sel = m.add_segment_selection("tent", x, y, &segs, SegmentFormulation::BigM)?;

    // Exact products: w = z·x (binary × bounded continuous).
    let w = m.add_product("w", z, x)?;

    // Convex objective (checked): sums of squares, linear terms.
    m.minimize(square(x - 4.0) + square(t[2]) - 2.0 * w + y)?;

    Ok((
        m,
        Handles {
            x,
            z,
            y,
            w,
            selectors: sel.selectors,
        },
    ))
}

/// Declares, dumps and solves the tutorial model on both mixed-integer conic backends.
pub fn run() -> Result<Summary, Box<dyn Error>> {
    let (m, h) = declare()?;
    let model_dump = m.dump(); // the declared model
    let conic_dump = modeling::ConicForm::from_model(&m)?.dump(); // Clarabel-shaped, with provenance
    println!("{model_dump}");
    println!("{conic_dump}");

    let (bnb, oa) = (
        solvers::BranchAndBound::new(),
        solvers::OuterApproximation::new(),
    );
    let backends: [&dyn Solver; 2] = [&bnb, &oa];
    let mut solves = Vec::new();
    println!("class {}", m.class());
    for solver in backends {
        let sol = solver.solve(&m, &Options::default())?;
        let violations = m.check(&sol, 1e-6);
        let point = [
            sol.value(h.x),
            sol.value(h.z),
            sol.value(h.y),
            sol.value(h.w),
        ];
        let segment: Vec<String> = h
            .selectors
            .iter()
            .map(|&s| format!("{:.0}", sol.value(s).round() + 0.0)) // + 0.0: no "-0"
            .collect();
        println!(
            "{:<19} {:<8} objective {:>10.6}  nodes {:>3}  {:.3} s  x = {:.4} z = {:.0} y = {:.4} w = {:.4} tent.s = [{}]",
            sol.backend,
            sol.status,
            sol.objective,
            sol.stats.nodes,
            sol.stats.seconds,
            point[0],
            point[1],
            point[2],
            point[3],
            segment.join(", ")
        );
        if violations.is_empty() {
            println!("{:<19} model.check(&sol, 1e-6): no violations", "");
        } else {
            for v in &violations {
                println!("{:<19} model.check: {v}", "");
            }
        }
        solves.push(TourSolve {
            backend: sol.backend.clone(),
            status: sol.status,
            objective: sol.objective,
            nodes: sol.stats.nodes,
            seconds: sol.stats.seconds,
            violations,
            point,
        });
    }
    Ok(Summary {
        class: m.class(),
        model_dump,
        conic_dump,
        solves,
    })
}

fn main() -> Result<(), Box<dyn Error>> {
    run()?;
    Ok(())
}
