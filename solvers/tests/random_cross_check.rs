//! Seeded randomised cross-checks (deterministic: splitmix64 with fixed seeds, see
//! `problems/random.rs` for how every instance is made feasible and bounded).
//!
//! - 200 random MIQPs and 100 random MISOCPs with at most 12 binaries (most have 2–8, a few 10):
//!   `BranchAndBound` and `OuterApproximation` must agree with exhaustive enumeration of the
//!   binaries, where every leaf (binaries fixed by equal bounds, implications resolved) is a
//!   continuous QP/SOCP solved by `Clarabel`. The engines stop at the default relative gap 1e-4,
//!   so an answer must lie in `[ref − 1e-5·s, ref + 1e-4·s + 1e-6]`, `s = max(1, |ref|)` (the
//!   lower slack covers the accuracy of the interior-point leaves).
//! - 60 random MIQPs at a 5 % gap: every engine stops inside the gap on some of them, and its
//!   bound must still be at most the enumerated optimum (a search that discards nodes within
//!   the gap once reported the incumbent as its bound).
//! - 200 random MILPs with general integers, binaries and continuous variables: `Highs`, `GoodLp`
//!   and `BranchAndBound` must agree within the gap (`|a − highs| ≤ 1e-4·max(1, |highs|) + 1e-6`).
//!
//! - 90 spoiled instances (`random::flawed`: parity rows, box-infeasible rows, free rays): every
//!   backend must report `Infeasible` / `Unbounded` as constructed (and as enumeration finds).
//!
//! Every answer to a feasible instance must be `Optimal` (or `AlmostOptimal`, when
//! branch-and-bound solved a node only to reduced accuracy — honest, and its objective must agree
//! all the same), satisfy the shared gap test `modeling::gap_closed` when `Optimal`, report a
//! bound no higher than the enumerated optimum (MIQPs, MISOCPs: beyond the leaves' accuracy,
//! `1e-5·s`), and pass `Model::check(&sol, 1e-6)`. A test collects all mismatches before failing, so its message
//! lists every disagreeing instance.

use crate::problems;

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

/// Checks one engine's answer on `m` against the reference optimum at the default options: see
/// [`check_with`].
fn check_against(
    engine: &dyn Solver,
    m: &Model,
    reference: f64,
    below: f64,
    fails: &mut Vec<String>,
) -> Option<Solution> {
    check_with(engine, m, reference, below, &Options::default(), fails)
}

