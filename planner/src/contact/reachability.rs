//! Per-step region pruning by reachability (issue 9, part 3).
//!
//! For every movable step `j` (leg `ℓ`, block `b ≥ 1`) this module computes an axis-aligned box
//! `F_j` of the xy positions and an interval `Z_j` of the heights that the foot can take in **any**
//! feasible plan of the horizon, then keeps only the regions whose polygon meets that box (at a
//! height inside `Z_j`). The model then declares a region binary `H[j,r]` only for those regions
//! (none at all when exactly one is left), and bounds `x_j, y_j, z_j` by the box of the kept
//! regions clipped to the reach box, which also shrinks every big-M the implications derive.
//!
//! ## Why the boxes are sound (FORMULATION.md §2.3)
//!
//! Write `p_b` for the block centroid (S7, `p_0` = centroid of the fixed start stance) and
//! `v_{b,ℓ} = L_ℓ [c_b −s_b; s_b c_b] (cos φ_ℓ, sin φ_ℓ)` for the nominal offset (S8), where
//! `(c_b, s_b)` is the piecewise-linear cos/sin of the block yaw `θ_b` (S3; block 0 uses the exact
//! `cos θ₀, sin θ₀`). In every feasible plan:
//!
//! - S11 and the grid range give `θ_b ∈ Θ_b = [θ₀ − bΔ, θ₀ + bΔ] ∩ [θ_min, θ_max]`. On each piece of
//!   the yaw grid `(c, s)` is affine in `θ`, so `v_{b,ℓ}` is affine in `θ` between consecutive
//!   breakpoints and its box `V_{b,ℓ}` over `Θ_b` is the box of its values at the breakpoints
//!   inside `Θ_b` and at the ends of `Θ_b` (exact, not sampled).
//! - S10: `f_{b,ℓ} ∈ p_{b−1} + v_{b−1,ℓ} + [−l, l]²`, hence `f_{b,ℓ} ∈ P_{b−1} + V_{b−1,ℓ} + [−l, l]²`
//!   for any box `P_{b−1} ∋ p_{b−1}` (interval arithmetic).
//! - S13: `f_{b,ℓ}` lies in one region `r` on its plane, so `f_{b,ℓ}` lies in the union over the
//!   regions of (polygon ∩ box); its bounding box `F'_{b,ℓ}` and the heights of the plane over the
//!   clipped polygon (affine in xy, so extreme at the clipped vertices) bound the step. Regions
//!   whose clipped polygon is empty, or whose heights miss `Z_{b−1,ℓ} + [−Δz, Δz]` (S12), can never
//!   be assigned: their binary would be fixed to 0 in every feasible plan.
//! - S7: `p_b` is the mean of the block's feet, so `p_b ∈ mean_ℓ F'_{b,ℓ}`; S9
//!   (`f_{b,ℓ} ∈ p_b + v_{b,ℓ} + [−d, d]²`) gives both `p_b ∈ F'_{b,ℓ} − V_{b,ℓ} + [−d, d]²` for every
//!   leg and the tightening `F_{b,ℓ} ← F'_{b,ℓ} ∩ (P_b + V_{b,ℓ} + [−d, d]²)`. These two steps are
//!   repeated (a few rounds, until nothing shrinks) before moving to block `b + 1`.
//!
//! Every step of the chain is implied by the model's own constraints, so the pruned model has
//! exactly the feasible plans of the unpruned one (the test `pruning_keeps_the_optimum` compares
//! the optima). The goal is only a cost term and is never used to exclude a region. Boxes are
//! widened by [`REACH_TOL`] before regions are tested, so a region touching the boundary is kept.
//!
//! Hand-written: clipping a convex polygon to a box (Sutherland–Hodgman against four axis-aligned
//! lines) and the point-to-polygon distance of the error message are a few lines each; no geometry
//! crate is a dependency of `planner`.

use super::input::PlanInput;
use super::yaw::YawGrid;
use crate::error::PlannerError;
use crate::scenario::region::Region;

/// Widening (m) of every reach box before regions are tested against it.
pub const REACH_TOL: f64 = 1e-7;

/// Most tightening rounds per block.
const ROUNDS: usize = 4;

/// A closed interval `[lo, hi]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
}

