//! `reform/product.rs`: `w = a·b` with `a` binary → AND rows (`b` binary) or McCormick rows
//! (`b` bounded), exact because `a ∈ {0, 1}`.

use super::{bridge_text, name_and_pass, violations};
use modeling::{Model, Pass};

#[test]
fn binary_times_binary_is_three_and_rows() {
    let mut m = Model::new("and");
    let a = m.binary("a").unwrap();
    let b = m.binary("b").unwrap();
    m.add_product("w", a, b).unwrap();
    assert_eq!(
        bridge_text(&m),
        "  w (w, product): w = a * b  (binary x binary)
--
  0 w#and-a {w <product:and-a>}: -a + w <= 0
  1 w#and-b {w <product:and-b>}: -b + w <= 0
  2 w#and-ab {w <product:and-ab>}: -a - b + w >= -1
"
    );
    assert_eq!(name_and_pass(&m, "w"), ("product", Pass::Product));
    // [a, b, w]
    assert!(violations(&m, &[1.0, 1.0, 1.0]).is_empty());
    assert_eq!(
        violations(&m, &[1.0, 0.0, 1.0]),
        [("w".to_string(), "product", 1.0)]
    );
}

#[test]
fn binary_times_bounded_is_the_mccormick_envelope() {
    let mut m = Model::new("mccormick");
    let a = m.binary("a").unwrap();
    let b = m.continuous("b", -1.0, 3.0).unwrap();
    m.add_product("w", a, b).unwrap();
    // L = −1, U = 3: −a ≤ w ≤ 3a and b − 3(1 − a) ≤ w ≤ b + (1 − a).
    assert_eq!(
        bridge_text(&m),
        "  w (w, product): w = a * b  (binary x [-1, 3])
--
  0 w#mccormick-lower-a {w <product:mccormick-lower-a>}: a + w >= 0
  1 w#mccormick-upper-a {w <product:mccormick-upper-a>}: -3 a + w <= 0
  2 w#mccormick-upper-b {w <product:mccormick-upper-b>}: a - b + w <= 1
  3 w#mccormick-lower-b {w <product:mccormick-lower-b>}: -3 a - b + w >= -3
"
    );
    // [a, b, w]: w = a·b holds at a = 1, b = 2.5; w = 0.5 is off by 2.
    assert!(violations(&m, &[1.0, 2.5, 2.5]).is_empty());
    assert_eq!(
        violations(&m, &[1.0, 2.5, 0.5]),
        [("w".to_string(), "product", 2.0)]
    );
}
