//! The stage-1 MICP of one plan, declared in the `modeling` DSL (FORMULATION.md §2.3–§2.4 with the
//! Decisions at its top). Nothing here writes a big-M row by hand: region assignment and the
//! height indicators are `modeling` implications, the sin/cos are segment selections, β = T·δ is
//! an exact product and the terrain cost σ² an exact integer square.
//!
//! Indexing: `n` legs; step `j = 0..n−1` is the fixed initial stance (data, not variables);
//! movable steps `j = n..n+N_f−1`; leg `ℓ(j) = j mod n`; block `b(j) = j / n`; phases
//! `k = 1..N_t` with `N_t = N_f`.
//!
//! | label | constraint | here |
//! |---|---|---|
//! | S1 | initial stance | constants |
//! | S2 | one yaw per block | one `yaw[b]`, `cos[b]`, `sin[b]` per block |
//! | S3 | piecewise-linear sin/cos | `cos_sel[b]`, `sin_sel[b]` segment selections ([`YawGrid`]) |
//! | S4 | sector consistency | `sector[b].cos[q]`, `sector[b].sin[q]` (by interval overlap) |
//! | S5 | sector transitions | omitted: implied by S11 (every segment is wider than the yaw step) |
//! | S6 | octagon | `octagon[b,k]` |
//! | S7 | trunk = block centroid | affine expressions `p_b` |
//! | S8 | nominal foot | affine expressions `r_nom_j` |
//! | S9 | shape box | `shape[j].x/.y` |
//! | S10 | reach box | `reach[j].x/.y` |
//! | S11 | yaw rate | `yaw_rate[b]` |
//! | S12 | step height | bounds of `dz[j]` with `height[j]: dz = z_j − z_{j−n}` |
//! | S13 | safe regions | `region[j,r].e[h]`, `region[j,r].plane` implications, `region_one[j]` |
//! | S14 | gait assignment | `gait_one[j]`, `first` (`T[n,1] = 1`), `t_j = Σ k T[j,k]` |
//! | S15 | ordering | `order[j,j']`, `gap[j]` |
//! | S16 | simultaneous swings | `swing[j,j',k]` for every pair of legs that may not swing together |
//! | S17 | terrain indicators | `up_on[j]`, `up_off[j]`, `down_on[j]`, `down_off[j]`, `delta[j]` |
//! | S18 | β = T·δ | products `beta[j,k]`; valid equality `beta_sum[j]: Σ_k β = δ` (Decision 8) |
//! | J₁ | objective | goal, relative, `q_t Σ t`, `q_d Σ τ_k` with `tau[k] = σ_k²` exact (Decision 8) |
//!
//! Region pruning (default, exact; [`Reachability`]): step `j` gets `H[j,r]` only for the regions
//! it can reach within the horizon from the start stance (S7–S12 propagated as intervals), none
//! when one region is left (its rows are then plain constraints); `x_j, y_j, z_j` and `dz[j]` are
//! bounded by the reachable regions clipped to the reach box, so every big-M shrinks with them.
//! Two families of valid rows come with it: `region_box[j]` (`Σ_r H_r x_r^lo ≤ x_j ≤ Σ_r H_r
//! x_r^hi`, also y and z) and `height_link[j,r]` (`δ_j ≥ H_{j,r} − Σ_{r'} H_{j−n,r'}` over the
//! previous step's regions whose heights can come within the S17 threshold of `r`'s).
//!
//! Phase windows (cheap, exact): a step of movable block β can only swing in phases
//! `[(β−1)·m + 1, N_t − (B−β)·m]`, `m = ⌈n / largest swing group⌉`; `T` outside is fixed to 0 by bounds.

use super::reachability::Reachability;
use super::symmetry::{FirstPhaseRule, FirstSwing};
use super::yaw::YawGrid;
use crate::error::PlannerError;
use crate::robot::Robot;
use crate::scenario::{ContactSettings, Region};
use modeling::{
    square, sum, Activation, LinExpr, Model, QuadExpr, SegmentFormulation, Solution, Var,
};

/// Switches between equivalent formulations of the stage-1 model (same feasible plans, same optimum).
/// The default is the strongest measured: exact σ², the valid equality, phase windows, big-M
/// segments and the swing-pattern gait encoding (steps.json: 8.9 s against 41.6 s with the matrix
/// encoding on our branch-and-bound).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ContactFormulation {
    /// Write `q_d σ_k²` as `q_d τ_k` with exact secant rows (Decision 8) instead of a quadratic term.
    pub exact_terrain_square: bool,
    /// Add the valid equality `Σ_k β_jk = δ_j` (Decision 8).
    pub beta_sum_equality: bool,
    /// Fix `T` to 0 outside each block's phase window.
    pub phase_windows: bool,
    /// Matrix encoding: a phase may only be used if the one before it is (`Σ_i T_{i,k+1} ≤
    /// n·Σ_i T_{i,k}`); removes solutions with empty phases, which are never optimal.
    pub no_empty_phases: bool,
    /// Formulation of the sin/cos segment selections.
    pub segments: SegmentFormulation,
    /// Per-step region pruning by reachability ([`Reachability`]): a step gets a region binary
    /// only for the regions it can reach within the horizon (none when one is left), and its
    /// position bounds come from those regions. Exact (same feasible plans); off = every step gets
    /// a binary for every region and the bounds of the whole map.
    /// It assumes the reach, shape, yaw-rate and step-height rows (S9–S12) stay in the model: a
    /// customization that removes them must turn pruning off.
    pub region_pruning: bool,
    /// With pruning, add the valid rows `Σ_r H_r x_r^lo ≤ x_j ≤ Σ_r H_r x_r^hi` (and y, z) from
    /// the boxes of the reachable regions ([`StepReach::boxes`](super::StepReach::boxes)).
    pub region_box_rows: bool,
    /// With pruning, add `δ_j ≥ H_{j,r} − Σ_{r'} H_{j−n,r'}` over the regions `r'` of the same
    /// leg's previous step whose heights can come within the S17 threshold of region `r`'s
    /// (valid: landing on `r` from any other region changes the height).
    pub height_links: bool,
    /// Gait encoding: the paper's transition matrix or per-block swing patterns.
    pub gait: GaitEncoding,
    /// Which leg the first plan's first phase must contain: the valid mirror-symmetry row
    /// (default), the paper's `T₁₁ = 1`, or nothing ([`FirstSwing`]).
    pub first_swing: FirstSwing,
}

