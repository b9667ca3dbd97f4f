//! Presolve tests: hand-made big-M rows, infeasibility proofs, node propagation, and a seeded
//! property test that presolve never cuts off a feasible point of random small models.

use super::*;
use modeling::{lower, Activation, LinExpr, Model, Var};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};

/// Is `x` feasible for the rows and bounds of `l` within `tol` (absolute, scaled by 1 + |side|)?
fn feasible(l: &Lowered, x: &[f64], tol: f64) -> bool {
    for (c, &v) in l.columns.iter().zip(x) {
        if v < c.lo - tol * (1.0 + c.lo.abs()) || v > c.hi + tol * (1.0 + c.hi.abs()) {
            return false;
        }
    }
    l.rows.iter().all(|r| {
        let a: f64 = r.coeffs.iter().map(|&(j, c)| c * x[j]).sum();
        let lo_ok = !r.lo.is_finite() || a >= r.lo - tol * (1.0 + r.lo.abs());
        let hi_ok = !r.hi.is_finite() || a <= r.hi + tol * (1.0 + r.hi.abs());
        lo_ok && hi_ok
    })
}

fn coef(l: &Lowered, row: usize, col: usize) -> f64 {
    l.rows[row]
        .coeffs
        .iter()
        .find(|&&(j, _)| j == col)
        .map(|&(_, a)| a)
        .unwrap_or(0.0)
}

/// `z = 1 ⇒ x ≤ 2` with x ∈ [0, 10] gives `x + 8 z ≤ 10`; once `x ≤ 5` is propagated from
/// another row, the M shrinks to 3: `x + 3 z ≤ 5`.
#[test]
fn big_m_shrinks_to_the_propagated_bound() {
    let mut m = Model::new("bigm");
    let x = m.continuous("x", 0.0, 10.0).unwrap();
    let y = m.continuous("y", 1.0, 4.0).unwrap();
    let z = m.binary("z").unwrap();
    m.add_constraint("cap", (LinExpr::from(x) - y).leq(1.0))
        .unwrap();
    m.add_implication("imp", z, Activation::OnOne, LinExpr::from(x).leq(2.0))
        .unwrap();
    let mut l = lower(&m).unwrap();
    assert_eq!(l.rows[1].origin.big_m, Some(8.0));
    assert_eq!(coef(&l, 1, z.index()), 8.0);
    let rep = presolve(&mut l, &PresolveSettings::default()).unwrap();
    assert!((l.columns[x.index()].hi - 5.0).abs() < 1e-6);
    let imp = l
        .rows
        .iter()
        .position(|r| r.origin.source == "imp")
        .unwrap();
    let mz = coef(&l, imp, z.index());
    assert!((mz - 3.0).abs() < 1e-6, "M = {mz}");
    assert!(
        (l.rows[imp].hi - 5.0).abs() < 1e-6,
        "rhs {}",
        l.rows[imp].hi
    );
    assert!((l.rows[imp].origin.big_m.unwrap() - 3.0).abs() < 1e-6);
    assert_eq!(rep.coefficients_tightened, 1);
    assert!(rep.bounds_tightened >= 1);
}

/// Activation on zero and a `≥` implication: `z = 0 ⇒ x ≥ 6` with x ∈ [0, 10] and `x ≥ 4` from
/// another row: the row `x − 6 ≥ −6 z` (M = 6) becomes `x + 2 z ≥ 6` (M = 2).
#[test]
fn big_m_of_a_lower_row_shrinks() {
    let mut m = Model::new("bigm-lower");
    let x = m.continuous("x", 0.0, 10.0).unwrap();
    let w = m.continuous("w", 0.0, 1.0).unwrap();
    let z = m.binary("z").unwrap();
    m.add_constraint("floor", (LinExpr::from(x) + w).geq(5.0))
        .unwrap();
    m.add_implication("imp", z, Activation::OnZero, LinExpr::from(x).geq(6.0))
        .unwrap();
    let mut l = lower(&m).unwrap();
    let before = l.clone();
    presolve(&mut l, &PresolveSettings::default()).unwrap();
    assert!((l.columns[x.index()].lo - 4.0).abs() < 1e-6);
    let imp = l
        .rows
        .iter()
        .position(|r| r.origin.source == "imp")
        .unwrap();
    let mz = coef(&l, imp, z.index());
    assert!((mz - 2.0).abs() < 1e-6, "M = {mz}");
    assert!((l.rows[imp].lo - 6.0).abs() < 1e-6);
    // Same integer points: z = 0 forces x ≥ 6, z = 1 leaves x free in [4, 10].
    for (xv, zv) in [(6.0, 0.0), (5.9, 0.0), (4.0, 1.0), (10.0, 1.0), (10.0, 0.0)] {
        let p = vec![xv, 1.0, zv];
        assert_eq!(feasible(&before, &p, 1e-9), feasible(&l, &p, 1e-9), "{p:?}");
    }
}

