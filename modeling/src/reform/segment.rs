//! Segment selection: a piecewise-linear function `y = f(x)` of one variable with one binary per
//! segment (FORMULATION.md S3, the piecewise-linear sin/cos of the yaw).
//!
//! - **Source**: `y = f(x)` for a piecewise-linear `f` of one variable
//!   ([`Model::add_segment_selection`](crate::Model::add_segment_selection)).
//! - **Target**: one binary `s_k` per segment (`Σ s_k = 1`) and linear rows, plus breakpoint
//!   weights for the convex-combination formulation.
//!
//! Segments `k = 0..K−1` cover `[λ_k⁻, λ_k⁺]` with `y = m_k x + n_k`; binaries `s_k`, `Σ s_k = 1`.
//!
//! - [`SegmentFormulation::BigM`]: `s_k ⇒ λ_k⁻ ≤ x ≤ λ_k⁺` and `s_k ⇒ y − m_k x = n_k`, lowered by
//!   the implication pass. The big-Ms are derived over the domain the selection itself implies
//!   (`x ∈ [λ_0⁻, λ_{K−1}⁺]`, `y` within the range of `f`), intersected with the variables' bounds, so
//!   `x` and `y` need no bounds of their own; the domain row `λ_0⁻ ≤ x ≤ λ_{K−1}⁺` is added too.
//! - [`SegmentFormulation::ConvexCombination`]: weights `w_i ≥ 0` on the breakpoints
//!   `b_0 < … < b_K`, `Σ w_i = 1`, `x = Σ w_i b_i`, `y = Σ w_i f(b_i)`, and the SOS2 condition through
//!   the same binaries: `w_0 ≤ s_0`, `w_i ≤ s_{i−1} + s_i`, `w_K ≤ s_{K−1}`. Valid for continuous
//!   functions on contiguous segments only (checked).
//!
//! Both give the same feasible `(x, y)` set, hence the same optimum.

use super::implication::{Activation, BigM, Implication};
use super::reformulation::Reformulation;
use crate::algebra::expr::LinExpr;
use crate::algebra::variable::{Var, VarKind};
use crate::error::{ModelError, Result};
use crate::ir::builder::RowBuilder;
use crate::ir::provenance::Pass;
use crate::ir::row::Row;
use crate::store::VarStore;
use crate::text::number::num;
use crate::text::terms::terms;
use std::fmt::Write;

/// One linear piece `y = slope·x + intercept` on `[lo, hi]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// Left end.
    pub lo: f64,
    /// Right end.
    pub hi: f64,
    /// `m_k`.
    pub slope: f64,
    /// `n_k`.
    pub intercept: f64,
}

impl Segment {
    /// A segment `[lo, hi]` with `y = slope·x + intercept`.
    pub fn new(lo: f64, hi: f64, slope: f64, intercept: f64) -> Self {
        Segment {
            lo,
            hi,
            slope,
            intercept,
        }
    }
    /// `f(x)` on this segment.
    pub fn value(&self, x: f64) -> f64 {
        self.slope * x + self.intercept
    }
}

/// Which formulation lowers a segment selection.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum SegmentFormulation {
    /// One binary per segment and big-M implications.
    #[default]
    BigM,
    /// Convex combination of breakpoints (SOS2 through the segment binaries).
    ConvexCombination,
}

impl SegmentFormulation {
    /// Name shown in dumps.
    pub fn name(self) -> &'static str {
        match self {
            SegmentFormulation::BigM => "big-M",
            SegmentFormulation::ConvexCombination => "convex-combination",
        }
    }
}

/// A declared segment selection (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct SegmentSelection {
    /// The argument.
    pub x: Var,
    /// The value.
    pub y: Var,
    /// The pieces, sorted by `lo`.
    pub segments: Vec<Segment>,
    /// One binary per segment: `selectors[k] = 1` picks segment `k`.
    pub selectors: Vec<Var>,
    /// Breakpoint weights (convex-combination formulation only).
    pub weights: Vec<Var>,
    /// The formulation.
    pub formulation: SegmentFormulation,
}

/// Checks that `segments` are finite, non-empty, sorted and non-overlapping, and for the
/// convex-combination formulation contiguous and continuous. `bad` builds the error.
fn validate_segments(
    segments: &[Segment],
    formulation: SegmentFormulation,
    bad: impl Fn(String) -> ModelError,
) -> Result<()> {
    if segments.is_empty() {
        return Err(bad("at least one segment is needed".into()));
    }
    for (k, s) in segments.iter().enumerate() {
        if ![s.lo, s.hi, s.slope, s.intercept]
            .iter()
            .all(|v| v.is_finite())
        {
            return Err(bad(format!("segment {k} has a non-finite number")));
        }
        if s.lo > s.hi {
            return Err(bad(format!("segment {k} has lo {} > hi {}", s.lo, s.hi)));
        }
        if k > 0 && segments[k - 1].hi > s.lo + 1e-12 {
            return Err(bad(format!(
                "segments {} and {k} overlap or are not sorted",
                k - 1
            )));
        }
    }
    if formulation == SegmentFormulation::ConvexCombination {
        validate_continuous(segments, bad)?;
    }
    Ok(())
}