/// How the gait is encoded (both give the same feasible gaits and the same optimum).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum GaitEncoding {
    /// The paper's `N_f × N_t` transition matrix `T` (S14–S16).
    Matrix,
    /// One binary per movable block and admissible ordered partition of its legs (Decision 8).
    Patterns,
    /// Patterns for robots with at most four legs (fastest measured on LittleDog), the matrix
    /// for more (the default). Measured on the campaign's 26 hexapod stairs and turn scenarios
    /// (one plan, 20 s limit, outer approximation): matrix 26/26 planned, median 1.17 s;
    /// patterns 2/26 (23/26 with `T₁₁ = 1`).
    #[default]
    Auto,
}

impl GaitEncoding {
    /// The encoding used for `robot`: [`GaitEncoding::Auto`] resolved by leg count, and
    /// patterns replaced by the matrix when the robot has more than [`MAX_PATTERNS`] per block.
    pub fn resolve(self, robot: &Robot) -> GaitEncoding {
        let patterns_ok = || swing_patterns(robot, MAX_PATTERNS).is_some();
        match self {
            GaitEncoding::Auto if robot.legs.len() <= 4 && patterns_ok() => GaitEncoding::Patterns,
            GaitEncoding::Patterns if patterns_ok() => GaitEncoding::Patterns,
            _ => GaitEncoding::Matrix,
        }
    }
}

impl Default for ContactFormulation {
    fn default() -> Self {
        ContactFormulation {
            exact_terrain_square: true,
            beta_sum_equality: true,
            phase_windows: true,
            no_empty_phases: false,
            region_pruning: true,
            region_box_rows: true,
            height_links: true,
            segments: SegmentFormulation::BigM,
            gait: GaitEncoding::Auto,
            first_swing: FirstSwing::Auto,
        }
    }
}

impl ContactFormulation {
    /// The formulation exactly as FORMULATION.md §2 writes it (quadratic σ², no valid equality,
    /// no phase windows): the baseline for comparisons.
    pub fn plain() -> Self {
        ContactFormulation {
            exact_terrain_square: false,
            beta_sum_equality: false,
            phase_windows: false,
            no_empty_phases: false,
            region_pruning: false,
            region_box_rows: false,
            height_links: false,
            segments: SegmentFormulation::BigM,
            gait: GaitEncoding::Matrix,
            first_swing: FirstSwing::FirstLeg,
        }
    }
}

/// Inputs of one stage-1 plan.
#[derive(Clone, Debug)]
pub struct PlanInput<'a> {
    /// The robot.
    pub robot: &'a Robot,
    /// The safe regions.
    pub regions: &'a [Region],
    /// The fixed initial stance, one `[x, y, z]` per leg.
    pub start: Vec<[f64; 3]>,
    /// Trunk yaw of the initial stance.
    pub start_yaw: f64,
    /// Goal stance, one `[x, y, z]` per leg.
    pub goal: Vec<[f64; 3]>,
    /// Goal yaw.
    pub goal_yaw: f64,
    /// Movable steps `N_f` (a multiple of the number of legs).
    pub steps: usize,
    /// Weights and thresholds.
    pub settings: &'a ContactSettings,
    /// Formulation switches.
    pub formulation: ContactFormulation,
    /// Legs that swung in the last phase of the previous receding plan (empty for the first
    /// plan). They may not swing in this plan's first phase (S15 across plans), and the
    /// first-phase rule of [`ContactFormulation::first_swing`] applies to the first plan only.
    pub last_swing: Vec<usize>,
}

/// The declared model of one plan and the handles needed to read a solution.
#[derive(Clone, Debug)]
pub struct ContactModel {
    /// The model.
    pub model: Model,
    /// Number of legs.
    pub legs: usize,
    /// Movable steps.
    pub steps: usize,
    /// Phases `N_t`.
    pub phases: usize,
    /// Foot position variables `[x, y, z]` of movable step `i` (global step `n + i`).
    pub feet: Vec<[Var; 3]>,
    /// Yaw of movable block `b` (index 0 = first movable block).
    pub yaw: Vec<Var>,
    /// Region binaries of movable step `i`, one per entry of `region_ids[i]` (empty when the step
    /// has a single reachable region, which needs no binary).
    pub region: Vec<Vec<Var>>,
    /// The regions (indices into the scenario's regions) movable step `i` may use: all of them
    /// without pruning, the reachable ones with it.
    pub region_ids: Vec<Vec<usize>>,
    /// The reachability analysis behind the pruning (`None` when pruning is off).
    pub reachability: Option<Reachability>,
    /// The phase of each movable step, as an affine expression of the gait variables.
    pub phase: Vec<LinExpr>,
    /// Height-change indicator `δ_i`.
    pub delta: Vec<Var>,
    /// The yaw grid used.
    pub yaw_grid: YawGrid,
    /// The fixed initial stance of this plan, one `[x, y, z]` per leg.
    pub start: Vec<[f64; 3]>,
    /// The trunk yaw of the initial stance.
    pub start_yaw: f64,
}