#[test]
fn a_row_that_cannot_be_met_is_infeasible_and_named() {
    let mut m = Model::new("inf");
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    let y = m.integer("y", 0.0, 3.0).unwrap();
    m.add_constraint("too-much", (LinExpr::from(x) + 2.0 * y).geq(7.5))
        .unwrap();
    let mut l = lower(&m).unwrap();
    let err = presolve(&mut l, &PresolveSettings::default()).unwrap_err();
    assert!(err.reason.contains("too-much"), "{}", err.reason);
}

#[test]
fn integer_rounding_proves_infeasibility() {
    // 2y = 3 with y integer: y ∈ [1.5, 1.5] rounds to an empty domain.
    let mut m = Model::new("parity");
    let y = m.integer("y", -10.0, 10.0).unwrap();
    m.add_constraint("odd", (2.0 * y).equals(3.0)).unwrap();
    let mut l = lower(&m).unwrap();
    let err = presolve(&mut l, &PresolveSettings::default()).unwrap_err();
    assert!(err.reason.contains('y'), "{}", err.reason);
}

#[test]
fn probing_fixes_a_binary_whose_one_side_is_infeasible() {
    // z = 1 ⇒ x ≤ 1 and z = 1 ⇒ y ≤ 1, but x + y ≥ 3: z must be 0 (no single row shows it).
    let mut m = Model::new("probe");
    let x = m.continuous("x", 0.0, 5.0).unwrap();
    let y = m.continuous("y", 0.0, 5.0).unwrap();
    let z = m.binary("z").unwrap();
    m.add_constraint("sum", (LinExpr::from(x) + y).geq(3.0))
        .unwrap();
    m.add_implication("ix", z, Activation::OnOne, LinExpr::from(x).leq(1.0))
        .unwrap();
    m.add_implication("iy", z, Activation::OnOne, LinExpr::from(y).leq(1.0))
        .unwrap();
    let mut l = lower(&m).unwrap();
    let mut no_probe = l.clone();
    let s = PresolveSettings {
        probing: false,
        ..PresolveSettings::default()
    };
    let r0 = presolve(&mut no_probe, &s).unwrap();
    assert_eq!(r0.binaries_fixed, 0);
    let r = presolve(&mut l, &PresolveSettings::default()).unwrap();
    assert_eq!(r.binaries_fixed, 1);
    assert_eq!(l.columns[z.index()].hi, 0.0);
}

#[test]
fn redundant_rows_are_removed() {
    let mut m = Model::new("red");
    let x = m.continuous("x", 0.0, 1.0).unwrap();
    let y = m.continuous("y", 0.0, 1.0).unwrap();
    m.add_constraint("loose", (LinExpr::from(x) + y).leq(5.0))
        .unwrap();
    m.add_constraint("tight", (LinExpr::from(x) - y).leq(0.5))
        .unwrap();
    let mut l = lower(&m).unwrap();
    let r = presolve(&mut l, &PresolveSettings::default()).unwrap();
    assert_eq!(r.rows_redundant, 1);
    assert_eq!(l.rows.len(), 1);
    assert_eq!(l.rows[0].origin.source, "tight");
}

