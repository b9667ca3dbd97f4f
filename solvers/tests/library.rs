//! Self-checks of the conformance problem library (`problems/mod.rs`), without any backend:
//! every known point is feasible in the original model (`Model::check_point`, tolerance 1e-9)
//! with the expected objective; every problem whose variables are all integral is solved by
//! exhaustive enumeration of its integer points (which also proves the integer-infeasible ones
//! infeasible); for the others, random feasible perturbations of the continuous variables around
//! the known point never improve on it (a local-optimality probe — local is global for the convex
//! subproblem at fixed integers); the unbounded problem carries a feasible witness far along its
//! improving ray; the tags agree with the models and every required class and feature is covered.

use crate::problems;

use modeling::{Activation, ConstraintKind, ObjectiveSense};
use problems::{library, random::Rng, Expect, Problem, Tag};

fn close(got: f64, want: f64, rel: f64) -> bool {
    (got - want).abs() <= rel * want.abs().max(1.0)
}

// ---------------------------------------------------------------------------------------------

/// Best objective over every integer point in the bounds (all variables integral), by the model's
/// sense; `None` when no point is feasible.
fn enumerate(p: &Problem) -> Option<f64> {
    let m = &p.model;
    let ranges: Vec<(i64, i64)> = m
        .vars()
        .map(|v| {
            let (lo, hi) = m.bounds(v);
            (lo as i64, hi as i64)
        })
        .collect();
    let total: i64 = ranges.iter().map(|(l, h)| h - l + 1).product();
    assert!(
        total <= 1_000_000,
        "{}: {total} points to enumerate",
        p.name
    );
    let s = if m.objective().sense == ObjectiveSense::Minimize {
        1.0
    } else {
        -1.0
    };
    let mut best: Option<f64> = None;
    let mut x: Vec<i64> = ranges.iter().map(|r| r.0).collect();
    loop {
        let xf: Vec<f64> = x.iter().map(|&v| v as f64).collect();
        if m.check_point(&xf, 1e-9).is_empty() {
            let f = m.objective_value(&xf);
            let better = match best {
                None => true,
                Some(b) => s * f < s * b,
            };
            if better {
                best = Some(f);
            }
        }
        let mut k = 0;
        loop {
            if k == x.len() {
                return best;
            }
            if x[k] < ranges[k].1 {
                x[k] += 1;
                break;
            }
            x[k] = ranges[k].0;
            k += 1;
        }
    }
}

/// Random feasible perturbations of the continuous variables around the known point never beat
/// the expected optimum (a local-optimality probe; for a convex subproblem local is global).
/// Returns the number of feasible perturbations tried.
fn probe_locally(p: &Problem, x: &[f64], want: f64, rng: &mut Rng) -> usize {
    let m = &p.model;
    let cont: Vec<usize> = m
        .vars()
        .filter(|&v| m.var_data(v).is_some_and(|d| !d.kind.is_integral()))
        .map(|v| v.index())
        .collect();
    let s = if m.objective().sense == ObjectiveSense::Minimize {
        1.0
    } else {
        -1.0
    };
    let mut feasible = 0;
    for step in [1e-4, 1e-3, 1e-2, 1e-1, 1.0] {
        for _ in 0..400 {
            let mut y = x.to_vec();
            for &j in &cont {
                y[j] += step * rng.uniform(-1.0, 1.0);
            }
            if m.check_point(&y, 1e-12).is_empty() {
                feasible += 1;
                let f = m.objective_value(&y);
                assert!(
                    s * f >= s * want - 1e-9 * want.abs().max(1.0),
                    "{}: the perturbed point {y:?} has objective {f}, better than the expected {want}",
                    p.name
                );
            }
        }
    }
    feasible
}

