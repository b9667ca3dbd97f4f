//! `reform/segment.rs`: `y = f(x)` for a piecewise-linear `f` → one binary per segment and big-M
//! rows, or the convex combination of the breakpoints (SOS2 through the same binaries).

use super::{bridge_text, name_and_pass, violations};
use modeling::{Model, Pass, Segment, SegmentFormulation};

/// `f(x) = x` on [0, 1], `2x − 1` on [1, 2]; `x` and `y` free (the selection bounds them).
fn model(formulation: SegmentFormulation) -> Model {
    let mut m = Model::new("segment");
    let x = m.continuous("x", f64::NEG_INFINITY, f64::INFINITY).unwrap();
    let y = m.continuous("y", f64::NEG_INFINITY, f64::INFINITY).unwrap();
    let pieces = [
        Segment::new(0.0, 1.0, 1.0, 0.0),
        Segment::new(1.0, 2.0, 2.0, -1.0),
    ];
    m.add_segment_selection("f", x, y, &pieces, formulation)
        .unwrap();
    m
}

#[test]
fn big_m_rows_use_the_domain_the_selection_implies() {
    let m = model(SegmentFormulation::BigM);
    // x ∈ [0, 2], y ∈ [0, 3] from the segments. Segment 0: x ≤ 1 + M(1 − s0) with
    // M = 2 − 1 = 1; y − x = 0 with M⁺ = max(y − x) = 3 − 0 = 3, M⁻ = 0 − min(y − x) = 2.
    assert_eq!(
        bridge_text(&m),
        "  f (f, segment): y = f(x) by big-M, 2 segment(s)
      f.s[0]: x in [0, 1] => y = x
      f.s[1]: x in [1, 2] => y = 2 x - 1
--
  0 f#select-one {f <segment:select-one>}: f.s[0] + f.s[1] = 1
  1 f#domain {f <segment:domain>}: 0 <= x <= 2
  2 f[0]#x-bigM-upper {f[0] <segment:x-bigM-upper> M=1}: x + f.s[0] <= 2
  3 f[0]#x-bigM-lower {f[0] <segment:x-bigM-lower> M=0}: x >= 0
  4 f[0]#y-bigM-upper {f[0] <segment:y-bigM-upper> M=3}: -x + y + 3 f.s[0] <= 3
  5 f[0]#y-bigM-lower {f[0] <segment:y-bigM-lower> M=2}: -x + y - 2 f.s[0] >= -2
  6 f[1]#x-bigM-upper {f[1] <segment:x-bigM-upper> M=0}: x <= 2
  7 f[1]#x-bigM-lower {f[1] <segment:x-bigM-lower> M=1}: x - f.s[1] >= 0
  8 f[1]#y-bigM-upper {f[1] <segment:y-bigM-upper> M=4}: -2 x + y + 4 f.s[1] <= 3
  9 f[1]#y-bigM-lower {f[1] <segment:y-bigM-lower> M=3}: -2 x + y - 3 f.s[1] >= -4
"
    );
    assert_eq!(name_and_pass(&m, "f"), ("segment", Pass::Segment));
}

#[test]
fn convex_combination_rows_weight_the_breakpoints() {
    let m = model(SegmentFormulation::ConvexCombination);
    // Breakpoints 0, 1, 2 with f = 0, 1, 3; w_i ≤ s_{i−1} + s_i.
    assert_eq!(
        bridge_text(&m),
        "  f (f, segment): y = f(x) by convex-combination, 2 segment(s)
      f.s[0]: x in [0, 1] => y = x
      f.s[1]: x in [1, 2] => y = 2 x - 1
--
  0 f#select-one {f <segment:select-one>}: f.s[0] + f.s[1] = 1
  1 f#weights-sum {f <segment:weights-sum>}: f.w[0] + f.w[1] + f.w[2] = 1
  2 f#weights-x {f <segment:weights-x>}: x - f.w[1] - 2 f.w[2] = 0
  3 f#weights-y {f <segment:weights-y>}: y - f.w[1] - 3 f.w[2] = 0
  4 f[0] {f[0] <segment:adjacent>}: -f.s[0] + f.w[0] <= 0
  5 f[1] {f[1] <segment:adjacent>}: -f.s[0] - f.s[1] + f.w[1] <= 0
  6 f[2] {f[2] <segment:adjacent>}: -f.s[1] + f.w[2] <= 0
"
    );
}

#[test]
fn check_reads_the_function_not_its_rows() {
    let m = model(SegmentFormulation::BigM);
    // [x, y, s0, s1]: x = 1.5 on segment 1, y = 2.
    assert!(violations(&m, &[1.5, 2.0, 0.0, 1.0]).is_empty());
    // y off the line by 0.25.
    assert_eq!(
        violations(&m, &[1.5, 2.25, 0.0, 1.0]),
        [("f".to_string(), "segment", 0.25)]
    );
    // The wrong segment chosen: x = 1.5 is outside [0, 1] by 0.5 (and y = 2 ≠ 1.5).
    assert_eq!(
        violations(&m, &[1.5, 2.0, 1.0, 0.0]),
        [("f".to_string(), "segment", 0.5)]
    );
}