impl ContactModel {
    /// Declares the MICP of one plan.
    pub fn build(input: &PlanInput) -> Result<ContactModel, PlannerError> {
        build(input)
    }

    /// The region (index into the scenario's regions) movable step `i` stands on in `sol`: the
    /// one whose binary is largest, or the only one the step may use.
    pub fn region_of(&self, i: usize, sol: &Solution) -> usize {
        let ids = &self.region_ids[i];
        if self.region[i].is_empty() {
            return ids.first().copied().unwrap_or(0);
        }
        self.region[i]
            .iter()
            .zip(ids)
            .max_by(|a, b| sol.value(*a.0).total_cmp(&sol.value(*b.0)))
            .map(|(_, &r)| r)
            .unwrap_or(0)
    }
}

fn build(input: &PlanInput) -> Result<ContactModel, PlannerError> {
    let robot = input.robot;
    let n = robot.legs.len();
    let nf = input.steps;
    if n == 0
        || nf == 0
        || !nf.is_multiple_of(n)
        || input.start.len() != n
        || input.goal.len() != n
        || input.regions.is_empty()
    {
        return Err(PlannerError::InvalidField {
            field: "horizon.steps".into(),
            message: format!("{nf} movable steps for {n} legs: must be a positive multiple of the number of legs"),
        });
    }
    let blocks = nf / n;
    let s = input.settings;
    let fm = input.formulation;
    let mut m = Model::new(format!("contact_n{n}_nf{nf}"));

    // Honest bounds: every foot lies in some region, so in the regions' bounding box.
    let (mut xl, mut xh, mut yl, mut yh, mut zl, mut zh) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for r in input.regions {
        for v in r.vertices() {
            xl = xl.min(v[0]);
            xh = xh.max(v[0]);
            yl = yl.min(v[1]);
            yh = yh.max(v[1]);
            zl = zl.min(v[2]);
            zh = zh.max(v[2]);
        }
    }
    // The start stance may sit a hair off its plane (explicit feet, or a previous plan's
    // solution): its heights join the height range so that `dz` can absorb it.
    for p in &input.start {
        zl = zl.min(p[2]);
        zh = zh.max(p[2]);
    }

    // ---- yaw per block (S2, S3) ----
    let grid = YawGrid::new(input.start_yaw, blocks, robot.max_yaw_change);
    let mut yaw: Vec<Var> = Vec::with_capacity(blocks);
    let mut cosv: Vec<LinExpr> = vec![LinExpr::constant(input.start_yaw.cos())];
    let mut sinv: Vec<LinExpr> = vec![LinExpr::constant(input.start_yaw.sin())];
    let mut yaw_e: Vec<LinExpr> = vec![LinExpr::constant(input.start_yaw)];
    for b in 1..=blocks {
        let th = m.continuous(format!("yaw[{b}]"), grid.lo, grid.hi)?;
        let c = m.continuous(format!("cos[{b}]"), -1.0, 1.0)?;
        let sn = m.continuous(format!("sin[{b}]"), -1.0, 1.0)?;
        let cs = m.add_segment_selection(format!("cos_sel[{b}]"), th, c, &grid.cos, fm.segments)?;
        let ss =
            m.add_segment_selection(format!("sin_sel[{b}]"), th, sn, &grid.sin, fm.segments)?;
        // S4: a cos segment needs an overlapping sin segment and vice versa.
        let pairs = grid.overlapping();
        let swapped: Vec<(usize, usize)> = pairs.iter().map(|&(q, p)| (p, q)).collect();
        for (tag, own, other, links) in [
            ("cos", &cs.selectors, &ss.selectors, &pairs),
            ("sin", &ss.selectors, &cs.selectors, &swapped),
        ] {
            for (q, &v) in own.iter().enumerate() {
                let partners = sum(links
                    .iter()
                    .filter(|(a, _)| *a == q)
                    .map(|&(_, p)| other[p]));
                m.add_constraint(format!("sector[{b}].{tag}[{q}]"), v.leq(partners))?;
            }
        }
        // S6: octagon. It must stay a redundant tightening: each side's radius is raised to the
        // support of the piecewise-linear (cos, sin) curve in its direction when `ρ` is smaller
        // (the curve's corners are (±1, ±(π/2 − 1)) and (±(π/2 − 1), ±1)).
        let sides = s.octagon_sides;
        let corner = std::f64::consts::FRAC_PI_2 - 1.0;
        for k in 0..sides {
            let a = 2.0 * std::f64::consts::PI * k as f64 / sides as f64;
            let (ca, sa) = (a.cos(), a.sin());
            let support = ca.abs() + corner * sa.abs();
            let support = support.max(corner * ca.abs() + sa.abs());
            m.add_constraint(
                format!("octagon[{b},{k}]"),
                (ca * c + sa * sn).leq(s.octagon_radius.max(support)),
            )?;
        }
        // S11: yaw rate.
        m.add_constraint(
            format!("yaw_rate[{b}]"),
            (th - yaw_e[b - 1].clone()).in_range(-robot.max_yaw_change, robot.max_yaw_change),
        )?;
        yaw.push(th);
        yaw_e.push(th.into());
        cosv.push(c.into());
        sinv.push(sn.into());
    }

    // ---- per-step reachability (region pruning) ----
    let reach = if fm.region_pruning {
        Some(Reachability::analyse(input, &grid)?)
    } else {
        None
    };

    // ---- footsteps (S1, S7, S8) ----
    let mut feet: Vec<[Var; 3]> = Vec::with_capacity(nf);
    // Position expressions of every step (initial ones are constants).
    let mut pos: Vec<[LinExpr; 3]> = input
        .start
        .iter()
        .map(|p| p.map(LinExpr::constant))
        .collect();
    for i in 0..nf {
        let j = n + i;
        let ([x0, x1], [y0, y1], [z0, z1]) = match &reach {
            Some(rc) => {
                let st = &rc.steps[i];
                ([st.x.lo, st.x.hi], [st.y.lo, st.y.hi], [st.z.lo, st.z.hi])
            }
            None => ([xl, xh], [yl, yh], [zl, zh]),
        };
        let x = m.continuous(format!("f[{j}].x"), x0, x1)?;
        let y = m.continuous(format!("f[{j}].y"), y0, y1)?;
        let z = m.continuous(format!("f[{j}].z"), z0, z1)?;
        feet.push([x, y, z]);
        pos.push([x.into(), y.into(), z.into()]);
    }
    let centroid = |b: usize, axis: usize| -> LinExpr {
        sum((0..n).map(|l| pos[b * n + l][axis].clone())) * (1.0 / n as f64)
    };
    let r_nom = |b: usize, l: usize| -> [LinExpr; 2] {
        let leg = &robot.legs[l];
        let (cp, sp) = (leg.hip_angle.cos(), leg.hip_angle.sin());
        let rad = leg.hip_radius;
        [
            centroid(b, 0) + rad * cp * cosv[b].clone() - rad * sp * sinv[b].clone(),
            centroid(b, 1) + rad * sp * cosv[b].clone() + rad * cp * sinv[b].clone(),
        ]
    };

    for i in 0..nf {
        let j = n + i;
        let (b, l) = (j / n, j % n);
        let own = r_nom(b, l);
        let prev = r_nom(b - 1, l);
        for (axis, tag) in [(0, "x"), (1, "y")] {
            // S9: shape box about the own block's nominal point.
            m.add_constraint(
                format!("shape[{j}].{tag}"),
                (pos[j][axis].clone() - own[axis].clone())
                    .in_range(-robot.shape_half_side, robot.shape_half_side),
            )?;
            // S10: reach box about the previous block's nominal point.
            m.add_constraint(
                format!("reach[{j}].{tag}"),
                (pos[j][axis].clone() - prev[axis].clone())
                    .in_range(-robot.reach_half_side, robot.reach_half_side),
            )?;
        }
    }

    // ---- safe regions (S13) ----
    // With pruning, a step with a single reachable region gets that region's rows directly.
    let mut region: Vec<Vec<Var>> = Vec::with_capacity(nf);
    let mut region_ids: Vec<Vec<usize>> = Vec::with_capacity(nf);
    for i in 0..nf {
        let j = n + i;
        let ids: Vec<usize> = match &reach {
            Some(rc) => rc.steps[i].regions.clone(),
            None => (0..input.regions.len()).collect(),
        };
        let [x, y, z] = feet[i];
        if reach.is_some() && ids.len() == 1 {
            let r = ids[0];
            let reg = &input.regions[r];
            for (e, hs) in reg.halfspaces().iter().enumerate() {
                m.add_constraint(
                    format!("region[{j},{r}].e[{e}]"),
                    (hs.a[0] * x + hs.a[1] * y).leq(hs.b),
                )?;
            }
            let nrm = reg.normal();
            m.add_constraint(
                format!("region[{j},{r}].plane"),
                (nrm[0] * x + nrm[1] * y + nrm[2] * z).equals(reg.plane_offset()),
            )?;
            region.push(Vec::new());
            region_ids.push(ids);
            continue;
        }
        let h = ids
            .iter()
            .map(|r| m.binary(format!("H[{j},{r}]")))
            .collect::<Result<Vec<_>, _>>()?;
        m.add_constraint(
            format!("region_one[{j}]"),
            sum(h.iter().copied()).equals(1.0),
        )?;
        // Valid rows from the regions' clipped boxes (with pruning): x_j between Σ_r H_r x_r^lo
        // and Σ_r H_r x_r^hi, and likewise y, z (exact for horizontal regions: z = Σ_r H_r h_r).
        if let (Some(rc), true) = (&reach, fm.region_box_rows) {
            let boxes = &rc.steps[i].boxes;
            for (axis, (tag, v)) in [("x", x), ("y", y), ("z", z)].into_iter().enumerate() {
                let lo = sum(h.iter().zip(boxes).map(|(&hk, b)| b[axis].lo * hk));
                let hi = sum(h.iter().zip(boxes).map(|(&hk, b)| b[axis].hi * hk));
                m.add_constraint(
                    format!("region_box[{j}].{tag}.lo"),
                    (LinExpr::from(v) - lo).geq(0.0),
                )?;
                m.add_constraint(
                    format!("region_box[{j}].{tag}.hi"),
                    (LinExpr::from(v) - hi).leq(0.0),
                )?;
            }
        }
        for (k, &r) in ids.iter().enumerate() {
            let reg = &input.regions[r];
            for (e, hs) in reg.halfspaces().iter().enumerate() {
                m.add_implication(
                    format!("region[{j},{r}].e[{e}]"),
                    h[k],
                    Activation::OnOne,
                    (hs.a[0] * x + hs.a[1] * y).leq(hs.b),
                )?;
            }
            let nrm = reg.normal();
            m.add_implication(
                format!("region[{j},{r}].plane"),
                h[k],
                Activation::OnOne,
                (nrm[0] * x + nrm[1] * y + nrm[2] * z).equals(reg.plane_offset()),
            )?;
        }
        region.push(h);
        region_ids.push(ids);
    }

    // ---- terrain indicators (S12, S17) ----
    let dz_lo = (-robot.max_step_height_change).max(zl - zh);
    let dz_hi = robot.max_step_height_change.min(zh - zl);
    let (kappa, gz) = (s.height_scale, s.height_threshold);
    let mut delta: Vec<Var> = Vec::with_capacity(nf);
    for i in 0..nf {
        let j = n + i;
        // With pruning, the step's and the previous step's height ranges bound dz (S12 ∩ ranges).
        let (lo, hi) = match &reach {
            Some(rc) => {
                let now = rc.steps[i].z;
                let before = if i >= n {
                    rc.steps[i - n].z
                } else {
                    let z0 = input.start[i][2];
                    super::reachability::Interval { lo: z0, hi: z0 }
                };
                let lo = (now.lo - before.hi).max(-robot.max_step_height_change);
                let hi = (now.hi - before.lo).min(robot.max_step_height_change);
                (lo.min(hi), hi.max(lo))
            }
            None => (dz_lo, dz_hi),
        };
        let dz = m.continuous(format!("dz[{j}]"), lo, hi)?;
        m.add_constraint(
            format!("height[{j}]"),
            (LinExpr::from(dz) - pos[j][2].clone() + pos[j - n][2].clone()).equals(0.0),
        )?;
        let up = m.binary(format!("up[{j}]"))?;
        let down = m.binary(format!("down[{j}]"))?;
        let u = kappa * dz;
        m.add_implication(
            format!("up_on[{j}]"),
            up,
            Activation::OnOne,
            u.clone().geq(gz),
        )?;
        m.add_implication(
            format!("up_off[{j}]"),
            up,
            Activation::OnZero,
            u.clone().leq(gz),
        )?;
        m.add_implication(
            format!("down_on[{j}]"),
            down,
            Activation::OnOne,
            u.clone().leq(-gz),
        )?;
        m.add_implication(
            format!("down_off[{j}]"),
            down,
            Activation::OnZero,
            u.geq(-gz),
        )?;
        let d = m.continuous(format!("delta[{j}]"), 0.0, 1.0)?;
        m.add_constraint(
            format!("delta[{j}]"),
            (LinExpr::from(d) - up - down).equals(0.0),
        )?;
        delta.push(d);
    }

    // ---- height links (with pruning): a foot that lands on a region whose heights cannot come
    // within the S17 threshold of any region the same leg may have left changes height ----
    if let (Some(rc), true) = (&reach, fm.height_links) {
        let thr = gz / kappa + super::reachability::REACH_TOL;
        let apart = |a: super::reachability::Interval, b: super::reachability::Interval| {
            a.lo - b.hi > thr || b.lo - a.hi > thr
        };
        // H of movable step i's k-th region: its binary, or the constant 1 for a single region.
        let h_of = |i: usize, k: usize| -> LinExpr {
            match region[i].get(k) {
                Some(&v) => v.into(),
                None => LinExpr::constant(1.0),
            }
        };
        for i in 0..nf {
            let j = n + i;
            let st = &rc.steps[i];
            for (k, &r) in region_ids[i].iter().enumerate() {
                let zr = st.boxes[k][2];
                // A fixed previous foot (start stance, or a single region) that is compatible
                // makes the row trivial: skip it.
                let compatible: LinExpr = if i < n {
                    let z0 = input.start[i][2];
                    if !apart(zr, super::reachability::Interval { lo: z0, hi: z0 }) {
                        continue;
                    }
                    LinExpr::new()
                } else {
                    let prev = &rc.steps[i - n];
                    let ks: Vec<usize> = (0..region_ids[i - n].len())
                        .filter(|&k2| !apart(zr, prev.boxes[k2][2]))
                        .collect();
                    if region[i - n].is_empty() && !ks.is_empty() {
                        continue;
                    }
                    sum(ks.into_iter().map(|k2| h_of(i - n, k2)))
                };
                // δ_j ≥ H_{j,r} − Σ_{r' compatible} H_{j−n,r'}.
                let row = LinExpr::from(delta[i]) - h_of(i, k) + compatible;
                m.add_constraint(format!("height_link[{j},{r}]"), row.geq(0.0))?;
            }
        }
    }

    // ---- gait (S14, S15, S16, S18) and its terms of J₁ ----
    // The pattern encoding needs the patterns enumerated; for robots with very many (more than
    // MAX_PATTERNS per block) the matrix encoding is used instead.
    let first = FirstPhase {
        last_swing: &input.last_swing,
        rule: if input.last_swing.is_empty() {
            fm.first_swing.rule(input)
        } else {
            None
        },
    };
    let gait = match fm.gait.resolve(robot) {
        GaitEncoding::Patterns => pattern_gait(&mut m, robot, nf, &delta, s, &first)?,
        _ => matrix_gait(&mut m, robot, nf, &delta, s, fm, &first)?,
    };

    // ---- objective J₁ (§2.4) ----
    let w = s.goal_weights;
    let mut obj = gait.cost;
    let last = blocks;
    for l in 0..n {
        let j = last * n + l;
        let g = input.goal[l];
        obj += w[0] * square(pos[j][0].clone() - g[0])
            + w[1] * square(pos[j][1].clone() - g[1])
            + w[2] * square(pos[j][2].clone() - g[2]);
        obj += w[3] * square(yaw_e[last].clone() - input.goal_yaw);
    }
    let qr = s.relative_weight;
    for i in 0..nf {
        let j = n + i;
        let (b, l) = (j / n, j % n);
        let own = r_nom(b, l);
        obj += qr * square(centroid(b, 0) - centroid(b - 1, 0));
        obj += qr * square(centroid(b, 1) - centroid(b - 1, 1));
        // Decision 1: the same r_nom index for x and y.
        obj += qr * square(pos[j][0].clone() - own[0].clone());
        obj += qr * square(pos[j][1].clone() - own[1].clone());
        obj += qr * square(yaw_e[b].clone() - yaw_e[b - 1].clone());
    }
    obj += s.time_weight * sum(gait.phase.iter().cloned());
    m.minimize(obj)?;
    Ok(ContactModel {
        model: m,
        legs: n,
        steps: nf,
        phases: nf,
        feet,
        yaw,
        region,
        region_ids,
        reachability: reach,
        phase: gait.phase,
        delta,
        yaw_grid: grid,
        start: input.start.clone(),
        start_yaw: input.start_yaw,
    })
}

