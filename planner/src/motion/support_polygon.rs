//! The parts of the support-polygon ZMP baseline (`zmp_support.rs`): `height_band` and
//! `zmp_support` (the ZMP inside the shrunken support polygon of every sample, eq. 2 of the paper),
//! and the polygon's rows.

use super::context::{MotionContext, MotionPart};
use super::dynamics;
use crate::error::PlannerError;

/// Points closer than this (m) are one point of the support polygon.
const SAME_POINT: f64 = 1e-9;

/// The CoM kept within `motion.com_ellipsoid[2]` of its nominal height and free in xy: the
/// `ellipsoid` part of the support-polygon list (a traditional ZMP planner constrains only the
/// ZMP).
pub struct HeightBandPart;

impl MotionPart for HeightBandPart {
    fn name(&self) -> &str {
        "ellipsoid"
    }
    fn declare(&self, cx: &mut MotionContext) -> Result<(), PlannerError> {
        let ac = cx.scenario.motion().com_ellipsoid;
        let band = [f64::INFINITY, f64::INFINITY, ac[2]];
        let com = cx.com_vars()?;
        dynamics::declare_ellipsoids(&mut cx.model, cx.schedule, &com, band)?;
        Ok(())
    }
}

/// `z_k ∈ shrink(conv{f_xy : f ∈ stance_k}, δ_k)` per sample (module docs), `z_k` of
/// [`MotionContext::zmp`]; `δ` is `motion.zmp_support_margin` unless `margin` overrides it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ZmpSupportPart {
    /// The margin `δ` (m) instead of `motion.zmp_support_margin` (still capped per sample).
    pub margin: Option<f64>,
}

impl MotionPart for ZmpSupportPart {
    fn name(&self) -> &str {
        "zmp_support"
    }
    fn sample_rows(&self, cx: &mut MotionContext, k: usize) -> Result<(), PlannerError> {
        let margin = self
            .margin
            .unwrap_or(cx.scenario.motion().zmp_support_margin);
        let z = cx.zmp(k)?;
        let feet: Vec<[f64; 2]> = cx.schedule.samples[k]
            .contacts
            .iter()
            .map(|c| [c.position.x, c.position.y])
            .collect();
        for (i, row) in support_rows(&feet, margin).into_iter().enumerate() {
            let e = row.a[0] * z[0].clone() + row.a[1] * z[1].clone();
            let name = format!("support[{k},{i}]");
            if row.lo == row.hi {
                cx.model.add_constraint(name, e.equals(row.lo))?;
            } else if row.hi.is_finite() {
                cx.model.add_constraint(name, e.in_range(row.lo, row.hi))?;
            } else {
                cx.model.add_constraint(name, e.geq(row.lo))?;
            }
        }
        Ok(())
    }
}

/// One row `lo ≤ a·z ≤ hi` of the shrunk support set.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct SupportRow {
    pub a: [f64; 2],
    pub lo: f64,
    pub hi: f64,
}

/// The rows of the support polygon of `feet` (xy) shrunk by `margin`, capped so the set is never
/// empty (module docs).
pub(crate) fn support_rows(feet: &[[f64; 2]], margin: f64) -> Vec<SupportRow> {
    let hull = convex_hull(feet);
    match hull.len() {
        0 => Vec::new(),
        1 => vec![
            SupportRow {
                a: [1.0, 0.0],
                lo: hull[0][0],
                hi: hull[0][0],
            },
            SupportRow {
                a: [0.0, 1.0],
                lo: hull[0][1],
                hi: hull[0][1],
            },
        ],
        2 => {
            let (a, b) = (hull[0], hull[1]);
            let d = [b[0] - a[0], b[1] - a[1]];
            let len = d[0].hypot(d[1]);
            let u = [d[0] / len, d[1] / len];
            let v = [-u[1], u[0]];
            let delta = margin.min(len / 4.0);
            let ua = u[0] * a[0] + u[1] * a[1];
            let va = v[0] * a[0] + v[1] * a[1];
            vec![
                SupportRow {
                    a: v,
                    lo: va,
                    hi: va,
                },
                SupportRow {
                    a: u,
                    lo: ua + delta,
                    hi: ua + len - delta,
                },
            ]
        }
        n => {
            let c = hull
                .iter()
                .fold([0.0, 0.0], |s, p| [s[0] + p[0], s[1] + p[1]]);
            let c = [c[0] / n as f64, c[1] / n as f64];
            let edges: Vec<([f64; 2], f64)> = (0..n)
                .map(|i| {
                    let (a, b) = (hull[i], hull[(i + 1) % n]);
                    let d = [b[0] - a[0], b[1] - a[1]];
                    let len = d[0].hypot(d[1]);
                    let nrm = [-d[1] / len, d[0] / len];
                    (nrm, nrm[0] * a[0] + nrm[1] * a[1])
                })
                .collect();
            let depth = edges
                .iter()
                .map(|(nrm, off)| nrm[0] * c[0] + nrm[1] * c[1] - off)
                .fold(f64::INFINITY, f64::min);
            let delta = margin.min(depth / 2.0);
            edges
                .into_iter()
                .map(|(nrm, off)| SupportRow {
                    a: nrm,
                    lo: off + delta,
                    hi: f64::INFINITY,
                })
                .collect()
        }
    }
}