impl Interval {
    fn point(v: f64) -> Self {
        Interval { lo: v, hi: v }
    }
    fn widen(self, w: f64) -> Self {
        Interval {
            lo: self.lo - w,
            hi: self.hi + w,
        }
    }
    fn add(self, o: Interval) -> Self {
        Interval {
            lo: self.lo + o.lo,
            hi: self.hi + o.hi,
        }
    }
    fn sub(self, o: Interval) -> Self {
        Interval {
            lo: self.lo - o.hi,
            hi: self.hi - o.lo,
        }
    }
    /// The intersection, or `None` when it is empty (beyond [`REACH_TOL`]); a gap within the
    /// tolerance collapses to a point.
    fn meet(self, o: Interval) -> Option<Interval> {
        let (lo, hi) = (self.lo.max(o.lo), self.hi.min(o.hi));
        if lo <= hi {
            Some(Interval { lo, hi })
        } else if lo - hi <= REACH_TOL {
            let m = 0.5 * (lo + hi);
            Some(Interval::point(m))
        } else {
            None
        }
    }
    fn hull(self, o: Interval) -> Self {
        Interval {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }
    /// Width of the interval.
    pub fn width(&self) -> f64 {
        self.hi - self.lo
    }
    /// The distance between two intervals (0 when they meet).
    pub fn gap(&self, o: Interval) -> f64 {
        (o.lo - self.hi).max(self.lo - o.hi).max(0.0)
    }
}

/// The bounding box `[x, y, z]` of `points` (empty intervals, `lo = +∞`, without points).
pub(crate) fn bounding_box<'a>(points: impl IntoIterator<Item = &'a [f64; 3]>) -> [Interval; 3] {
    let mut b = [Interval {
        lo: f64::INFINITY,
        hi: f64::NEG_INFINITY,
    }; 3];
    for v in points {
        for (axis, iv) in b.iter_mut().enumerate() {
            iv.lo = iv.lo.min(v[axis]);
            iv.hi = iv.hi.max(v[axis]);
        }
    }
    b
}

/// Where one movable step can be in any feasible plan of the horizon.
#[derive(Clone, Debug, PartialEq)]
pub struct StepReach {
    /// Bounds of `x_j`: the bounding box of the kept regions clipped to the reach box.
    pub x: Interval,
    /// Bounds of `y_j`.
    pub y: Interval,
    /// Bounds of `z_j`: heights of the kept regions over the reach box, within S12 of the step
    /// before.
    pub z: Interval,
    /// Indices (into the scenario's regions, ascending) of the regions the foot can reach.
    pub regions: Vec<usize>,
    /// For each kept region, the box `[x, y, z]` of its polygon clipped to the reach box (the
    /// heights of its plane there): with `H_r` the region binaries, `x_j ∈ [Σ_r H_r x_r^lo,
    /// Σ_r H_r x_r^hi]` (and y, z) are valid rows, tighter than the big-M ones.
    pub boxes: Vec<[Interval; 3]>,
}

/// The reachability of every movable step of one plan (index `i` = movable step, global `n + i`).
#[derive(Clone, Debug, PartialEq)]
pub struct Reachability {
    /// One entry per movable step.
    pub steps: Vec<StepReach>,
}

impl Reachability {
    /// Number of region binaries the pruned model declares (steps with one region need none).
    pub fn binaries(&self) -> usize {
        self.steps
            .iter()
            .map(|s| {
                if s.regions.len() > 1 {
                    s.regions.len()
                } else {
                    0
                }
            })
            .sum()
    }

    /// Computes the reachable boxes and regions of every movable step of `input` (see the module
    /// docs). Errors when a step reaches no region, naming the step and the nearest region.
    pub fn analyse(input: &PlanInput, grid: &YawGrid) -> Result<Reachability, PlannerError> {
        analyse(input, grid)
    }
}

/// A region's xy polygon and plane, ready for clipping.
struct Poly {
    xy: Vec<[f64; 2]>,
    normal: [f64; 3],
    offset: f64,
}

impl Poly {
    fn new(r: &Region) -> Self {
        Poly {
            xy: r.vertices().iter().map(|v| [v[0], v[1]]).collect(),
            normal: r.normal(),
            offset: r.plane_offset(),
        }
    }
    /// Height of the plane over `(x, y)` (regions have `n_z > 0`).
    fn height(&self, p: [f64; 2]) -> f64 {
        (self.offset - self.normal[0] * p[0] - self.normal[1] * p[1]) / self.normal[2]
    }
}