/// Checks one engine's answer on `m` under `options` against the reference optimum: it must lie
/// in `[reference − below·s, reference + rel_gap·s + 1e-6]`, `s = max(1, |reference|)`, with a
/// bound at most `reference + below·s`; pushes failures.
fn check_with(
    engine: &dyn Solver,
    m: &Model,
    reference: f64,
    below: f64,
    options: &Options,
    fails: &mut Vec<String>,
) -> Option<Solution> {
    let gap = options.rel_gap;
    let sol = match engine.solve(m, options) {
        Ok(s) => s,
        Err(e) => {
            fails.push(format!("{} on {}: error {e}", engine.name(), m.name()));
            return None;
        }
    };
    let s = reference.abs().max(1.0);
    // `AlmostOptimal` (some node solved only to reduced accuracy) is an honest answer; its
    // objective must agree all the same.
    if !matches!(sol.status, Status::Optimal | Status::AlmostOptimal) {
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
        && sol.objective <= reference + gap * s + 1e-6)
    {
        fails.push(format!(
            "{} on {}: objective {}, reference {reference} (difference {:.3e})",
            engine.name(),
            m.name(),
            sol.objective,
            sol.objective - reference
        ));
    }
    // The bound is a proof: never above the enumerated optimum (beyond the leaves' accuracy).
    let bound_holds = sol.best_bound <= reference + below * s;
    if !bound_holds {
        fails.push(format!(
            "{} on {}: bound {} above the optimum {reference} (objective {})",
            engine.name(),
            m.name(),
            sol.best_bound,
            sol.objective
        ));
    }
    if sol.status == Status::Optimal
        && !modeling::gap_closed(sol.objective, sol.best_bound, options)
    {
        fails.push(format!(
            "{} on {}: optimal with an open gap (objective {}, bound {})",
            engine.name(),
            m.name(),
            sol.objective,
            sol.best_bound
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

/// Runs B&B (on Clarabel and on LP outer approximations) and OA on `instances` against
/// enumeration.
fn mixed_integer_family(what: &str, instances: Vec<Instance>) {
    let bnb = solvers::BranchAndBound::new();
    let oa = solvers::OuterApproximation::new();
    let lp_bnb = solvers::BranchAndBound::lp_nlp();
    let engines: [&dyn Solver; 3] = [&bnb, &oa, &lp_bnb];
    let mut fails = Vec::new();
    let mut seconds = [0.0f64; 3];
    let mut nodes = [0u64; 3];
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
            "{} instances, {leaves} Clarabel leaves, {:.1}s total; branch-and-bound {:.2}s / {} nodes, outer approximation {:.2}s / {} nodes, LP/NLP branch-and-bound {:.2}s / {} nodes",
            instances.len(),
            t0.elapsed().as_secs_f64(),
            seconds[0],
            nodes[0],
            seconds[1],
            nodes[1],
            seconds[2],
            nodes[2]
        ),
    );
}

/// At a loose gap (5 %) the engines discard much of the tree within the gap and stop at worse
/// points; their bounds must still be proofs (at most the enumerated optimum) and close the gap.
#[test]
fn random_miqps_at_a_loose_gap_report_proven_bounds() {
    let options = Options {
        rel_gap: 0.05,
        ..Options::default()
    };
    let bnb = solvers::BranchAndBound::new();
    let oa = solvers::OuterApproximation::new();
    let lp_bnb = solvers::BranchAndBound::lp_nlp();
    let engines: [&dyn Solver; 3] = [&bnb, &oa, &lp_bnb];
    let mut fails = Vec::new();
    let (mut inside, mut answers) = (0, 0);
    for i in 0..60u64 {
        let inst = random::miqp(20_000 + i, 2 + (i % 4) as usize, 6 + (i % 5) as usize);
        let (m, reference) = match (inst.model(None), enumerate(&inst)) {
            (Ok(m), Ok((r, _))) => (m, r),
            (Err(e), _) => {
                fails.push(format!("{}: model: {e}", inst.name));
                continue;
            }
            (_, Err(e)) => {
                fails.push(format!("reference: {e}"));
                continue;
            }
        };
        for e in engines {
            if let Some(sol) = check_with(e, &m, reference, 1e-5, &options, &mut fails) {
                answers += 1;
                inside += usize::from(sol.objective > reference + 1e-6 * reference.abs().max(1.0));
            }
        }
    }
    finish(
        "60 random MIQPs at a 5 % gap",
        &fails,
        format!("{answers} answers, {inside} of them above the optimum (inside the gap)"),
    );
    assert!(
        inside > 0,
        "no answer inside the gap: the test shows nothing"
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

/// What enumeration says about a spoiled instance: `Infeasible` when every leaf is infeasible,
/// `Unbounded` when some leaf is unbounded (its point plus the ray), `Err` otherwise. A leaf
/// whose rows over the fixed binaries alone fail (a parity row) is infeasible by evaluation;
/// the others are solved by Clarabel and must be proven (not `AlmostInfeasible`).
fn enumerate_status(inst: &Instance) -> Result<Status, String> {
    let clarabel = solvers::Clarabel::new();
    let ints = inst.integral();
    let k = ints.len();
    assert!(k <= 12, "{}: {k} binaries", inst.name);
    let mut unbounded = false;
    for mask in 0u64..(1u64 << k) {
        let fix: Vec<f64> = (0..k).map(|b| ((mask >> b) & 1) as f64).collect();
        let mut point = vec![0.0; inst.n()];
        for (b, &j) in ints.iter().enumerate() {
            point[j] = fix[b];
        }
        let violated = inst.rows.iter().any(|(a, lo, hi)| {
            let v = a.eval(&point);
            a.coeffs.iter().all(|(j, _)| ints.contains(j)) && (v < lo - 1e-9 || v > hi + 1e-9)
        });
        if violated {
            continue;
        }
        let leaf = inst.model(Some(&fix)).map_err(|e| e.to_string())?;
        let sol = clarabel
            .solve(&leaf, &Options::default())
            .map_err(|e| format!("{}: leaf {mask:b}: {e}", inst.name))?;
        match sol.status {
            Status::Infeasible => {}
            Status::Unbounded => unbounded = true,
            other => return Err(format!("{}: leaf {mask:b}: Clarabel {other}", inst.name)),
        }
    }
    Ok(if unbounded {
        Status::Unbounded
    } else {
        Status::Infeasible
    })
}

/// 90 spoiled instances (30 each of MIQP, MISOCP, MILP; a third each integer-infeasible by a
/// parity row, box-infeasible, and unbounded by a free ray — see `random::flawed`). Every
/// backend must answer the status the construction gives (`Infeasible`, or `Unbounded` —
/// `InfeasibleOrUnbounded` is accepted there as honest but weaker and counted); for binary
/// instances enumeration (Clarabel leaves) must agree with the construction, and for MILPs
/// HiGHS and good_lp answer too. An `Unbounded` answer with a point must pass `Model::check`.
#[test]
fn random_infeasible_and_unbounded_instances_are_reported_honestly() {
    use random::Flaw;
    let bnb = solvers::BranchAndBound::new();
    let oa = solvers::OuterApproximation::new();
    let highs = solvers::Highs::new();
    let good = solvers::GoodLp::new();
    let mut fails = Vec::new();
    let mut weak = 0usize;
    let mut counts = [0usize; 3];
    let t0 = Instant::now();
    for i in 0..90u64 {
        let family = i % 3;
        let flaw = [Flaw::Parity, Flaw::Box, Flaw::Unbounded][((i / 3) % 3) as usize];
        let seed = 50_000 + i;
        let base = match family {
            0 => random::miqp(seed, 2 + (i % 3) as usize, 2 + (i % 5) as usize),
            1 => random::misocp(seed, 2 + (i % 3) as usize, 2 + (i % 4) as usize),
            _ => random::milp(
                seed,
                2 + (i % 3) as usize,
                1 + (i % 3) as usize,
                2 + (i % 4) as usize,
            ),
        };
        let inst = random::flawed(&base, flaw, seed ^ 0x5eed);
        let expected = match flaw {
            Flaw::Unbounded => Status::Unbounded,
            _ => Status::Infeasible,
        };
        counts[((i / 3) % 3) as usize] += 1;
        let m = match inst.model(None) {
            Ok(m) => m,
            Err(e) => {
                fails.push(format!("{}: model: {e}", inst.name));
                continue;
            }
        };
        if family != 2 {
            match enumerate_status(&inst) {
                Ok(s) if s == expected => {}
                Ok(s) => fails.push(format!("{}: enumeration says {s}", inst.name)),
                Err(e) => fails.push(format!("reference: {e}")),
            }
        }
        let mut engines: Vec<&dyn Solver> = vec![&bnb, &oa];
        if family == 2 {
            engines.push(&highs);
            engines.push(&good);
        }
        for e in engines {
            let sol = match e.solve(&m, &Options::default()) {
                Ok(s) => s,
                Err(err) => {
                    fails.push(format!("{} on {}: error {err}", e.name(), inst.name));
                    continue;
                }
            };
            let ok = sol.status == expected
                || (expected == Status::Unbounded && sol.status == Status::InfeasibleOrUnbounded);
            if !ok {
                fails.push(format!(
                    "{} on {}: {} (expected {expected})",
                    e.name(),
                    inst.name,
                    sol.status
                ));
            }
            if sol.status == Status::InfeasibleOrUnbounded {
                weak += 1;
            }
            if sol.status == Status::Infeasible && sol.has_point() {
                fails.push(format!(
                    "{} on {}: infeasible with a point",
                    e.name(),
                    inst.name
                ));
            }
            if sol.status == Status::Unbounded && sol.has_point() {
                let v = m.check(&sol, 1e-6);
                if !v.is_empty() {
                    fails.push(format!(
                        "{} on {}: point violates {v:?}",
                        e.name(),
                        inst.name
                    ));
                }
            }
        }
    }
    finish(
        "90 spoiled instances",
        &fails,
        format!(
            "{} parity, {} box, {} unbounded; {weak} answers infeasible-or-unbounded; {:.1}s",
            counts[0],
            counts[1],
            counts[2],
            t0.elapsed().as_secs_f64()
        ),
    );
}
