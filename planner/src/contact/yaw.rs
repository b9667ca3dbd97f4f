//! The piecewise-linear sin/cos of the trunk yaw (FORMULATION.md §2.3 S3, with Decision 1).
//!
//! The yaw range of a plan is symmetric about θ₀: `[θ₀ − Δ, θ₀ + Δ]` with `Δ = (max yaw change) ×
//! (movable blocks)`. Its grid `g_k = θ_min + kπ` runs over that range rounded outward to multiples of
//! π (so the grid points are integer multiples of π, as S3 requires). Breakpoints are
//! `g_k ± (π/2 − 1)` for cos and `g_k ± 1` for sin; on each segment the function is the tangent at
//! the segment's midpoint, which gives the Deits "saturated-linear" shape: sin = ±(θ − kπ) on width-2
//! segments and ±1 between; cos likewise shifted by π/2. Only segments that meet the yaw range are
//! kept (the others could never be selected).

use modeling::Segment;
use std::f64::consts::PI;

/// The yaw range of a plan and the cos / sin segments over it.
#[derive(Clone, Debug, PartialEq)]
pub struct YawGrid {
    /// Lowest yaw reachable in the plan.
    pub lo: f64,
    /// Highest yaw reachable in the plan.
    pub hi: f64,
    /// Segments of the piecewise-linear cos that meet `[lo, hi]`, in order.
    pub cos: Vec<Segment>,
    /// Segments of the piecewise-linear sin that meet `[lo, hi]`, in order.
    pub sin: Vec<Segment>,
    /// Whether these are the paper's saturated-linear shapes ([`YawGrid::new`]), whose curve
    /// support has a closed form ([`YawGrid::support`]).
    pub saturated: bool,
}

fn tangent_segments(
    breaks: &[f64],
    f: impl Fn(f64) -> f64,
    df: impl Fn(f64) -> f64,
    lo: f64,
    hi: f64,
) -> Vec<Segment> {
    breaks
        .windows(2)
        .filter(|w| w[1] > lo && w[0] < hi)
        .map(|w| {
            let mid = 0.5 * (w[0] + w[1]);
            let m = df(mid);
            // Snap slopes and intercepts to the exact saturated-linear values (0, ±1, multiples of π/2).
            let m = m.round();
            let n = f(mid) - m * mid;
            Segment::new(w[0], w[1], m, n)
        })
        .collect()
}

impl YawGrid {
    /// The grid for a plan starting at yaw `theta0` with `blocks` movable blocks and a yaw change of
    /// at most `max_change` per block.
    pub fn new(theta0: f64, blocks: usize, max_change: f64) -> Self {
        let delta = max_change * blocks as f64;
        let (lo, hi) = (theta0 - delta, theta0 + delta);
        let gmin = PI * (lo / PI).floor();
        let gmax = PI * (hi / PI).ceil();
        let count = ((gmax - gmin) / PI).round() as i64;
        let grid: Vec<f64> = (0..=count).map(|k| gmin + k as f64 * PI).collect();
        let mut cb: Vec<f64> = grid
            .iter()
            .flat_map(|g| [g - (PI / 2.0 - 1.0), g + (PI / 2.0 - 1.0)])
            .collect();
        let mut sb: Vec<f64> = grid.iter().flat_map(|g| [g - 1.0, g + 1.0]).collect();
        cb.sort_by(f64::total_cmp);
        sb.sort_by(f64::total_cmp);
        // The saturated shapes: on each segment the tangent at the midpoint; slopes are 0 or ±1.
        let cos = tangent_segments(&cb, f64::cos, |t| -t.sin(), lo, hi);
        let sin = tangent_segments(&sb, f64::sin, f64::cos, lo, hi);
        // Clip the reachable range to what the segments cover.
        let cover_lo = cos[0].lo.max(sin[0].lo);
        let cover_hi = cos[cos.len() - 1].hi.min(sin[sin.len() - 1].hi);
        YawGrid {
            lo: lo.max(cover_lo),
            hi: hi.min(cover_hi),
            cos,
            sin,
            saturated: true,
        }
    }

