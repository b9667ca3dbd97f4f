//! Seeded randomised cross-checks (deterministic: splitmix64 with fixed seeds, see
//! `problems/random.rs` for how every instance is made feasible and bounded).
//!
//! - 200 random MIQPs and 100 random MISOCPs with at most 12 binaries (most have 2–8, a few 10):
//!   `BranchAndBound` and `OuterApproximation` must agree with exhaustive enumeration of the
//!   binaries, where every leaf (binaries fixed by equal bounds, implications resolved) is a
//!   continuous QP/SOCP solved by `Clarabel`. The engines stop at the default relative gap 1e-4,
//!   so an answer must lie in `[ref − 1e-5·s, ref + 1e-4·s + 1e-6]`, `s = max(1, |ref|)` (the
//!   lower slack covers the accuracy of the interior-point leaves).
//! - 200 random MILPs with general integers, binaries and continuous variables: `Highs`, `GoodLp`
//!   and `BranchAndBound` must agree within the gap (`|a − highs| ≤ 1e-4·max(1, |highs|) + 1e-6`).
//!
//! Every answer must be `Optimal` and pass `Model::check(&sol, 1e-6)`. A test collects all
//! mismatches before failing, so its message lists every disagreeing instance.

mod problems;

use modeling::{Model, Options, Solution, Solver, Status};
use problems::random::{self, Instance};
use std::time::Instant;

const GAP: f64 = 1e-4;

/// The optimum over all binary assignments, each leaf solved by Clarabel; `Err` when a leaf
/// returns something other than optimal or infeasible (the reference would be unreliable).
fn enumerate(inst: &Instance) -> Result<(f64, u64), String> {
    let clarabel = solvers::Clarabel::new();
    let opts = Options::default();
    let k = inst.integral().len();
    assert!(k <= 12, "{}: {k} binaries", inst.name);
    let mut best = f64::INFINITY;
    let mut leaves = 0;
    for mask in 0u64..(1u64 << k) {
        let fix: Vec<f64> = (0..k).map(|b| ((mask >> b) & 1) as f64).collect();
        let leaf = inst
            .model(Some(&fix))
            .map_err(|e| format!("{}: leaf {mask:b}: {e}", inst.name))?;
        let sol = clarabel
            .solve(&leaf, &opts)
            .map_err(|e| format!("{}: leaf {mask:b}: Clarabel: {e}", inst.name))?;
        leaves += 1;
        match sol.status {
            Status::Optimal => best = best.min(sol.objective),
            Status::Infeasible => {}
            other => {
                return Err(format!(
                    "{}: leaf {mask:b}: Clarabel returned {other} (objective {})",
                    inst.name, sol.objective
                ))
            }
        }
    }
    if !best.is_finite() {
        return Err(format!(
            "{}: no feasible leaf (the known point is one)",
            inst.name
        ));
    }
    if best > inst.known_objective() + 1e-6 * inst.known_objective().abs().max(1.0) {
        return Err(format!(
            "{}: enumeration {best} is worse than the known point's {}",
            inst.name,
            inst.known_objective()
        ));
    }
    Ok((best, leaves))
}

/// Checks one engine's answer on `m` against the reference optimum: it must lie in
/// `[reference − below·s, reference + GAP·s + 1e-6]`, `s = max(1, |reference|)`; pushes failures.
fn check_against(
    engine: &dyn Solver,
    m: &Model,
    reference: f64,
    below: f64,
    fails: &mut Vec<String>,
) -> Option<Solution> {
    let sol = match engine.solve(m, &Options::default()) {
        Ok(s) => s,
        Err(e) => {
            fails.push(format!("{} on {}: error {e}", engine.name(), m.name()));
            return None;
        }
    };
    let s = reference.abs().max(1.0);
    if sol.status != Status::Optimal {
        fails.push(format!(
            "{} on {}: status {} (objective {}), reference {reference}",
            engine.name(),
            m.name(),
            sol.status,
            sol.objective
        ));
        return Some(sol);
    }
    if !(sol.objective >= reference - below * s - 1e-6
        && sol.objective <= reference + GAP * s + 1e-6)
    {
        fails.push(format!(
            "{} on {}: objective {}, reference {reference} (difference {:.3e})",
            engine.name(),
            m.name(),
            sol.objective,
            sol.objective - reference
        ));
    }
    let v = m.check(&sol, 1e-6);
    if !v.is_empty() {
        let v: Vec<String> = v.iter().map(|v| v.to_string()).collect();
        fails.push(format!(
            "{} on {}: Model::check: {}",
            engine.name(),
            m.name(),
            v.join("; ")
        ));
    }
    Some(sol)
}

fn finish(what: &str, fails: &[String], summary: String) {
    println!("{what}: {summary}");
    assert!(
        fails.is_empty(),
        "{what}: {} mismatch(es):\n{}",
        fails.len(),
        fails
            .iter()
            .take(40)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n")
    );
}