#[test]
fn node_propagation_prunes_before_any_relaxation() {
    // Σ x_i ≤ 1 over binaries (select one) and x_0 = 1 at a node forces the others to 0;
    // fixing x_0 = x_1 = 1 is infeasible.
    let mut m = Model::new("node");
    let xs = m.binary_vec("x", 4).unwrap();
    m.add_constraint("one", modeling::sum(xs.iter().copied()).leq(1.0))
        .unwrap();
    let l = lower(&m).unwrap();
    let p = Propagator::new(&l);
    let (mut lo, mut hi) = (vec![0.0; 4], vec![1.0; 4]);
    lo[0] = 1.0;
    let t = p.propagate(&mut lo, &mut hi, &[0]).unwrap();
    assert_eq!(t, 3);
    assert_eq!(hi, vec![1.0, 0.0, 0.0, 0.0]);
    let (mut lo, mut hi) = (vec![0.0; 4], vec![1.0; 4]);
    lo[0] = 1.0;
    lo[1] = 1.0;
    let err = p.propagate(&mut lo, &mut hi, &[0, 1]).unwrap_err();
    assert!(err.reason.contains("one"), "{}", err.reason);
    // Bad input is an error, not a panic.
    assert!(p.propagate(&mut [0.0], &mut [1.0], &[0]).is_err());
}

#[test]
fn chained_bounds_converge_within_the_round_limit() {
    // x ≤ y/2 + 1, y ≤ x/2 + 1 on [0, 100]: the fixpoint is x = y = 2; rounds and work are
    // limited, and every derived bound stays valid.
    let mut m = Model::new("chain");
    let x = m.continuous("x", 0.0, 100.0).unwrap();
    let y = m.continuous("y", 0.0, 100.0).unwrap();
    m.add_constraint("a", (LinExpr::from(x) - 0.5 * y).leq(1.0))
        .unwrap();
    m.add_constraint("b", (LinExpr::from(y) - 0.5 * x).leq(1.0))
        .unwrap();
    let mut l = lower(&m).unwrap();
    let r = presolve(&mut l, &PresolveSettings::default()).unwrap();
    assert!(r.rounds <= 10);
    assert!(l.columns[0].hi >= 2.0 && l.columns[0].hi < 100.0);
    assert!(feasible(&l, &[2.0, 2.0], 1e-9));
}

// ---------------------------------------------------------------------------------------------
// Property test: no feasible point is cut off.

#[derive(Clone, Debug)]
struct Spec {
    nb: usize,
    ni: usize,
    nc: usize,
    rows: Vec<(Vec<i32>, u8, i32)>,
    imps: Vec<(usize, Vec<i32>, u8, i32, bool)>,
}

fn spec() -> impl Strategy<Value = Spec> {
    (1usize..=4, 0usize..=2, 0usize..=2).prop_flat_map(|(nb, ni, nc)| {
        let n = nb + ni + nc;
        let row = (prop::collection::vec(-3i32..=3, n), 0u8..3, -4i32..=6);
        let imp = (
            0..nb,
            prop::collection::vec(-2i32..=2, n),
            0u8..3,
            -3i32..=4,
            any::<bool>(),
        );
        (
            Just(nb),
            Just(ni),
            Just(nc),
            prop::collection::vec(row, 1..=4),
            prop::collection::vec(imp, 0..=3),
        )
            .prop_map(|(nb, ni, nc, rows, imps)| Spec {
                nb,
                ni,
                nc,
                rows,
                imps,
            })
    })
}

fn lin(vars: &[Var], c: &[i32], skip: Option<usize>) -> LinExpr {
    LinExpr::from_terms(
        vars.iter()
            .zip(c)
            .enumerate()
            .filter(|(k, (_, &a))| a != 0 && Some(*k) != skip)
            .map(|(_, (&v, &a))| (v, a as f64)),
    )
}