/// The convex combination needs contiguous segments and a continuous function.
fn validate_continuous(segments: &[Segment], bad: impl Fn(String) -> ModelError) -> Result<()> {
    for k in 1..segments.len() {
        let (a, b) = (&segments[k - 1], &segments[k]);
        let scale = 1.0 + a.hi.abs();
        if (a.hi - b.lo).abs() > 1e-9 * scale {
            return Err(bad(format!(
                "convex combination needs contiguous segments; gap between {} and {k}",
                k - 1
            )));
        }
        let (fa, fb) = (a.value(a.hi), b.value(b.lo));
        if (fa - fb).abs() > 1e-9 * (1.0 + fa.abs()) {
            return Err(bad(format!(
                "convex combination needs a continuous function; jump {} at x = {} between segments {} and {k}",
                fb - fa,
                a.hi,
                k - 1
            )));
        }
    }
    Ok(())
}

/// `count` auxiliary variables `{name}.{tag}[i]` of `kind` in `[0, 1]`, created by `name`.
fn auxiliaries(
    vars: &mut VarStore,
    name: &str,
    tag: &str,
    count: usize,
    kind: VarKind,
) -> Result<Vec<Var>> {
    (0..count)
        .map(|i| {
            vars.add(
                format!("{name}.{tag}[{i}]"),
                kind,
                0.0,
                1.0,
                Some(name.to_string()),
            )
        })
        .collect()
}

impl SegmentSelection {
    /// Validates the declaration and creates its selectors (and weights) in `vars`.
    pub(crate) fn new(
        vars: &mut VarStore,
        name: &str,
        x: Var,
        y: Var,
        segments: &[Segment],
        formulation: SegmentFormulation,
    ) -> Result<Self> {
        vars.own(x, name)?;
        vars.own(y, name)?;
        validate_segments(segments, formulation, |message| {
            ModelError::InvalidSegments {
                context: name.to_string(),
                message,
            }
        })?;
        let selectors = auxiliaries(vars, name, "s", segments.len(), VarKind::Binary)?;
        let weights = if formulation == SegmentFormulation::ConvexCombination {
            auxiliaries(vars, name, "w", segments.len() + 1, VarKind::Continuous)?
        } else {
            Vec::new()
        };
        let sel = SegmentSelection {
            x,
            y,
            segments: segments.to_vec(),
            selectors,
            weights,
            formulation,
        };
        if formulation == SegmentFormulation::BigM {
            // Validates that every M is finite.
            let mut rows = Vec::new();
            sel.lower(vars, &mut RowBuilder::new(&mut rows, name, Pass::Segment))?;
        }
        Ok(sel)
    }

    /// Breakpoints `b_0 … b_K` (for contiguous segments).
    pub fn breakpoints(&self) -> Vec<f64> {
        std::iter::once(self.segments[0].lo)
            .chain(self.segments.iter().map(|s| s.hi))
            .collect()
    }

    /// The domain the selection implies for `x` and `y`, intersected with their bounds.
    fn domain(&self, vars: &VarStore) -> ((f64, f64), (f64, f64)) {
        let (xl, xh) = vars.bounds(self.x);
        let (yl, yh) = vars.bounds(self.y);
        let (first, last) = self.span();
        let (xl, xh) = (xl.max(first), xh.min(last));
        let mut fmin = f64::INFINITY;
        let mut fmax = f64::NEG_INFINITY;
        for s in &self.segments {
            for v in [s.value(s.lo.max(xl).min(xh)), s.value(s.hi.min(xh).max(xl))] {
                fmin = fmin.min(v);
                fmax = fmax.max(v);
            }
        }
        ((xl, xh), (yl.max(fmin), yh.min(fmax)))
    }

    /// `(λ_0⁻, λ_{K−1}⁺)`: the left end of the first segment and the right end of the last.
    fn span(&self) -> (f64, f64) {
        (
            self.segments[0].lo,
            self.segments[self.segments.len() - 1].hi,
        )
    }

    /// The big-M formulation: the domain row, then per segment `s_k ⇒ x ∈ [λ_k⁻, λ_k⁺]` and
    /// `s_k ⇒ y − m_k x = n_k`, with M over the domain the selection implies.
    fn lower_big_m(&self, vars: &VarStore, out: &mut RowBuilder<'_>) -> Result<()> {
        let name = out.source();
        let ((xl, xh), (yl, yh)) = self.domain(vars);
        let (first, last) = self.span();
        out.row(vec![(self.x.index(), 1.0)], first, last, "domain");
        let bounds = |v: Var| {
            if v == self.x {
                (xl, xh)
            } else if v == self.y {
                (yl, yh)
            } else {
                vars.bounds(v)
            }
        };
        for (k, seg) in self.segments.iter().enumerate() {
            let z = self.selectors[k];
            let source = format!("{name}[{k}]");
            let implied = |constraint| Implication {
                indicator: z,
                activation: Activation::OnOne,
                constraint,
                explicit_m: None,
            };
            let in_seg = implied(LinExpr::from(self.x).in_range(seg.lo, seg.hi));
            let on_line = implied(
                (LinExpr::from(self.y) - seg.slope * self.x).in_range(seg.intercept, seg.intercept),
            );
            for (imp, what) in [(in_seg, "x-"), (on_line, "y-")] {
                let m: BigM = imp.big_m_over(vars, name, bounds)?;
                imp.emit(m, out, &source, what);
            }
        }
        Ok(())
    }

