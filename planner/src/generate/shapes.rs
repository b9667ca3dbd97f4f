//! The shapes of generated terrain: axis-aligned and tilted rectangles, the convex hull of
//! points, the straight path, and the guard that every region can be built.

use crate::error::PlannerError;
use crate::scenario::region::Region;

/// An axis-aligned rectangle `[x0, x1] × [y0, y1]` at height `z`, counter-clockwise.
pub(crate) fn rect(x0: f64, x1: f64, y0: f64, y1: f64, z: f64) -> Vec<[f64; 3]> {
    vec![[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y1, z]]
}

/// A rectangle on the plane through `(xc, yc, zc)` with slopes `dz/dx = gx`, `dz/dy = gy`.
pub(crate) fn tilted_rect(
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
    (xc, yc, zc): (f64, f64, f64),
    gx: f64,
    gy: f64,
) -> Vec<[f64; 3]> {
    let z = |x: f64, y: f64| zc + gx * (x - xc) + gy * (y - yc);
    vec![
        [x0, y0, z(x0, y0)],
        [x1, y0, z(x1, y0)],
        [x1, y1, z(x1, y1)],
        [x0, y1, z(x0, y1)],
    ]
}

/// Convex hull of points in the plane, counter-clockwise, without collinear points (Andrew's
/// monotone chain).
pub(crate) fn convex_hull(points: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut p: Vec<[f64; 2]> = points.to_vec();
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut hull: Vec<[f64; 2]> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], q) <= 1e-12
            {
                hull.pop();
            }
            hull.push(q);
        }
        hull.pop();
    }
    hull
}

/// A straight path along +x at `y = 0`, yaw 0, from `x0` to `x1`, sampled every 5 mm.
pub(crate) fn straight_path(x0: f64, x1: f64) -> Vec<[f64; 3]> {
    let n = (((x1 - x0) / PATH_STEP).ceil() as usize).max(1);
    (0..=n)
        .map(|i| [x0 + (x1 - x0) * i as f64 / n as f64, 0.0, 0.0])
        .collect()
}

/// Spacing of path samples (m, or rad for a turn in place).
pub(crate) const PATH_STEP: f64 = 0.005;

/// Checks that `region`s can be built (a bug guard: families only make valid polygons).
pub(crate) fn check_regions(
    regions: &[(String, Vec<[f64; 3]>)],
) -> Result<Vec<Region>, PlannerError> {
    regions
        .iter()
        .map(|(n, v)| Region::new(n.clone(), v.clone(), None))
        .collect()
}