fn build(s: &Spec) -> Option<Model> {
    let mut m = Model::new("random");
    let mut vars = Vec::new();
    for k in 0..s.nb {
        vars.push(m.binary(format!("b{k}")).ok()?);
    }
    for k in 0..s.ni {
        vars.push(m.integer(format!("i{k}"), -2.0, 3.0).ok()?);
    }
    for k in 0..s.nc {
        vars.push(m.continuous(format!("c{k}"), -1.0, 2.0).ok()?);
    }
    let sense = |e: LinExpr, k: u8, r: f64| match k {
        0 => e.leq(r),
        1 => e.geq(r),
        _ => e.in_range(r - 1.0, r + 1.5),
    };
    for (k, (c, sn, rhs)) in s.rows.iter().enumerate() {
        m.add_constraint(
            format!("r{k}"),
            sense(lin(&vars, c, None), *sn, *rhs as f64),
        )
        .ok()?;
    }
    for (k, (ind, c, sn, rhs, on_one)) in s.imps.iter().enumerate() {
        let e = lin(&vars, c, Some(*ind));
        if e.is_empty() {
            continue;
        }
        let act = if *on_one {
            Activation::OnOne
        } else {
            Activation::OnZero
        };
        m.add_implication(
            format!("imp{k}"),
            vars[*ind],
            act,
            sense(e, *sn, *rhs as f64 / 2.0),
        )
        .ok()?;
    }
    Some(m)
}

/// All grid points: binaries {0,1}, integers {-2..3}, continuous {-1, -0.5, …, 2}.
fn grid(s: &Spec) -> Vec<Vec<f64>> {
    let mut axes: Vec<Vec<f64>> = Vec::new();
    axes.extend((0..s.nb).map(|_| vec![0.0, 1.0]));
    axes.extend((0..s.ni).map(|_| (-2..=3).map(f64::from).collect()));
    axes.extend((0..s.nc).map(|_| (0..=6).map(|k| -1.0 + 0.5 * k as f64).collect()));
    let mut pts = vec![Vec::new()];
    for ax in axes {
        pts = pts
            .into_iter()
            .flat_map(|p| {
                ax.iter().map(move |&v| {
                    let mut q = p.clone();
                    q.push(v);
                    q
                })
            })
            .collect();
    }
    pts
}

proptest! {
    #![proptest_config(Config {
        cases: 200,
        rng_seed: RngSeed::Fixed(20240613),
        failure_persistence: None,
        ..Config::default()
    })]

    #[test]
    fn presolve_never_cuts_off_a_feasible_point(s in spec()) {
        let Some(model) = build(&s) else { return Ok(()); };
        let Ok(before) = lower(&model) else { return Ok(()); };
        let feasible_pts: Vec<Vec<f64>> =
            grid(&s).into_iter().filter(|p| feasible(&before, p, 1e-9)).collect();
        let mut after = before.clone();
        match presolve(&mut after, &PresolveSettings::default()) {
            Err(e) => prop_assert!(feasible_pts.is_empty(),
                "presolve said infeasible ({}) but {:?} is feasible", e.reason, feasible_pts[0]),
            Ok(_) => {
                for p in &feasible_pts {
                    prop_assert!(feasible(&after, p, 1e-7), "point {:?} cut off", p);
                }
                // Node propagation after fixing the first binary keeps the points with that value.
                let prop = Propagator::new(&after);
                for v in [0.0, 1.0] {
                    let mut lo: Vec<f64> = after.columns.iter().map(|c| c.lo).collect();
                    let mut hi: Vec<f64> = after.columns.iter().map(|c| c.hi).collect();
                    if lo[0] > v || hi[0] < v { continue; }
                    lo[0] = v;
                    hi[0] = v;
                    let keep: Vec<&Vec<f64>> = feasible_pts.iter().filter(|p| p[0] == v).collect();
                    match prop.propagate_rounds(&mut lo, &mut hi, &[0], 3) {
                        Err(e) => prop_assert!(keep.is_empty(), "node pruned ({}) but {:?} feasible", e.reason, keep[0]),
                        Ok(_) => for p in keep {
                            for j in 0..p.len() {
                                prop_assert!(p[j] >= lo[j] - 1e-7 && p[j] <= hi[j] + 1e-7,
                                    "node bounds cut off {:?} at column {}", p, j);
                            }
                        }
                    }
                }
            }
        }
    }
}
