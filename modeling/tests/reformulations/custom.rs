//! A reformulation written outside the crate — `t = |x|` for a bounded `x`, with one binary —
//! declared through `Model::add_reformulation` only: this file is the whole of it. It lowers,
//! dumps and checks like the built-in bridges, and its rows are exact: at every `x` of a grid
//! and either value of the binary, the rows admit exactly `t = |x|` when the binary has the
//! sign of `x`, and nothing when it has not.

use super::{bridge_text, name_and_pass, violations};
use modeling::{ModelError, Pass, Reformulation, RowBuilder, Var, VarKind, VarStore};

/// `t = |x|`, `x ∈ [L, U]`, `L < 0 < U`: `z = 1` means `x ≥ 0`.
///
/// Rows: `t ≥ x`, `t ≥ −x`, `t ≤ x + 2|L|(1 − z)`, `t ≤ −x + 2U z`, `x ≥ L(1 − z)`, `x ≤ U z`.
#[derive(Clone, Debug)]
struct Abs {
    x: Var,
    t: Var,
    z: Var,
}

impl Abs {
    fn declare(vars: &mut VarStore, name: &str, x: Var) -> modeling::Result<Abs> {
        vars.own(x, name)?;
        let (l, u) = vars.bounds(x);
        if !(l.is_finite() && u.is_finite() && l < 0.0 && u > 0.0) {
            return Err(ModelError::Lowering {
                form: "abs",
                message: format!("{name}: x needs finite bounds L < 0 < U"),
            });
        }
        let origin = Some(name.to_string());
        let t = vars.add(
            format!("{name}.t"),
            VarKind::Continuous,
            0.0,
            u.max(-l),
            origin.clone(),
        )?;
        let z = vars.add(format!("{name}.z"), VarKind::Binary, 0.0, 1.0, origin)?;
        Ok(Abs { x, t, z })
    }
}

impl Reformulation for Abs {
    fn name(&self) -> &'static str {
        "abs"
    }
    fn pass(&self) -> Pass {
        Pass::Other("abs")
    }
    fn lower(&self, vars: &VarStore, out: &mut RowBuilder<'_>) -> modeling::Result<()> {
        let (l, u) = vars.bounds(self.x);
        let (x, t, z) = (self.x.index(), self.t.index(), self.z.index());
        let (ninf, inf) = (f64::NEG_INFINITY, f64::INFINITY);
        out.row(vec![(t, 1.0), (x, -1.0)], 0.0, inf, "above-x");
        out.row(vec![(t, 1.0), (x, 1.0)], 0.0, inf, "above-minus-x");
        out.row(
            vec![(t, 1.0), (x, -1.0), (z, -2.0 * l)],
            ninf,
            -2.0 * l,
            "below-x",
        );
        out.row(
            vec![(t, 1.0), (x, 1.0), (z, -2.0 * u)],
            ninf,
            0.0,
            "below-minus-x",
        );
        out.row(vec![(x, 1.0), (z, l)], l, inf, "sign-up");
        out.row(vec![(x, 1.0), (z, -u)], ninf, 0.0, "sign-down");
        Ok(())
    }
    fn violation(&self, v: &[f64]) -> f64 {
        let get = |w: Var| v.get(w.index()).copied().unwrap_or(f64::NAN);
        let r = (get(self.t) - get(self.x).abs()).abs();
        if r.is_nan() {
            f64::INFINITY
        } else {
            r
        }
    }
    fn describe(&self, vars: &VarStore, _name: &str) -> String {
        format!("{} = |{}|", vars.name(self.t), vars.name(self.x))
    }
}

#[test]
fn a_reformulation_from_outside_the_crate_lowers_dumps_and_checks() {
    let mut m = modeling::Model::new("abs");
    let x = m.continuous("x", -2.0, 3.0).unwrap();
    let (_, abs) = m
        .add_reformulation("a", |vars, name| Abs::declare(vars, name, x))
        .unwrap();
    assert_eq!(
        bridge_text(&m),
        "  a (a, abs): a.t = |x|
--
  0 a#above-x {a <abs:above-x>}: -x + a.t >= 0
  1 a#above-minus-x {a <abs:above-minus-x>}: x + a.t >= 0
  2 a#below-x {a <abs:below-x>}: -x + a.t + 4 a.z <= 4
  3 a#below-minus-x {a <abs:below-minus-x>}: x + a.t - 6 a.z <= 0
  4 a#sign-up {a <abs:sign-up>}: x - 2 a.z >= -2
  5 a#sign-down {a <abs:sign-down>}: x - 3 a.z <= 0
"
    );
    assert_eq!(name_and_pass(&m, "a"), ("abs", Pass::Other("abs")));
    // [x, t, z]
    assert!(violations(&m, &[-1.5, 1.5, 0.0]).is_empty());
    assert_eq!(
        violations(&m, &[-1.5, 1.0, 0.0]),
        [("a".to_string(), "abs", 0.5)]
    );
    // Exact: the lowered rows, re-evaluated here, admit t = |x| with the right z, nothing else.
    let form = modeling::MilpForm::from_model(&m).unwrap();
    let holds = |p: &[f64]| {
        let mut act = vec![0.0; form.row_lo.len()];
        for (j, &pj) in p.iter().enumerate().take(form.num_cols()) {
            for k in form.a.col_ptr[j]..form.a.col_ptr[j + 1] {
                act[form.a.row_idx[k]] += form.a.values[k] * pj;
            }
        }
        let in_box = (0..p.len()).all(|j| p[j] >= form.col_lo[j] && p[j] <= form.col_hi[j]);
        in_box
            && act
                .iter()
                .enumerate()
                .all(|(i, &a)| a >= form.row_lo[i] - 1e-9 && a <= form.row_hi[i] + 1e-9)
    };
    for k in 0..=50 {
        let xv = -2.0 + 0.1 * k as f64;
        let right_z = if xv > 0.0 { 1.0 } else { 0.0 };
        for z in [0.0, 1.0] {
            for s in 0..=60 {
                let t = 0.05 * s as f64;
                let expect = z == right_z && (t - xv.abs()).abs() < 1e-9 || xv == 0.0 && t == 0.0;
                assert_eq!(holds(&[xv, t, z]), expect, "x {xv} t {t} z {z}");
            }
        }
    }
    assert_eq!(abs.x, x);
}

#[test]
fn a_failed_declaration_leaves_the_model_as_it_was() {
    let mut m = modeling::Model::new("abs");
    let x = m.continuous("x", 0.0, 3.0).unwrap();
    let before = m.dump();
    let e = m
        .add_reformulation("a", |vars, name| {
            // Creates a variable, then fails: the variable must be gone again.
            vars.add("a.junk".into(), VarKind::Continuous, 0.0, 1.0, None)?;
            Abs::declare(vars, name, x)
        })
        .unwrap_err();
    assert!(
        e.to_string().contains("a: x needs finite bounds L < 0 < U"),
        "{e}"
    );
    assert_eq!(m.dump(), before);
}