/// Runs B&B and OA on `instances` against enumeration.
fn mixed_integer_family(what: &str, instances: Vec<Instance>) {
    let bnb = solvers::BranchAndBound::new();
    let oa = solvers::OuterApproximation::new();
    let engines: [&dyn Solver; 2] = [&bnb, &oa];
    let mut fails = Vec::new();
    let mut seconds = [0.0f64; 2];
    let mut nodes = [0u64; 2];
    let mut leaves = 0u64;
    let t0 = Instant::now();
    for inst in &instances {
        let m = match inst.model(None) {
            Ok(m) => m,
            Err(e) => {
                fails.push(format!("{}: model: {e}", inst.name));
                continue;
            }
        };
        let reference = match enumerate(inst) {
            Ok((r, n)) => {
                leaves += n;
                r
            }
            Err(e) => {
                fails.push(format!("reference: {e}"));
                continue;
            }
        };
        for (k, e) in engines.iter().enumerate() {
            if let Some(sol) = check_against(*e, &m, reference, 1e-5, &mut fails) {
                seconds[k] += sol.stats.seconds;
                nodes[k] += sol.stats.nodes;
            }
        }
    }
    finish(
        what,
        &fails,
        format!(
            "{} instances, {leaves} Clarabel leaves, {:.1}s total; branch-and-bound {:.2}s / {} nodes, outer approximation {:.2}s / {} nodes",
            instances.len(),
            t0.elapsed().as_secs_f64(),
            seconds[0],
            nodes[0],
            seconds[1],
            nodes[1]
        ),
    );
}

#[test]
fn random_miqps_match_enumeration() {
    let instances: Vec<Instance> = (0..200u64)
        .map(|i| {
            let bin = if i % 25 == 24 {
                10
            } else {
                2 + (i % 7) as usize
            };
            let cont = 2 + (i % 4) as usize;
            random::miqp(10_000 + i, cont, bin)
        })
        .collect();
    mixed_integer_family("200 random MIQPs", instances);
}

#[test]
fn random_misocps_match_enumeration() {
    let instances: Vec<Instance> = (0..100u64)
        .map(|i| {
            let bin = if i % 25 == 24 {
                10
            } else {
                2 + (i % 6) as usize
            };
            let cont = 2 + (i % 3) as usize;
            random::misocp(20_000 + i, cont, bin)
        })
        .collect();
    mixed_integer_family("100 random MISOCPs", instances);
}

#[test]
fn random_milps_agree_across_backends() {
    let highs = solvers::Highs::new();
    let good = solvers::GoodLp::new();
    let bnb = solvers::BranchAndBound::new();
    let others: [&dyn Solver; 2] = [&good, &bnb];
    let mut fails = Vec::new();
    let t0 = Instant::now();
    let mut nodes = [0u64; 3];
    for i in 0..200u64 {
        let inst = random::milp(
            30_000 + i,
            2 + (i % 3) as usize,
            1 + (i % 4) as usize,
            2 + (i % 5) as usize,
        );
        let m = match inst.model(None) {
            Ok(m) => m,
            Err(e) => {
                fails.push(format!("{}: model: {e}", inst.name));
                continue;
            }
        };
        let reference = match highs.solve(&m, &Options::default()) {
            Ok(s) if s.status == Status::Optimal => {
                let v = m.check(&s, 1e-6);
                if !v.is_empty() {
                    fails.push(format!("highs on {}: Model::check: {v:?}", m.name()));
                }
                if s.objective
                    > inst.known_objective() + 1e-6 * inst.known_objective().abs().max(1.0)
                {
                    fails.push(format!(
                        "highs on {}: {} is worse than the known point's {}",
                        m.name(),
                        s.objective,
                        inst.known_objective()
                    ));
                }
                nodes[0] += s.stats.nodes;
                s.objective
            }
            Ok(s) => {
                fails.push(format!("highs on {}: status {}", m.name(), s.status));
                continue;
            }
            Err(e) => {
                fails.push(format!("highs on {}: {e}", m.name()));
                continue;
            }
        };
        for (k, e) in others.iter().enumerate() {
            // HiGHS also stops within the gap above the true optimum, so the test is symmetric.
            if let Some(sol) = check_against(*e, &m, reference, GAP, &mut fails) {
                nodes[k + 1] += sol.stats.nodes;
            }
        }
    }
    finish(
        "200 random MILPs",
        &fails,
        format!(
            "{:.1}s; nodes highs {} good_lp {} branch-and-bound {}",
            t0.elapsed().as_secs_f64(),
            nodes[0],
            nodes[1],
            nodes[2]
        ),
    );
}

/// The generators are deterministic and their known points are feasible.
#[test]
fn generators_are_deterministic_and_feasible() {
    for i in 0..50u64 {
        let makers: [fn(u64) -> Instance; 3] = [
            |i| random::miqp(i, 3, 5),
            |i| random::misocp(i, 3, 5),
            |i| random::milp(i, 3, 3, 4),
        ];
        for make in makers {
            let inst = make(i);
            assert_eq!(inst, make(i), "{}: not deterministic", inst.name);
            let m = inst.model(None).expect("model");
            let mut x = inst.known.clone();
            if let Some((_, entries)) = &inst.epigraph {
                x.push(
                    entries
                        .iter()
                        .map(|e| e.eval(&inst.known).powi(2))
                        .sum::<f64>()
                        .sqrt(),
                );
            }
            let v = m.check_point(&x, 1e-9);
            assert!(v.is_empty(), "{}: known point infeasible: {v:?}", inst.name);
            let f = m.objective_value(&x);
            assert!(
                (f - inst.known_objective()).abs() <= 1e-9 * f.abs().max(1.0),
                "{}: {f} vs {}",
                inst.name,
                inst.known_objective()
            );
            // The leaf at the known binaries is the same model with those binaries fixed.
            let fix: Vec<f64> = inst.integral().iter().map(|&j| inst.known[j]).collect();
            let leaf = inst.model(Some(&fix)).expect("leaf");
            assert!(leaf.check_point(&x, 1e-9).is_empty(), "{}: leaf", inst.name);
            assert!(!leaf.has_integers());
        }
    }
}