    /// A finer approximation: `segments` equal segments over the plan's yaw range
    /// `[θ₀ − Δ, θ₀ + Δ]` (symmetric about θ₀), cos and sin each the chord of the true function
    /// on every segment, so `‖(c, s)‖ ≤ 1` with a gap of at most `1 − cos(Δ / segments)`
    /// (the saturated grid reaches 1.15 at mid yaws). `segments` is at least 1.
    pub fn chords(theta0: f64, blocks: usize, max_change: f64, segments: usize) -> Self {
        let delta = max_change * blocks as f64;
        let (lo, hi) = (theta0 - delta, theta0 + delta);
        let k = segments.max(1);
        let at = |q: usize| lo + (hi - lo) * q as f64 / k as f64;
        let chord = |f: fn(f64) -> f64, a: f64, b: f64| {
            let slope = (f(b) - f(a)) / (b - a);
            Segment::new(a, b, slope, f(a) - slope * a)
        };
        let cos = (0..k).map(|q| chord(f64::cos, at(q), at(q + 1))).collect();
        let sin = (0..k).map(|q| chord(f64::sin, at(q), at(q + 1))).collect();
        YawGrid {
            lo,
            hi,
            cos,
            sin,
            saturated: false,
        }
    }

    /// The support `max ca·c(θ) + sa·s(θ)` of the piecewise-linear curve `(cos, sin)` in the
    /// direction `(ca, sa)`: for the saturated shapes the closed form over the whole curve
    /// (corners `(±1, ±(π/2 − 1))`, `(±(π/2 − 1), ±1)`), otherwise the largest value at the
    /// curve's vertices (the curve is linear between them).
    pub fn support(&self, ca: f64, sa: f64) -> f64 {
        if self.saturated {
            let corner = std::f64::consts::FRAC_PI_2 - 1.0;
            let a = ca.abs() + corner * sa.abs();
            return a.max(corner * ca.abs() + sa.abs());
        }
        let value = |segs: &[Segment], t: f64| {
            segs.iter()
                .find(|s| s.lo <= t && t <= s.hi)
                .map(|s| s.value(t))
        };
        self.cos
            .iter()
            .chain(&self.sin)
            .flat_map(|s| [s.lo, s.hi])
            .filter_map(|t| Some(ca * value(&self.cos, t)? + sa * value(&self.sin, t)?))
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Pairs `(q, q')` of a cos and a sin segment that overlap (S4 sector consistency).
    pub fn overlapping(&self) -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        for (q, c) in self.cos.iter().enumerate() {
            for (p, s) in self.sin.iter().enumerate() {
                if c.lo < s.hi && s.lo < c.hi {
                    out.push((q, p));
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn saturated_shapes_match_formulation_table() {
        // θ₀ = 0, one block, π/8: range [−π/8, π/8] rounded to grid {−π, 0, π}... only the middle
        // segments meet the range.
        let g = YawGrid::new(0.0, 1, PI / 8.0);
        assert_eq!(g.cos.len(), 1);
        let c = g.cos[0];
        assert!((c.lo + 0.5708).abs() < 1e-4 && (c.hi - 0.5708).abs() < 1e-4);
        assert!(c.slope == 0.0 && (c.intercept - 1.0).abs() < 1e-12);
        assert_eq!(g.sin.len(), 1);
        let s = g.sin[0];
        assert!((s.lo + 1.0).abs() < 1e-12 && (s.hi - 1.0).abs() < 1e-12);
        assert!(s.slope == 1.0 && s.intercept.abs() < 1e-12);
    }

    #[test]
    fn functions_are_continuous_and_close_to_sin_cos() {
        let g = YawGrid::new(0.3, 4, PI / 8.0);
        assert!(g.lo <= 0.3 - PI / 2.0 + 1e-12 && g.hi >= 0.3 + PI / 2.0 - 1e-12);
        for segs in [&g.cos, &g.sin] {
            for w in segs.windows(2) {
                assert!((w[0].hi - w[1].lo).abs() < 1e-12);
                assert!((w[0].value(w[0].hi) - w[1].value(w[1].lo)).abs() < 1e-9);
            }
        }
        for k in 0..100 {
            let t = g.lo + (g.hi - g.lo) * k as f64 / 99.0;
            let c = g
                .cos
                .iter()
                .find(|s| s.lo <= t && t <= s.hi)
                .map(|s| s.value(t))
                .unwrap_or(f64::NAN);
            let s = g
                .sin
                .iter()
                .find(|s| s.lo <= t && t <= s.hi)
                .map(|s| s.value(t))
                .unwrap_or(f64::NAN);
            assert!((c - t.cos()).abs() < 0.22, "cos at {t}: {c}");
            assert!((s - t.sin()).abs() < 0.22, "sin at {t}: {s}");
        }
    }
}
