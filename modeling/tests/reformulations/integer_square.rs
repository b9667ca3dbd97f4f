//! `reform/integer_square.rs`: `τ = e²` for an integer-valued `e ∈ [L, U]` → the secant rows
//! `τ ≥ (2k + 1)·e − k(k + 1)`, `k = L … U − 1`.

use super::{bridge_text, name_and_pass, violations};
use modeling::{Model, Pass};

#[test]
fn secants_through_the_integers() {
    let mut m = Model::new("square");
    let x = m.integer("x", 0.0, 3.0).unwrap();
    // e = x − 1 ∈ [−1, 2]: k = −1: τ ≥ −e, k = 0: τ ≥ e, k = 1: τ ≥ 3e − 2; τ ∈ [0, 4].
    let tau = m.add_integer_square("tau", x - 1.0, -1.0, 2.0).unwrap();
    m.minimize(tau).unwrap();
    assert_eq!(
        bridge_text(&m),
        "  tau (tau, integer-square): tau = (x - 1)^2 for integer values in [-1, 2]
--
  0 tau#secant[-1] {tau <integer-square:secant[-1]>}: x + tau >= 1
  1 tau#secant[0] {tau <integer-square:secant[0]>}: -x + tau >= -1
  2 tau#secant[1] {tau <integer-square:secant[1]>}: -3 x + tau >= -5
"
    );
    assert_eq!(
        name_and_pass(&m, "tau"),
        ("integer-square", Pass::IntegerSquare)
    );
    assert_eq!(m.var_data(tau).map(|d| (d.lo, d.hi)), Some((0.0, 4.0)));
    // [x, τ]: e = 2, τ = 4 holds; τ = 3 is short of e² by 1.
    assert!(violations(&m, &[3.0, 4.0]).is_empty());
    assert_eq!(
        violations(&m, &[3.0, 3.0]),
        [("tau".to_string(), "integer-square", 1.0)]
    );
}
