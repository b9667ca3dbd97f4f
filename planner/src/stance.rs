//! A stance (one position per leg, in the robot's leg order) and the trunk position it implies.

/// The trunk position of a stance: its centroid in the plane (S7).
pub fn trunk_of(stance: &[[f64; 3]]) -> [f64; 2] {
    let n = stance.len().max(1) as f64;
    let (x, y) = stance
        .iter()
        .fold((0.0, 0.0), |(x, y), p| (x + p[0], y + p[1]));
    [x / n, y / n]
}
