//! Start values (`Model::set_start`, a MIP start) in branch-and-bound and outer approximation: an
//! accepted start is the incumbent before the first node or master; start values on the integers
//! alone are repaired (continuous part re-solved); a start that is infeasible and cannot be
//! repaired is dropped and changes nothing. The limits of 0 nodes / 0 master iterations make the
//! start the only possible source of a point, so these tests fail if it is ignored.

use modeling::{square, Model, Options, Solution, Solver, Status, Var};
use solvers::{BranchAndBound, OuterApproximation};

/// `min (y − 3.3)² + 0.4·x₁ + 0.1·x₂` with `y = x₀ + 2x₁ + 3x₂ + 4x₃`, at most two `x` on:
/// y = 3 from x₂ alone costs 0.09 + 0.1 (from x₀ + x₁: 0.09 + 0.4; y = 4: 0.49), the optimum.
fn picks() -> Result<(Model, Vec<Var>, Var), Box<dyn std::error::Error>> {
    let mut m = Model::new("picks");
    let x = m.binary_vec("x", 4)?;
    let y = m.continuous("y", 0.0, 10.0)?;
    m.add_constraint("two", (x[0] + x[1] + x[2] + x[3]).leq(2.0))?;
    m.add_constraint(
        "sum",
        (y - x[0] - 2.0 * x[1] - 3.0 * x[2] - 4.0 * x[3]).equals(0.0),
    )?;
    m.minimize(square(y - 3.3) + 0.4 * x[1] + 0.1 * x[2])?;
    Ok((m, x, y))
}

const OPTIMUM: f64 = 0.09 + 0.1;

fn engines() -> Vec<(&'static str, Box<dyn Solver>, Options)> {
    vec![
        (
            "branch-and-bound",
            Box::new(BranchAndBound::new()) as Box<dyn Solver>,
            Options::default().node_limit(0),
        ),
        (
            "outer-approximation",
            Box::new(OuterApproximation::new()),
            Options::default().iteration_limit(0),
        ),
    ]
}

fn objective(s: &Solution) -> Result<f64, String> {
    if s.has_point() {
        Ok(s.objective)
    } else {
        Err(format!("{}: no point ({})", s.backend, s.status))
    }
}

#[test]
fn without_a_start_no_work_means_no_point() -> Result<(), Box<dyn std::error::Error>> {
    let (m, _, _) = picks()?;
    for (name, solver, limit) in engines() {
        let s = solver.solve(&m, &limit)?;
        assert!(!s.has_point(), "{name}: {s:?}");
        assert!(s.status.is_limit(), "{name}: {}", s.status);
        let full = solver.solve(&m, &Options::default())?;
        assert_eq!(full.status, Status::Optimal, "{name}");
        assert!(
            (objective(&full)? - OPTIMUM).abs() < 1e-6,
            "{name}: {}",
            full.objective
        );
    }
    Ok(())
}

#[test]
fn a_full_start_is_the_first_incumbent() -> Result<(), Box<dyn std::error::Error>> {
    let (mut m, x, y) = picks()?;
    for (k, &v) in x.iter().enumerate() {
        m.set_start(v, if k == 2 { 1.0 } else { 0.0 })?;
    }
    m.set_start(y, 3.0)?;
    for (name, solver, limit) in engines() {
        let s = solver.solve(&m, &limit)?;
        assert!(
            (objective(&s)? - OPTIMUM).abs() < 1e-9,
            "{name}: {}",
            s.objective
        );
        assert!((s.values[2] - 1.0).abs() < 1e-9, "{name}");
        let full = solver.solve(&m, &Options::default())?;
        assert_eq!(full.status, Status::Optimal, "{name}");
        assert!((objective(&full)? - OPTIMUM).abs() < 1e-6, "{name}");
    }
    Ok(())
}

#[test]
fn start_values_on_the_integers_alone_are_repaired() -> Result<(), Box<dyn std::error::Error>> {
    let (mut m, x, _) = picks()?;
    // x₀ = x₃ = 1 (y would be 5; y is not given, so the point y = 0 fails and is repaired).
    for (k, &v) in x.iter().enumerate() {
        m.set_start(v, if k == 0 || k == 3 { 1.0 } else { 0.0 })?;
    }
    for (name, solver, limit) in engines() {
        let s = solver.solve(&m, &limit)?;
        // (5 − 3.3)² = 2.89: the repaired point, with y re-solved.
        assert!(
            (objective(&s)? - 2.89).abs() < 1e-6,
            "{name}: {}",
            s.objective
        );
        assert!(
            (s.values[4] - 5.0).abs() < 1e-6,
            "{name}: y = {}",
            s.values[4]
        );
        let full = solver.solve(&m, &Options::default())?;
        assert!((objective(&full)? - OPTIMUM).abs() < 1e-6, "{name}");
    }
    Ok(())
}

#[test]
fn a_start_that_cannot_be_repaired_changes_nothing() -> Result<(), Box<dyn std::error::Error>> {
    let (mut m, x, y) = picks()?;
    // Three x on breaks "at most two" whatever y is.
    for (k, &v) in x.iter().enumerate() {
        m.set_start(v, if k < 3 { 1.0 } else { 0.0 })?;
    }
    m.set_start(y, 6.0)?;
    for (name, solver, limit) in engines() {
        let s = solver.solve(&m, &limit)?;
        assert!(!s.has_point(), "{name}: {s:?}");
        let full = solver.solve(&m, &Options::default())?;
        assert_eq!(full.status, Status::Optimal, "{name}");
        assert!((objective(&full)? - OPTIMUM).abs() < 1e-6, "{name}");
    }
    Ok(())
}