/// Sutherland–Hodgman: the convex polygon `poly` clipped to the box `bx × by`.
fn clip(poly: &[[f64; 2]], bx: Interval, by: Interval) -> Vec<[f64; 2]> {
    let mut cur: Vec<[f64; 2]> = poly.to_vec();
    // (axis, bound, keep side): keep points with sign * (p[axis] - bound) <= 0.
    let edges = [
        (0, bx.hi, 1.0),
        (0, bx.lo, -1.0),
        (1, by.hi, 1.0),
        (1, by.lo, -1.0),
    ];
    for (axis, bound, sign) in edges {
        if cur.is_empty() {
            break;
        }
        let inside = |p: &[f64; 2]| sign * (p[axis] - bound) <= 0.0;
        let mut out = Vec::with_capacity(cur.len() + 2);
        for k in 0..cur.len() {
            let a = cur[k];
            let b = cur[(k + 1) % cur.len()];
            let (ia, ib) = (inside(&a), inside(&b));
            if ia {
                out.push(a);
            }
            if ia != ib {
                let t = (bound - a[axis]) / (b[axis] - a[axis]);
                let mut q = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
                q[axis] = bound;
                out.push(q);
            }
        }
        cur = out;
    }
    cur
}

/// Euclidean distance from `p` to the convex polygon `poly` (0 inside).
fn distance(poly: &[[f64; 2]], p: [f64; 2]) -> f64 {
    let n = poly.len();
    let mut inside = true;
    let mut best = f64::INFINITY;
    for k in 0..n {
        let a = poly[k];
        let b = poly[(k + 1) % n];
        let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
        let (px, py) = (p[0] - a[0], p[1] - a[1]);
        // Counter-clockwise polygon: outside when p is right of the edge.
        if ex * py - ey * px < 0.0 {
            inside = false;
        }
        let len2 = ex * ex + ey * ey;
        let t = if len2 > 0.0 {
            ((px * ex + py * ey) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        best = best.min((px - t * ex).hypot(py - t * ey));
    }
    if inside {
        0.0
    } else {
        best
    }
}

/// Value(s) of the piecewise-linear function `segs` at `t` (every segment containing `t`).
fn pl_values(segs: &[modeling::Segment], t: f64) -> Vec<f64> {
    segs.iter()
        .filter(|s| s.lo - 1e-12 <= t && t <= s.hi + 1e-12)
        .map(|s| s.value(t))
        .collect()
}

/// Box of the nominal offset `v = L [c −s; s c] (cos φ, sin φ)` of a leg over the yaw range of
/// block `b` (block 0: the exact start yaw).
fn offset_box(
    hip_radius: f64,
    hip_angle: f64,
    grid: &YawGrid,
    theta: Option<Interval>,
    yaw0: f64,
) -> [Interval; 2] {
    let (cp, sp) = (hip_angle.cos(), hip_angle.sin());
    let v = |c: f64, s: f64| {
        [
            hip_radius * (cp * c - sp * s),
            hip_radius * (sp * c + cp * s),
        ]
    };
    let Some(th) = theta else {
        let p = v(yaw0.cos(), yaw0.sin());
        return [Interval::point(p[0]), Interval::point(p[1])];
    };
    let mut pts: Vec<f64> = vec![th.lo, th.hi];
    for s in grid.cos.iter().chain(&grid.sin) {
        for t in [s.lo, s.hi] {
            if t > th.lo && t < th.hi {
                pts.push(t);
            }
        }
    }
    let mut bx: Option<[Interval; 2]> = None;
    for &t in &pts {
        let (cs, ss) = (pl_values(&grid.cos, t), pl_values(&grid.sin, t));
        if cs.is_empty() || ss.is_empty() {
            // Outside the grid (cannot happen for a yaw inside [lo, hi]): fall back to the
            // variable bounds c, s ∈ [−1, 1].
            let r = hip_radius * (cp.abs() + sp.abs());
            return [Interval { lo: -r, hi: r }, Interval { lo: -r, hi: r }];
        }
        for &c in &cs {
            for &s in &ss {
                let p = v(c, s);
                let pb = [Interval::point(p[0]), Interval::point(p[1])];
                bx = Some(match bx {
                    None => pb,
                    Some(b) => [b[0].hull(pb[0]), b[1].hull(pb[1])],
                });
            }
        }
    }
    let r = hip_radius * (cp.abs() + sp.abs());
    bx.unwrap_or([Interval { lo: -r, hi: r }, Interval { lo: -r, hi: r }])
}

/// The regions a foot in the box `bx × by` at a height in `bz` can stand on, and the box and
/// height range they cover there; `None` when there is none.
fn filter(polys: &[Poly], bx: Interval, by: Interval, bz: Interval) -> Option<StepReach> {
    let (wx, wy, wz) = (
        bx.widen(REACH_TOL),
        by.widen(REACH_TOL),
        bz.widen(REACH_TOL),
    );
    let mut kept = Vec::new();
    let mut boxes = Vec::new();
    let mut cover: Option<(Interval, Interval, Interval)> = None;
    for (r, p) in polys.iter().enumerate() {
        let c = clip(&p.xy, wx, wy);
        if c.is_empty() {
            continue;
        }
        let mut x = Interval::point(c[0][0]);
        let mut y = Interval::point(c[0][1]);
        let mut z = Interval::point(p.height(c[0]));
        for q in &c[1..] {
            x = x.hull(Interval::point(q[0]));
            y = y.hull(Interval::point(q[1]));
            z = z.hull(Interval::point(p.height(*q)));
        }
        let Some(z) = z.meet(wz) else { continue };
        kept.push(r);
        boxes.push([x, y, z]);
        cover = Some(match cover {
            None => (x, y, z),
            Some((cx, cy, cz)) => (cx.hull(x), cy.hull(y), cz.hull(z)),
        });
    }
    let (x, y, z) = cover?;
    // Keep the bounds inside the (unwidened) reach box where the tolerance allowed a hair more.
    let x = x.meet(bx).unwrap_or(x);
    let y = y.meet(by).unwrap_or(y);
    let z = z.meet(bz).unwrap_or(z);
    Some(StepReach {
        x,
        y,
        z,
        regions: kept,
        boxes,
    })
}

fn unreachable(
    input: &PlanInput,
    polys: &[Poly],
    i: usize,
    bx: Interval,
    by: Interval,
    bz: Interval,
) -> PlannerError {
    let n = input.robot.legs.len();
    let j = n + i;
    let c = [0.5 * (bx.lo + bx.hi), 0.5 * (by.lo + by.hi)];
    let nearest = polys
        .iter()
        .enumerate()
        .map(|(r, p)| (r, distance(&p.xy, c)))
        .min_by(|a, b| a.1.total_cmp(&b.1));
    let (name, d) = match nearest {
        Some((r, d)) => (input.regions[r].name().to_string(), d),
        None => ("(none)".to_string(), f64::NAN),
    };
    PlannerError::Unreachable {
        plan: 0,
        step: j,
        leg: input.robot.legs[j % n].name.clone(),
        nearest: name,
        message: format!(
            "its reach box x ∈ [{:.4}, {:.4}], y ∈ [{:.4}, {:.4}] at heights [{:.4}, {:.4}] meets no region; the nearest region is {:.4} m from the box centre",
            bx.lo, bx.hi, by.lo, by.hi, bz.lo, bz.hi, d
        ),
    }
}

fn analyse(input: &PlanInput, grid: &YawGrid) -> Result<Reachability, PlannerError> {
    let robot = input.robot;
    let n = robot.legs.len();
    let blocks = input.steps / n;
    let sym = |h: f64| Interval { lo: -h, hi: h };
    let a = Analysis {
        input,
        grid,
        polys: input.regions.iter().map(Poly::new).collect(),
        reach: sym(robot.reach_half_side),
        shape: sym(robot.shape_half_side),
        dzmax: sym(robot.max_step_height_change),
    };
    let mut px = mean_interval(
        &input
            .start
            .iter()
            .map(|p| Interval::point(p[0]))
            .collect::<Vec<_>>(),
    );
    let mut py = mean_interval(
        &input
            .start
            .iter()
            .map(|p| Interval::point(p[1]))
            .collect::<Vec<_>>(),
    );
    let mut zprev: Vec<Interval> = input.start.iter().map(|p| Interval::point(p[2])).collect();
    let mut v_prev = a.offsets(0);
    let mut steps: Vec<StepReach> = Vec::with_capacity(input.steps);
    for b in 1..=blocks {
        let v_own = a.offsets(b);
        let out = a.block(b, (&mut px, &mut py), &zprev, &v_prev, &v_own)?;
        zprev = out.iter().map(|s| s.z).collect();
        steps.extend(out);
        v_prev = v_own;
    }
    Ok(Reachability { steps })
}

/// The mean of intervals (bounds averaged).
fn mean_interval(v: &[Interval]) -> Interval {
    let k = v.len().max(1) as f64;
    Interval {
        lo: v.iter().map(|i| i.lo).sum::<f64>() / k,
        hi: v.iter().map(|i| i.hi).sum::<f64>() / k,
    }
}

/// What the interval propagation of [`analyse`] works with.
struct Analysis<'a> {
    input: &'a PlanInput<'a>,
    grid: &'a YawGrid,
    polys: Vec<Poly>,
    /// S10's reach box `[−l_bnd, l_bnd]`.
    reach: Interval,
    /// S9's shape box.
    shape: Interval,
    /// S12's step height change.
    dzmax: Interval,
}

impl Analysis<'_> {
    /// The yaw range of block `b` (S11; `None` for the start block).
    fn theta(&self, b: usize) -> Option<Interval> {
        if b == 0 {
            return None;
        }
        let d = self.input.robot.max_yaw_change * b as f64;
        Some(Interval {
            lo: (self.input.start_yaw - d).max(self.grid.lo),
            hi: (self.input.start_yaw + d).min(self.grid.hi),
        })
    }

    /// Every leg's nominal-offset box over block `b`'s yaw range.
    fn offsets(&self, b: usize) -> Vec<[Interval; 2]> {
        self.input
            .robot
            .legs
            .iter()
            .map(|l| {
                offset_box(
                    l.hip_radius,
                    l.hip_angle,
                    self.grid,
                    self.theta(b),
                    self.input.start_yaw,
                )
            })
            .collect()
    }

    /// The steps of block `b` from the previous centroid box `(px, py)` (updated), the previous
    /// feet heights `zprev` and offsets `v_prev`, with this block's offsets `v_own`.
    fn block(
        &self,
        b: usize,
        (px, py): (&mut Interval, &mut Interval),
        zprev: &[Interval],
        v_prev: &[[Interval; 2]],
        v_own: &[[Interval; 2]],
    ) -> Result<Vec<StepReach>, PlannerError> {
        let n = self.input.robot.legs.len();
        // S10 and S12: the raw boxes from the previous block.
        let mut fx: Vec<Interval> = (0..n)
            .map(|l| px.add(v_prev[l][0]).add(self.reach))
            .collect();
        let mut fy: Vec<Interval> = (0..n)
            .map(|l| py.add(v_prev[l][1]).add(self.reach))
            .collect();
        let fz: Vec<Interval> = (0..n).map(|l| zprev[l].add(self.dzmax)).collect();
        let mut out: Vec<StepReach> = Vec::new();
        for _ in 0..ROUNDS {
            out = self.filtered(b, &fx, &fy, &fz)?;
            let (cx, cy) = self.centroid_box(b, &out, v_own)?;
            *px = cx;
            *py = cy;
            if !self.tighten(&out, v_own, (cx, cy), &mut fx, &mut fy) {
                break;
            }
        }
        // The last round's tightened boxes, with the regions filtered once more against them.
        for (l, s) in out.iter_mut().enumerate() {
            let i = (b - 1) * n + l;
            let Some(st) = filter(&self.polys, fx[l], fy[l], fz[l]) else {
                return Err(unreachable(self.input, &self.polys, i, fx[l], fy[l], fz[l]));
            };
            *s = st;
        }
        Ok(out)
    }

    /// The regions filtered against every leg's boxes of block `b`.
    fn filtered(
        &self,
        b: usize,
        fx: &[Interval],
        fy: &[Interval],
        fz: &[Interval],
    ) -> Result<Vec<StepReach>, PlannerError> {
        let n = self.input.robot.legs.len();
        let mut out = Vec::new();
        for l in 0..n {
            let i = (b - 1) * n + l;
            let Some(st) = filter(&self.polys, fx[l], fy[l], fz[l]) else {
                return Err(unreachable(self.input, &self.polys, i, fx[l], fy[l], fz[l]));
            };
            out.push(st);
        }
        Ok(out)
    }

    /// S7 and S9: the centroid box of block `b`'s steps `out`, met with every foot's box less its
    /// offset and the shape box.
    fn centroid_box(
        &self,
        b: usize,
        out: &[StepReach],
        v_own: &[[Interval; 2]],
    ) -> Result<(Interval, Interval), PlannerError> {
        let n = self.input.robot.legs.len();
        let mut cx = mean_interval(&out.iter().map(|s| s.x).collect::<Vec<_>>());
        let mut cy = mean_interval(&out.iter().map(|s| s.y).collect::<Vec<_>>());
        for (l, s) in out.iter().enumerate() {
            let ox = s.x.sub(v_own[l][0]).sub(self.shape);
            let oy = s.y.sub(v_own[l][1]).sub(self.shape);
            let (Some(nx), Some(ny)) = (cx.meet(ox), cy.meet(oy)) else {
                let i = (b - 1) * n + l;
                return Err(unreachable(self.input, &self.polys, i, s.x, s.y, s.z));
            };
            cx = nx;
            cy = ny;
        }
        Ok((cx, cy))
    }

    /// The feet boxes `fx`, `fy` tightened by the centroid box and the shape box; whether any
    /// shrank.
    fn tighten(
        &self,
        out: &[StepReach],
        v_own: &[[Interval; 2]],
        (cx, cy): (Interval, Interval),
        fx: &mut [Interval],
        fy: &mut [Interval],
    ) -> bool {
        let mut shrunk = false;
        for (l, s) in out.iter().enumerate() {
            let tx = cx.add(v_own[l][0]).add(self.shape);
            let ty = cy.add(v_own[l][1]).add(self.shape);
            let nx = s.x.meet(tx).unwrap_or(s.x);
            let ny = s.y.meet(ty).unwrap_or(s.y);
            if nx.width() < s.x.width() - 1e-9 || ny.width() < s.y.width() - 1e-9 {
                shrunk = true;
            }
            fx[l] = nx;
            fy[l] = ny;
        }
        shrunk
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_a_square_to_a_box() {
        let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let c = clip(
            &sq,
            Interval { lo: 0.5, hi: 2.0 },
            Interval { lo: -1.0, hi: 0.25 },
        );
        let xs: Vec<f64> = c.iter().map(|p| p[0]).collect();
        let ys: Vec<f64> = c.iter().map(|p| p[1]).collect();
        assert_eq!(c.len(), 4);
        assert_eq!(xs.iter().cloned().fold(f64::INFINITY, f64::min), 0.5);
        assert_eq!(xs.iter().cloned().fold(f64::NEG_INFINITY, f64::max), 1.0);
        assert_eq!(ys.iter().cloned().fold(f64::INFINITY, f64::min), 0.0);
        assert_eq!(ys.iter().cloned().fold(f64::NEG_INFINITY, f64::max), 0.25);
        assert!(clip(
            &sq,
            Interval { lo: 1.5, hi: 2.0 },
            Interval { lo: 0.0, hi: 1.0 }
        )
        .is_empty());
    }

    #[test]
    fn distance_to_a_square() {
        let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        assert_eq!(distance(&sq, [0.5, 0.5]), 0.0);
        assert!((distance(&sq, [2.0, 0.5]) - 1.0).abs() < 1e-12);
        assert!((distance(&sq, [4.0, 5.0]) - 5.0).abs() < 1e-12);
    }

    #[test]
    fn offset_box_contains_every_sampled_yaw() {
        let grid = YawGrid::new(0.3, 3, std::f64::consts::PI / 8.0);
        let th = Interval {
            lo: 0.3 - 2.0 * std::f64::consts::PI / 8.0,
            hi: 0.3 + 2.0 * std::f64::consts::PI / 8.0,
        };
        let (l, phi) = (0.0991, 0.8339);
        let bx = offset_box(l, phi, &grid, Some(th), 0.3);
        for k in 0..=200 {
            let t = th.lo + th.width() * k as f64 / 200.0;
            let c = pl_values(&grid.cos, t)[0];
            let s = pl_values(&grid.sin, t)[0];
            let v = [
                l * (phi.cos() * c - phi.sin() * s),
                l * (phi.sin() * c + phi.cos() * s),
            ];
            assert!(
                v[0] >= bx[0].lo - 1e-12 && v[0] <= bx[0].hi + 1e-12,
                "x at {t}"
            );
            assert!(
                v[1] >= bx[1].lo - 1e-12 && v[1] <= bx[1].hi + 1e-12,
                "y at {t}"
            );
        }
    }
}