#[test]
fn library_is_consistent() {
    let lib = library();
    assert!(lib.len() >= 25, "only {} problems", lib.len());
    let mut names: Vec<&str> = lib.iter().map(|p| p.name).collect();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), lib.len(), "duplicate problem names");

    let mut rng = Rng::new(7);
    for p in &lib {
        let m = &p.model;
        assert_eq!(m.name(), p.name, "model name");
        assert!(
            p.has(Tag::of_class(m.class())),
            "{}: class {} is not among its tags {:?}",
            p.name,
            m.class(),
            p.tags
        );
        let classes = [
            Tag::Lp,
            Tag::Milp,
            Tag::Qp,
            Tag::Miqp,
            Tag::Socp,
            Tag::Misocp,
        ];
        assert_eq!(
            p.tags.iter().filter(|t| classes.contains(t)).count(),
            1,
            "{}: exactly one class tag",
            p.name
        );
        assert_eq!(
            p.has(Tag::Maximize),
            m.objective().sense == ObjectiveSense::Maximize,
            "{}: Maximize tag",
            p.name
        );
        assert_eq!(
            p.has(Tag::Infeasible),
            p.expect == Expect::Infeasible,
            "{}",
            p.name
        );
        assert_eq!(
            p.has(Tag::Unbounded),
            p.expect == Expect::Unbounded,
            "{}",
            p.name
        );
        let kinds = |f: fn(&ConstraintKind) -> bool| m.constraints().iter().any(|c| f(&c.kind));
        assert_eq!(
            p.has(Tag::Implication),
            kinds(|k| matches!(k, ConstraintKind::Implication(_))),
            "{}: Implication tag",
            p.name
        );
        assert_eq!(
            p.has(Tag::Segment),
            kinds(|k| matches!(k, ConstraintKind::Segment(_))),
            "{}: Segment tag",
            p.name
        );
        assert_eq!(
            p.has(Tag::Product),
            kinds(|k| matches!(k, ConstraintKind::Product(_))),
            "{}: Product tag",
            p.name
        );
        assert_eq!(
            p.has(Tag::RotatedSoc),
            kinds(|k| matches!(
                k,
                ConstraintKind::Cone(modeling::Cone::RotatedSecondOrder { .. })
            )),
            "{}: RotatedSoc tag",
            p.name
        );
        let fixed = m.vars().any(|v| {
            let (lo, hi) = m.bounds(v);
            lo == hi
        });
        assert_eq!(p.has(Tag::Degenerate), fixed, "{}: Degenerate tag", p.name);
        let general = m.vars().any(|v| {
            m.var_data(v)
                .is_some_and(|d| d.kind == modeling::VarKind::Integer)
        });
        assert_eq!(
            p.has(Tag::GeneralInteger),
            general,
            "{}: GeneralInteger tag",
            p.name
        );

        match p.expect {
            Expect::Optimal(want) => {
                let x = p
                    .point_values()
                    .unwrap_or_else(|| panic!("{}: the known point is incomplete", p.name));
                let v = m.check_point(&x, 1e-9);
                assert!(v.is_empty(), "{}: known point infeasible: {v:?}", p.name);
                let f = m.objective_value(&x);
                assert!(
                    close(f, want, 1e-9),
                    "{}: known point has objective {f}, expected {want}",
                    p.name
                );
                for u in &p.unique {
                    assert!(p.point.iter().any(|(n, _)| n == u), "{}: {u}", p.name);
                }
                if p.all_integral() {
                    let best = enumerate(p);
                    assert!(
                        best.is_some_and(|b| close(b, want, 1e-9)),
                        "{}: enumeration gives {best:?}, expected {want}",
                        p.name
                    );
                } else {
                    probe_locally(p, &x, want, &mut rng);
                }
            }
            Expect::Infeasible => {
                if p.all_integral() {
                    assert_eq!(enumerate(p), None, "{}: enumeration found a point", p.name);
                }
            }
            Expect::Unbounded => {
                // The witness is a feasible point far along an improving ray.
                let x = p
                    .point_values()
                    .unwrap_or_else(|| panic!("{}: an unbounded problem needs a witness", p.name));
                assert!(
                    m.check_point(&x, 1e-9).is_empty(),
                    "{}: witness infeasible",
                    p.name
                );
                let f = m.objective_value(&x);
                let s = if m.objective().sense == ObjectiveSense::Minimize {
                    1.0
                } else {
                    -1.0
                };
                assert!(s * f < -1e6, "{}: witness objective {f} is not far", p.name);
            }
        }
    }

    // Coverage of classes and features.
    for t in [
        Tag::Lp,
        Tag::Milp,
        Tag::Qp,
        Tag::Miqp,
        Tag::Socp,
        Tag::Misocp,
        Tag::Infeasible,
        Tag::Unbounded,
        Tag::Implication,
        Tag::Segment,
        Tag::Product,
        Tag::GeneralInteger,
        Tag::EqualityHeavy,
        Tag::Degenerate,
        Tag::Maximize,
        Tag::RotatedSoc,
    ] {
        assert!(lib.iter().any(|p| p.has(t)), "no problem tagged {t:?}");
    }
    let has = |f: &dyn Fn(&Problem) -> bool| lib.iter().any(f);
    assert!(has(&|p| p.has(Tag::Lp) && p.has(Tag::Infeasible)));
    assert!(has(&|p| p.has(Tag::Milp) && p.has(Tag::Infeasible)));
    assert!(has(&|p| p.has(Tag::Lp) && p.has(Tag::Unbounded)));
    // Implications active on 1, on 0, and with an equality.
    let imps: Vec<&modeling::Implication> = lib
        .iter()
        .flat_map(|p| p.model.constraints().iter())
        .filter_map(|c| match &c.kind {
            ConstraintKind::Implication(i) => Some(i),
            _ => None,
        })
        .collect();
    assert!(imps.iter().any(|i| i.activation == Activation::OnOne));
    assert!(imps.iter().any(|i| i.activation == Activation::OnZero));
    assert!(imps.iter().any(|i| i.constraint.lo == i.constraint.hi));
    // Products: binary × binary and binary × bounded continuous.
    let prods: Vec<&modeling::Product> = lib
        .iter()
        .flat_map(|p| p.model.constraints().iter())
        .filter_map(|c| match &c.kind {
            ConstraintKind::Product(x) => Some(x),
            _ => None,
        })
        .collect();
    assert!(prods.iter().any(|x| x.b_bounds.is_none()));
    assert!(prods.iter().any(|x| x.b_bounds.is_some()));
    // Segment selection: both formulations, pairwise the same optimum.
    for (a, b) in [
        ("milp_segment_bigm", "milp_segment_convex"),
        ("miqp_segment_bigm", "miqp_segment_convex"),
    ] {
        let find = |n: &str| lib.iter().find(|p| p.name == n).map(|p| p.expect);
        assert_eq!(find(a), find(b));
        assert!(find(a).is_some());
    }
}
