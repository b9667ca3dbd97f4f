//! Swing-foot trajectories: for every planned footstep, the path of the foot from lift-off to
//! touchdown as timed knots (FORMULATION.md §3, PLAN_FORMAT.md `swing`).
//!
//! **Shape.** The authors' code (`Quad_planSwing`) lifts the foot to a clearance above the higher
//! end of the step, travels 90 % of the horizontal distance at that height, then drops. strider
//! keeps that shape and raises the apex over the terrain *under the straight xy path*: with `a`
//! the lift-off point, `b` the touchdown point and `h(s)` the highest region plane over the point
//! `a + s (b − a)` (`0 ≤ s ≤ 1`, regions as closed polygons), the apex height is
//!
//! `z_top = max(a_z, b_z, max_s h(s)) + clearance`
//!
//! and the knots are `a`, `(a_xy + f (b − a)_xy, z_top)`, `(a_xy + (1 − f)(b − a)_xy, z_top)`, `b`
//! with `f = (1 − 0.9) / 2 = 0.05`. When the rising (or falling) leg of that path would cut a
//! region near its end — a riser right next to the foot, or a plane that climbs faster than the
//! lift — that end lifts (or drops) vertically instead (`f = 0` at that end), which clears any
//! terrain below the apex.
//!
//! **Timing.** The schedule (FORMULATION.md §3) gives each phase the swing time
//! `T_sw = max(min_swing, L / swing_speed)` with `L` the longest path length of the phase's swing
//! legs; every foot's knots are timed at constant speed along its own path over the phase's swing
//! interval `[t0, t1]`: `t_k = t0 + (t1 − t0) · L_k / L_foot` (`L_k` the length up to knot `k`).
//!
//! **Check.** [`terrain_violation`] re-evaluates a path independently of how it was made: along
//! every knot-to-knot segment it intersects the straight xy segment with each region's polygon
//! shrunk by [`EDGE_TOL`] (a foot moving along a riser touches it, it does not enter it) and
//! requires the foot's height to be at least the region's plane height minus [`HEIGHT_TOL`] at
//! the ends of every such piece; both are linear along a piece, so that is exact.

use crate::scenario::region::Region;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Share of the horizontal distance travelled at the apex height (the authors' 90 %).
pub const TRAVEL_SHARE: f64 = 0.9;
/// How far inside a region's edges a point must be to count as above that region (m).
pub const EDGE_TOL: f64 = 1e-6;
/// How far below a region's plane a swinging foot may be before the check reports it (m).
pub const HEIGHT_TOL: f64 = 1e-6;

/// One timed knot of a swing path.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SwingKnot {
    /// Time (s).
    pub t: f64,
    /// Foot position (m).
    pub position: [f64; 3],
}

/// The swing of one planned footstep (PLAN_FORMAT.md `swing`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SwingPath {
    /// Index of the footstep the foot lands on (`footsteps[footstep]`).
    pub footstep: usize,
    /// Leg name.
    pub leg: String,
    /// Global phase index in which the leg swings.
    pub phase: usize,
    /// Knots from lift-off to touchdown, in time order; the foot moves linearly between them.
    pub knots: Vec<SwingKnot>,
}

/// The untimed shape of a swing: knot positions from lift-off to touchdown.
#[derive(Clone, Debug, PartialEq)]
pub struct SwingShape {
    /// Knot positions (lift-off first, touchdown last).
    pub points: Vec<Vector3<f64>>,
}

impl SwingShape {
    /// The shape of the module docs from `a` to `b` over `regions` with `clearance` (m).
    pub fn plan(a: Vector3<f64>, b: Vector3<f64>, regions: &[Region], clearance: f64) -> Self {
        let top = a.z.max(b.z).max(highest_terrain(a, b, regions)) + clearance;
        let f = (1.0 - TRAVEL_SHARE) / 2.0;
        let d = b - a;
        let at = |s: f64| Vector3::new(a.x + s * d.x, a.y + s * d.y, top);
        let mut lift = at(f);
        let mut drop = at(1.0 - f);
        if terrain_violation(&[a, lift], regions).is_some() {
            lift = at(0.0);
        }
        if terrain_violation(&[drop, b], regions).is_some() {
            drop = at(1.0);
        }
        let mut points = vec![a];
        for p in [lift, drop, b] {
            // A zero-length step (a foot that "swings" in place) keeps distinct knots only.
            if (p - points[points.len() - 1]).norm() > 1e-12 {
                points.push(p);
            }
        }
        if points.len() == 1 {
            points.push(b);
        }
        SwingShape { points }
    }