/// The gait part of a model: each movable step's phase as an affine expression, and the gait's
/// terms of J₁ except `q_t Σ t` (i.e. the terrain cost).
struct GaitPart {
    phase: Vec<LinExpr>,
    cost: QuadExpr,
}

/// Groups of 3 or more legs that may not swing together although every smaller subset may
/// (empty for LittleDog and the hexapod); enumerated for robots of at most 12 legs.
fn minimal_forbidden_groups(robot: &Robot) -> Vec<Vec<usize>> {
    let n = robot.legs.len();
    if n > 12 {
        return Vec::new();
    }
    let mut out = Vec::new();
    for mask in 1u32..(1u32 << n) {
        if mask.count_ones() < 3 {
            continue;
        }
        let g: Vec<usize> = (0..n).filter(|b| mask & (1 << b) != 0).collect();
        if robot.can_swing_together(&g) {
            continue;
        }
        let all_smaller_allowed = (0..g.len()).all(|skip| {
            let sub: Vec<usize> = g
                .iter()
                .enumerate()
                .filter(|(i, _)| *i != skip)
                .map(|(_, &l)| l)
                .collect();
            robot.can_swing_together(&sub)
        });
        if all_smaller_allowed {
            out.push(g);
        }
    }
    out
}

/// The smallest number of phases a block needs: legs / largest swing group.
fn phases_per_block(robot: &Robot) -> usize {
    let n = robot.legs.len();
    let max_group = robot
        .swing_groups()
        .iter()
        .map(Vec::len)
        .max()
        .unwrap_or(1)
        .max(1);
    n.div_ceil(max_group)
}