    /// `f(b_i)` at every breakpoint.
    fn breakpoint_values(&self, b: &[f64]) -> Vec<f64> {
        (0..b.len())
            .map(|i| {
                if i == 0 {
                    self.segments[0].value(b[0])
                } else {
                    self.segments[i - 1].value(b[i])
                }
            })
            .collect()
    }

    /// The convex-combination formulation: `Σ w_i = 1`, `x = Σ w_i b_i`, `y = Σ w_i f(b_i)`, and
    /// the adjacency rows `w_i ≤ s_{i−1} + s_i`.
    fn lower_convex_combination(&self, out: &mut RowBuilder<'_>) {
        let name = out.source();
        let b = self.breakpoints();
        let w = &self.weights;
        let k_last = self.segments.len() - 1;
        let fvals = self.breakpoint_values(&b);
        out.row(
            w.iter().map(|v| (v.index(), 1.0)).collect(),
            1.0,
            1.0,
            "weights-sum",
        );
        let mut xr: Vec<(usize, f64)> = vec![(self.x.index(), 1.0)];
        xr.extend(w.iter().zip(&b).map(|(v, bi)| (v.index(), -bi)));
        out.row(xr, 0.0, 0.0, "weights-x");
        let mut yr: Vec<(usize, f64)> = vec![(self.y.index(), 1.0)];
        yr.extend(w.iter().zip(&fvals).map(|(v, fi)| (v.index(), -fi)));
        out.row(yr, 0.0, 0.0, "weights-y");
        for (i, wi) in w.iter().enumerate() {
            let mut r = vec![(wi.index(), 1.0)];
            if i > 0 {
                r.push((self.selectors[i - 1].index(), -1.0));
            }
            if i <= k_last {
                r.push((self.selectors[i].index(), -1.0));
            }
            let origin = out.provenance(&format!("{name}[{i}]"), "adjacent");
            out.push(Row::new(r, f64::NEG_INFINITY, 0.0, origin));
        }
    }

    /// Violation of the original meaning: exactly one selector set (rounded), `x` in its segment
    /// and `y = f(x)` on it.
    pub fn violation(&self, values: &[f64]) -> f64 {
        let get = |v: Var| values.get(v.index()).copied().unwrap_or(f64::NAN);
        let chosen: Vec<usize> = (0..self.selectors.len())
            .filter(|&k| get(self.selectors[k]) > 0.5)
            .collect();
        if chosen.len() != 1 {
            return 1.0;
        }
        let seg = &self.segments[chosen[0]];
        let (x, y) = (get(self.x), get(self.y));
        if x.is_nan() || y.is_nan() {
            return f64::INFINITY;
        }
        let out = (seg.lo - x).max(x - seg.hi).max(0.0);
        out.max((y - seg.value(x)).abs())
    }
}

impl Reformulation for SegmentSelection {
    fn name(&self) -> &'static str {
        "segment"
    }
    fn pass(&self) -> Pass {
        Pass::Segment
    }
    fn lower(&self, vars: &VarStore, out: &mut RowBuilder<'_>) -> Result<()> {
        let one: Vec<(usize, f64)> = self.selectors.iter().map(|s| (s.index(), 1.0)).collect();
        out.row(one, 1.0, 1.0, "select-one");
        match self.formulation {
            SegmentFormulation::BigM => self.lower_big_m(vars, out)?,
            SegmentFormulation::ConvexCombination => self.lower_convex_combination(out),
        }
        Ok(())
    }
    fn violation(&self, x: &[f64]) -> f64 {
        SegmentSelection::violation(self, x)
    }
    fn describe(&self, vars: &VarStore, _name: &str) -> String {
        let (x, y) = (vars.name(self.x), vars.name(self.y));
        let mut b = format!(
            "{y} = f({x}) by {}, {} segment(s)",
            self.formulation.name(),
            self.segments.len()
        );
        for (k, seg) in self.segments.iter().enumerate() {
            let _ = write!(
                b,
                "\n      {}: {x} in [{}, {}] => {y} = {}",
                vars.name(self.selectors[k]),
                num(seg.lo),
                num(seg.hi),
                terms(&[(x.to_string(), seg.slope)], seg.intercept)
            );
        }
        b
    }
}