    /// Path length (m).
    pub fn length(&self) -> f64 {
        self.points.windows(2).map(|w| (w[1] - w[0]).norm()).sum()
    }

    /// The knots timed at constant speed over `[t0, t1]`.
    pub fn timed(&self, t0: f64, t1: f64) -> Vec<SwingKnot> {
        let total = self.length();
        let mut run = 0.0;
        let mut out = Vec::with_capacity(self.points.len());
        for (k, p) in self.points.iter().enumerate() {
            if k > 0 {
                run += (p - self.points[k - 1]).norm();
            }
            let share = if total > 0.0 {
                run / total
            } else {
                k as f64 / (self.points.len() - 1) as f64
            };
            let t = if k + 1 == self.points.len() {
                t1
            } else {
                t0 + (t1 - t0) * share
            };
            out.push(SwingKnot {
                t,
                position: [p.x, p.y, p.z],
            });
        }
        out
    }
}

/// The part `[s0, s1]` of the xy segment `a → b` (`s` in `[0, 1]`) inside `region`'s polygon
/// grown by `grow` (m; negative shrinks), or `None`. For a zero-length segment: `[0, 1]` when
/// the point is inside.
fn clip(a: Vector3<f64>, b: Vector3<f64>, region: &Region, grow: f64) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for h in region.halfspaces() {
        // a·(p(s)) − b − grow ≤ 0 with p(s) = a + s (b − a).
        let v0 = h.violation(a.x, a.y) - grow;
        let dv = h.a[0] * (b.x - a.x) + h.a[1] * (b.y - a.y);
        if dv.abs() < 1e-15 {
            if v0 > 0.0 {
                return None;
            }
        } else if dv > 0.0 {
            hi = hi.min(-v0 / dv);
        } else {
            lo = lo.max(-v0 / dv);
        }
        if lo > hi {
            return None;
        }
    }
    Some((lo, hi))
}

/// Whether the xy bounding boxes of the segment `a → b` and `region` (grown by `pad`) overlap.
fn boxes_overlap(a: Vector3<f64>, b: Vector3<f64>, region: &Region, pad: f64) -> bool {
    let [x0, x1, y0, y1] = region.xy_bounds();
    a.x.max(b.x) >= x0 - pad
        && a.x.min(b.x) <= x1 + pad
        && a.y.max(b.y) >= y0 - pad
        && a.y.min(b.y) <= y1 + pad
}

/// The highest region plane over the straight xy segment `a → b` (closed polygons), or −∞ when
/// the segment crosses no region.
pub fn highest_terrain(a: Vector3<f64>, b: Vector3<f64>, regions: &[Region]) -> f64 {
    let mut top = f64::NEG_INFINITY;
    for r in regions {
        if !boxes_overlap(a, b, r, EDGE_TOL) {
            continue;
        }
        if let Some((s0, s1)) = clip(a, b, r, EDGE_TOL) {
            for s in [s0, s1] {
                let p = a + (b - a) * s;
                top = top.max(r.height_at(p.x, p.y));
            }
        }
    }
    top
}

