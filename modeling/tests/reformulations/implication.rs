//! `reform/implication.rs`: `z = 1 ⇒ a·x ≤ b` (and `z = 0 ⇒ a·x ≥ b`) → big-M rows, M derived
//! one-sidedly from the bounds.

use super::{bridge_text, name_and_pass, violations};
use modeling::{Activation, LinExpr, Model, Pass};

fn model() -> Model {
    let mut m = Model::new("implication");
    let x = m.continuous("x", 0.0, 10.0).unwrap();
    let y = m.continuous("y", -5.0, 5.0).unwrap();
    let z = m.binary("z").unwrap();
    // max(x + y) = 15 over the box: M⁺ = 15 − 3 = 12, row x + y + 12 z ≤ 15.
    m.add_implication("cap", z, Activation::OnOne, (x + y).leq(3.0))
        .unwrap();
    // min(x − y) = −5: M⁻ = 1 − (−5) = 6, and active on z = 0: x − y + 6 z ≥ 1.
    m.add_implication(
        "floor",
        z,
        Activation::OnZero,
        (LinExpr::from(x) - y).geq(1.0),
    )
    .unwrap();
    m
}

#[test]
fn lowers_to_one_big_m_row_per_finite_side() {
    let m = model();
    assert_eq!(
        bridge_text(&m),
        "  cap (cap, implication): z = 1 => x + y <= 3  [derived M+=12]
  floor (floor, implication): z = 0 => x - y >= 1  [derived M-=6]
--
  0 cap {cap <implication:bigM-upper> M=12}: x + y + 12 z <= 15
  1 floor {floor <implication:bigM-lower> M=6}: x - y + 6 z >= 1
"
    );
    assert_eq!(name_and_pass(&m, "cap"), ("implication", Pass::Implication));
}

#[test]
fn a_range_gets_both_rows_and_an_explicit_m() {
    let mut m = Model::new("range");
    let x = m.continuous("x", 0.0, 4.0).unwrap();
    let z = m.binary("z").unwrap();
    m.add_implication_with_m("r", z, Activation::OnOne, x.in_range(1.0, 2.0), Some(9.0))
        .unwrap();
    assert_eq!(
        bridge_text(&m),
        "  r (r, implication): z = 1 => 1 <= x <= 2  [explicit M+=9 M-=9]
--
  0 r#bigM-upper {r <implication:bigM-upper> M=9}: x + 9 z <= 11
  1 r#bigM-lower {r <implication:bigM-lower> M=9}: x - 9 z >= -8
"
    );
}

#[test]
fn check_reads_the_implication_not_its_rows() {
    let m = model();
    // [x, y, z]
    assert!(violations(&m, &[4.0, -1.0, 1.0]).is_empty());
    // z = 1: x + y = 4 > 3 by 1.
    assert_eq!(
        violations(&m, &[4.0, 0.0, 1.0]),
        [("cap".to_string(), "implication", 1.0)]
    );
    // z = 0: cap is off (x + y = 18.5), floor needs x − y ≥ 1 (here 0.5); y = 9 is also 4
    // above its bound.
    assert_eq!(
        violations(&m, &[9.5, 9.0, 0.0]),
        [
            ("y".to_string(), "bound", 4.0),
            ("floor".to_string(), "implication", 0.5)
        ]
    );
}