/// What constrains a plan's first phase: the legs that swung last in the previous plan (S15
/// across plans) and, for the first plan, the rule of [`FirstSwing`].
struct FirstPhase<'a> {
    last_swing: &'a [usize],
    rule: Option<FirstPhaseRule>,
}

/// The paper's transition matrix `T` (S14–S16, S18, σ² of J₁).
fn matrix_gait(
    m: &mut Model,
    robot: &Robot,
    nf: usize,
    delta: &[Var],
    s: &ContactSettings,
    fm: ContactFormulation,
    first: &FirstPhase<'_>,
) -> Result<GaitPart, PlannerError> {
    let (last_swing, first) = (first.last_swing, first.rule);
    let n = robot.legs.len();
    let blocks = nf / n;
    let nt = nf;
    let per_block = phases_per_block(robot);
    let max_group = robot
        .swing_groups()
        .iter()
        .map(Vec::len)
        .max()
        .unwrap_or(1)
        .max(1);
    let mut gait: Vec<Vec<Option<Var>>> = Vec::with_capacity(nf);
    for i in 0..nf {
        let j = n + i;
        let beta = i / n + 1; // movable block, 1-based
        let (first, last) = if fm.phase_windows {
            (
                (beta - 1) * per_block + 1,
                nt.saturating_sub((blocks - beta) * per_block),
            )
        } else {
            (1, nt)
        };
        let row: Vec<Option<Var>> = (1..=nt)
            .map(|k| {
                if k >= first && k <= last {
                    m.binary(format!("T[{j},{k}]")).map(Some)
                } else {
                    Ok(None)
                }
            })
            .collect::<Result<_, modeling::ModelError>>()?;
        m.add_constraint(
            format!("gait_one[{j}]"),
            sum(row.iter().flatten().copied()).equals(1.0),
        )?;
        gait.push(row);
    }
    if last_swing.is_empty() {
        // First plan: the first-phase rule (FirstSwing), on the phase-1 column of T.
        let t1 = |l: usize| gait.get(l).and_then(|r| r.first()).copied().flatten();
        match first {
            Some(FirstPhaseRule::Leads(l)) => {
                if let Some(t) = t1(l) {
                    m.add_constraint("first", LinExpr::from(t).equals(1.0))?;
                }
            }
            Some(FirstPhaseRule::MirrorAfter { leg, mirror }) => {
                if let (Some(a), Some(b)) = (t1(leg), t1(mirror)) {
                    m.add_constraint("first_mirror", (LinExpr::from(b) - a).leq(0.0))?;
                }
            }
            None => {}
        }
    } else {
        // S15 across plans: a leg that swung last in the previous plan waits one phase.
        for &l in last_swing {
            if let Some(Some(t)) = gait.get(l).and_then(|r| r.first()) {
                m.add_constraint(format!("carry[{}]", n + l), LinExpr::from(*t).equals(0.0))?;
            }
        }
    }
    if fm.no_empty_phases {
        for k in 0..nt.saturating_sub(1) {
            let now = sum(gait.iter().filter_map(|row| row[k]));
            let next = sum(gait.iter().filter_map(|row| row[k + 1]));
            if !next.is_empty() {
                m.add_constraint(
                    format!("no_empty[{}]", k + 1),
                    (next - (n as f64) * now).leq(0.0),
                )?;
            }
        }
    }
    let phase: Vec<LinExpr> = gait
        .iter()
        .map(|row| {
            sum(row
                .iter()
                .enumerate()
                .filter_map(|(k, v)| v.map(|v| (k as f64 + 1.0) * v)))
        })
        .collect();
    for i in n..nf {
        let j = n + i;
        let block_start = (i / n - 1) * n;
        for ip in block_start..block_start + n {
            m.add_constraint(
                format!("order[{j},{}]", n + ip),
                (phase[i].clone() - phase[ip].clone()).geq(1.0),
            )?;
        }
        m.add_constraint(
            format!("gap[{j}]"),
            (phase[i].clone() - phase[i - n].clone()).geq(2.0),
        )?;
    }
    // S16 beyond pairs: a group whose pairs may all swing together but which is not allowed as a
    // whole (overlapping swing sets) gets `Σ_{l∈G} T_lk ≤ |G| − 1`.
    let groups = minimal_forbidden_groups(robot);
    for blk in 0..blocks {
        for g in &groups {
            for k in 0..nt {
                let ts: Option<Vec<Var>> = g.iter().map(|&l| gait[blk * n + l][k]).collect();
                if let Some(ts) = ts {
                    let name = g
                        .iter()
                        .map(|&l| (n + blk * n + l).to_string())
                        .collect::<Vec<_>>()
                        .join(",");
                    m.add_constraint(
                        format!("swing_group[{name},{}]", k + 1),
                        sum(ts.iter().copied()).leq(g.len() as f64 - 1.0),
                    )?;
                }
            }
        }
    }
    for blk in 0..blocks {
        for &(a, bb) in &robot.forbidden_pairs() {
            let (ia, ib) = (blk * n + a, blk * n + bb);
            for k in 0..nt {
                if let (Some(ta), Some(tb)) = (gait[ia][k], gait[ib][k]) {
                    m.add_constraint(
                        format!("swing[{},{},{}]", n + ia, n + ib, k + 1),
                        (ta + tb).leq(1.0),
                    )?;
                }
            }
        }
    }
    // S18: β = T·δ (exact products), σ_k = Σ_i β_ik, and the terrain cost q_d Σ σ_k².
    let mut beta_by_phase: Vec<Vec<Var>> = vec![Vec::new(); nt];
    for i in 0..nf {
        let j = n + i;
        let mut betas = Vec::new();
        for k in 0..nt {
            if let Some(t) = gait[i][k] {
                let b = m.add_product(format!("beta[{j},{}]", k + 1), t, delta[i])?;
                beta_by_phase[k].push(b);
                betas.push(b);
            }
        }
        if fm.beta_sum_equality {
            m.add_constraint(
                format!("beta_sum[{j}]"),
                (sum(betas.iter().copied()) - delta[i]).equals(0.0),
            )?;
        }
    }
    let mut cost = QuadExpr::new();
    for (k, betas) in beta_by_phase.iter().enumerate() {
        if betas.is_empty() {
            continue;
        }
        let sigma = sum(betas.iter().copied());
        if fm.exact_terrain_square {
            let tau =
                m.add_integer_square(format!("tau[{}]", k + 1), sigma, 0.0, max_group as f64)?;
            cost += s.terrain_weight * tau;
        } else {
            cost += s.terrain_weight * square(sigma);
        }
    }
    Ok(GaitPart { phase, cost })
}