fn cross(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// Counter-clockwise convex hull (Andrew's monotone chain), collinear points dropped; a segment's
/// two ends for collinear input, one point for coincident input.
pub(crate) fn convex_hull(points: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut p: Vec<[f64; 2]> = points.to_vec();
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    p.dedup_by(|a, b| (a[0] - b[0]).hypot(a[1] - b[1]) <= SAME_POINT);
    if p.len() <= 2 {
        return p;
    }
    // Area tolerance relative to the extent, so near-collinear feet make a segment.
    let extent = p
        .iter()
        .flat_map(|a| p.iter().map(move |b| (a[0] - b[0]).hypot(a[1] - b[1])))
        .fold(0.0, f64::max);
    let tol = 1e-12 * extent * extent;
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
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], q) <= tol
            {
                hull.pop();
            }
            hull.push(q);
        }
        hull.pop();
    }
    if hull.len() < 3 {
        // Collinear: the two extreme points.
        let (a, b) = (p[0], p[p.len() - 1]);
        return vec![a, b];
    }
    hull
}

#[cfg(test)]
mod tests {
    use super::*;

    fn inside(rows: &[SupportRow], z: [f64; 2]) -> bool {
        rows.iter().all(|r| {
            let v = r.a[0] * z[0] + r.a[1] * z[1];
            v >= r.lo - 1e-12 && v <= r.hi + 1e-12
        })
    }

    #[test]
    fn hull_of_a_square_with_an_inner_point_is_the_square_ccw() {
        let h = convex_hull(&[[0.0, 0.0], [1.0, 0.0], [0.5, 0.5], [1.0, 1.0], [0.0, 1.0]]);
        assert_eq!(h, vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
    }

    #[test]
    fn collinear_and_coincident_feet_make_a_segment_and_a_point() {
        assert_eq!(
            convex_hull(&[[0.0, 0.0], [2.0, 2.0], [1.0, 1.0]]),
            vec![[0.0, 0.0], [2.0, 2.0]]
        );
        assert_eq!(convex_hull(&[[0.3, 0.1], [0.3, 0.1]]), vec![[0.3, 0.1]]);
    }

    #[test]
    fn square_shrinks_by_the_margin() {
        let rows = support_rows(&[[0.0, 0.0], [0.2, 0.0], [0.2, 0.2], [0.0, 0.2]], 0.01);
        assert_eq!(rows.len(), 4);
        assert!(inside(&rows, [0.011, 0.011]));
        assert!(!inside(&rows, [0.009, 0.1]));
        assert!(!inside(&rows, [0.1, 0.195]));
        assert!(inside(&rows, [0.1, 0.189]));
    }

    #[test]
    fn two_feet_give_the_segment_between_them_shrunk_at_the_ends() {
        let rows = support_rows(&[[0.0, 0.0], [0.1, 0.1]], 0.005);
        let l = 0.1f64.hypot(0.1);
        let u = [0.1 / l, 0.1 / l];
        let at = |s: f64| [u[0] * s, u[1] * s];
        assert!(inside(&rows, at(0.006)));
        assert!(!inside(&rows, at(0.004)));
        assert!(!inside(&rows, at(l - 0.004)));
        assert!(!inside(&rows, [0.05, 0.051]), "off the segment");
    }

    #[test]
    fn a_margin_larger_than_the_polygon_is_capped_so_the_set_is_not_empty() {
        let feet = [[0.0, 0.0], [0.01, 0.0], [0.0, 0.01]];
        let rows = support_rows(&feet, 1.0);
        let c = [0.01 / 3.0, 0.01 / 3.0];
        assert!(inside(&rows, c));
    }
}