/// Where a piecewise-linear foot path (`points`, in order) is below a region: the first point
/// found, with the depth (m) below that region's plane, or `None` when the path stays above
/// every region (within [`EDGE_TOL`] and [`HEIGHT_TOL`]; see the module docs).
pub fn terrain_violation(
    points: &[Vector3<f64>],
    regions: &[Region],
) -> Option<(Vector3<f64>, f64, usize)> {
    let mut worst: Option<(Vector3<f64>, f64, usize)> = None;
    for w in points.windows(2) {
        let (a, b) = (w[0], w[1]);
        for (ri, r) in regions.iter().enumerate() {
            if !boxes_overlap(a, b, r, 0.0) {
                continue;
            }
            let Some((s0, s1)) = clip(a, b, r, -EDGE_TOL) else {
                continue;
            };
            for s in [s0, s1] {
                let p = a + (b - a) * s;
                let depth = r.height_at(p.x, p.y) - p.z;
                if depth > HEIGHT_TOL && worst.is_none_or(|(_, d, _)| depth > d) {
                    worst = Some((p, depth, ri));
                }
            }
        }
    }
    worst
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(name: &str, x0: f64, x1: f64, z: f64) -> Region {
        Region::new(
            name,
            vec![[x0, -0.5, z], [x1, -0.5, z], [x1, 0.5, z], [x0, 0.5, z]],
            None,
        )
        .unwrap()
    }

    #[test]
    fn flat_step_is_the_authors_shape() {
        let regions = [square("floor", -1.0, 1.0, 0.0)];
        let a = Vector3::new(0.0, 0.0, 0.0);
        let b = Vector3::new(0.1, 0.0, 0.0);
        let s = SwingShape::plan(a, b, &regions, 0.01);
        assert_eq!(s.points.len(), 4);
        assert!((s.points[1] - Vector3::new(0.005, 0.0, 0.01)).norm() < 1e-12);
        assert!((s.points[2] - Vector3::new(0.095, 0.0, 0.01)).norm() < 1e-12);
        assert!(terrain_violation(&s.points, &regions).is_none());
        let knots = s.timed(2.0, 2.75);
        assert_eq!(knots[0].t, 2.0);
        assert_eq!(knots[3].t, 2.75);
        assert!(knots.windows(2).all(|w| w[1].t > w[0].t));
    }

    #[test]
    fn apex_clears_a_block_between_the_feet() {
        // Low floor on both sides, a 5 cm block in between: the authors' apex (0.01 above the
        // higher end) would go through the block.
        let regions = [
            square("left", -1.0, 0.0, 0.0),
            square("block", 0.05, 0.1, 0.05),
            square("right", 0.15, 1.0, 0.0),
        ];
        let a = Vector3::new(-0.02, 0.0, 0.0);
        let b = Vector3::new(0.2, 0.0, 0.0);
        let naive = vec![
            a,
            Vector3::new(-0.009, 0.0, 0.01),
            Vector3::new(0.189, 0.0, 0.01),
            b,
        ];
        let (_, depth, ri) = terrain_violation(&naive, &regions).unwrap();
        assert_eq!(ri, 1);
        assert!((depth - 0.04).abs() < 1e-9);
        let s = SwingShape::plan(a, b, &regions, 0.01);
        assert!((s.points[1].z - 0.06).abs() < 1e-12);
        assert!(terrain_violation(&s.points, &regions).is_none());
    }

    #[test]
    fn a_riser_next_to_the_foot_makes_a_vertical_lift() {
        // The foot stands 1 mm from a 10 cm riser and steps up onto it.
        let regions = [square("low", -1.0, 0.0, 0.0), square("high", 0.0, 1.0, 0.1)];
        let a = Vector3::new(-0.001, 0.0, 0.0);
        let b = Vector3::new(0.15, 0.0, 0.1);
        let s = SwingShape::plan(a, b, &regions, 0.01);
        assert!((s.points[1] - Vector3::new(-0.001, 0.0, 0.11)).norm() < 1e-12);
        assert!(terrain_violation(&s.points, &regions).is_none());
        // Stepping down off the riser's edge: the drop end stays diagonal, the lift is fine.
        let back = SwingShape::plan(b, a, &regions, 0.01);
        assert!(terrain_violation(&back.points, &regions).is_none());
        assert_eq!(back.points.last().copied(), Some(a));
    }

    #[test]
    fn a_foot_on_a_shared_edge_touches_and_does_not_enter() {
        let regions = [square("low", -1.0, 0.0, 0.0), square("high", 0.0, 1.0, 0.1)];
        // Foot exactly on the riser line, lifting vertically along it.
        let a = Vector3::new(0.0, 0.0, 0.0);
        let up = [a, Vector3::new(0.0, 0.0, 0.11)];
        assert!(terrain_violation(&up, &regions).is_none());
        // Moving into the riser below its top is reported, with the region.
        let into = [
            Vector3::new(-0.05, 0.0, 0.05),
            Vector3::new(0.05, 0.0, 0.05),
        ];
        let (p, depth, ri) = terrain_violation(&into, &regions).unwrap();
        assert_eq!(ri, 1);
        assert!((depth - 0.05).abs() < 1e-9 && p.x >= 0.0);
    }

    #[test]
    fn a_step_in_place_has_two_knots() {
        let regions = [square("floor", -1.0, 1.0, 0.0)];
        let a = Vector3::new(0.0, 0.0, 0.0);
        let s = SwingShape::plan(a, a, &regions, 0.01);
        assert_eq!(s.points.len(), 3);
        let k = s.timed(1.0, 2.0);
        assert_eq!((k[0].t, k[2].t), (1.0, 2.0));
        assert!((k[1].t - 1.5).abs() < 1e-12);
    }
}