/// Admissible ordered partitions of the legs into swing groups (each group a singleton or allowed
/// to swing together), at most `limit` of them; `None` when there are more.
pub fn swing_patterns(robot: &Robot, limit: usize) -> Option<Vec<Vec<Vec<usize>>>> {
    fn rec(
        robot: &Robot,
        left: &mut [usize],
        cur: &mut Vec<Vec<usize>>,
        out: &mut Vec<Vec<Vec<usize>>>,
        limit: usize,
    ) -> bool {
        if left.is_empty() {
            out.push(cur.clone());
            return out.len() <= limit;
        }
        // Every non-empty subset of the remaining legs that may swing together, as the next group.
        let k = left.len();
        for mask in 1u32..(1u32 << k) {
            let group: Vec<usize> = (0..k)
                .filter(|b| mask & (1 << b) != 0)
                .map(|b| left[b])
                .collect();
            if group.len() > 1 && !robot.can_swing_together(&group) {
                continue;
            }
            let rest: Vec<usize> = (0..k)
                .filter(|b| mask & (1 << b) == 0)
                .map(|b| left[b])
                .collect();
            let mut rest = rest;
            cur.push(group);
            let ok = rec(robot, &mut rest, cur, out, limit);
            cur.pop();
            if !ok {
                return false;
            }
        }
        true
    }
    let n = robot.legs.len();
    if n > 16 {
        return None;
    }
    let mut out = Vec::new();
    let ok = rec(
        robot,
        &mut (0..n).collect::<Vec<usize>>(),
        &mut Vec::new(),
        &mut out,
        limit,
    );
    ok.then_some(out)
}

/// Most patterns per block the pattern encoding accepts.
pub const MAX_PATTERNS: usize = 2000;

/// The per-block swing-pattern encoding (Decision 8): one binary per movable block and admissible
/// ordered partition of its legs into swing groups. A step's phase is its block's start phase
/// `S_β` plus its group's position; consecutive blocks may not swing a leg in adjacent phases; the
/// terrain cost `q_d Σ_g (Σ_{ℓ∈g} δ_ℓ)² = q_d (Σ_ℓ δ_ℓ + 2 Σ_{a<b same group} δ_a δ_b)` is exact,
/// with `w_ab ≥ Q_ab + δ_a + δ_b − 2`, `w_ab ≥ 0` for the product of the pair's "same group"
/// indicator `Q_ab` and the two δ (exact at integer points because `w_ab` is minimised).
fn pattern_gait(
    m: &mut Model,
    robot: &Robot,
    nf: usize,
    delta: &[Var],
    s: &ContactSettings,
    first: &FirstPhase<'_>,
) -> Result<GaitPart, PlannerError> {
    let (last_swing, first) = (first.last_swing, first.rule);
    let n = robot.legs.len();
    let blocks = nf / n;
    let patterns =
        swing_patterns(robot, MAX_PATTERNS).ok_or_else(|| PlannerError::InvalidField {
            field: "robot.swing_sets".into(),
            message: format!(
                "more than {MAX_PATTERNS} swing patterns per block: use the matrix gait encoding"
            ),
        })?;
    let nt = nf as f64;
    let mut phase: Vec<LinExpr> = vec![LinExpr::new(); nf];
    let mut cost = QuadExpr::new();
    let mut prev_end: Option<LinExpr> = None;
    for blk in 0..blocks {
        let b1 = blk + 1;
        let start = m.integer(format!("S[{b1}]"), 1.0, nt)?;
        let sel: Vec<Option<Var>> = patterns
            .iter()
            .enumerate()
            .map(|(p, pat)| {
                // First plan: the first group obeys the first-phase rule (FirstSwing). Later
                // plans: no leg that swung last in the previous plan is in the first group (S15
                // across plans).
                let excluded = if last_swing.is_empty() {
                    first.is_some_and(|r| !r.allows(&pat[0]))
                } else {
                    pat[0].iter().any(|l| last_swing.contains(l))
                };
                if blk == 0 && excluded {
                    Ok(None)
                } else {
                    m.binary(format!("P[{b1},{p}]")).map(Some)
                }
            })
            .collect::<Result<_, modeling::ModelError>>()?;
        m.add_constraint(
            format!("pattern_one[{b1}]"),
            sum(sel.iter().flatten().copied()).equals(1.0),
        )?;
        if blk == 0 {
            m.add_constraint("first", LinExpr::from(start).equals(1.0))?;
        }
        for l in 0..n {
            let i = blk * n + l;
            let offset = sum(patterns.iter().zip(&sel).filter_map(|(pat, v)| {
                let g = pat.iter().position(|grp| grp.contains(&l)).unwrap_or(0);
                v.map(|v| g as f64 * v)
            }));
            phase[i] = LinExpr::from(start) + offset;
        }
        let length = sum(patterns
            .iter()
            .zip(&sel)
            .filter_map(|(pat, v)| v.map(|v| pat.len() as f64 * v)));
        if let Some(end) = prev_end.take() {
            m.add_constraint(
                format!("order[{b1}]"),
                (LinExpr::from(start) - end).geq(0.0),
            )?;
            for l in 0..n {
                let i = blk * n + l;
                m.add_constraint(
                    format!("gap[{}]", n + i),
                    (phase[i].clone() - phase[i - n].clone()).geq(2.0),
                )?;
            }
        }
        prev_end = Some(LinExpr::from(start) + length);
        // Terrain cost of the block.
        cost += s.terrain_weight * sum((0..n).map(|l| delta[blk * n + l]));
        for a in 0..n {
            for b in a + 1..n {
                let same = sum(patterns.iter().zip(&sel).filter_map(|(pat, v)| {
                    let together = pat.iter().any(|g| g.contains(&a) && g.contains(&b));
                    if together {
                        *v
                    } else {
                        None
                    }
                }));
                if same.is_empty() {
                    continue;
                }
                let (ja, jb) = (n + blk * n + a, n + blk * n + b);
                let w = m.continuous(format!("pair[{ja},{jb}]"), 0.0, 1.0)?;
                m.add_constraint(
                    format!("pair[{ja},{jb}]"),
                    (LinExpr::from(w) - same - delta[blk * n + a] - delta[blk * n + b]).geq(-2.0),
                )?;
                cost += 2.0 * s.terrain_weight * w;
            }
        }
    }
    Ok(GaitPart { phase, cost })
}
