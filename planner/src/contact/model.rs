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
//! | S7 | trunk = block centroid | affine expressions `p_j`, recorded by the `trunk` part |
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
//! The model is declared by named parts ([`ContactParts`], `contact/parts/`): one per group of
//! rows above, each replaceable.
//!
//! Phase windows (cheap, exact): a step of movable block β can only swing in phases
//! `[(β−1)·m + 1, N_t − (B−β)·m]`, `m = ⌈n / largest swing group⌉`; `T` outside is fixed to 0 by bounds.

use super::parts::gait::{swing_patterns, GaitVars, MAX_PATTERNS};
use super::parts::ContactParts;
use super::reachability::Reachability;
use super::symmetry::FirstSwing;
use super::yaw::YawGrid;
use crate::error::PlannerError;
use crate::robot::Robot;
use crate::scenario::region::Region;
use crate::scenario::settings::ContactSettings;
use modeling::{LinExpr, Model, SegmentFormulation, Solution, Var};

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
    /// Height change `dz_i = z_j − z_{j−n}` (S12).
    pub dz: Vec<Var>,
    /// Height-change indicator `δ_i`.
    pub delta: Vec<Var>,
    /// The piecewise-linear cos of each block's yaw (block 0: the start yaw's, a constant).
    pub cos: Vec<LinExpr>,
    /// The piecewise-linear sin of each block's yaw (block 0: the start yaw's, a constant).
    pub sin: Vec<LinExpr>,
    /// The gait variables (`None` if the `gait` part was removed).
    pub gait: Option<GaitVars>,
    /// The yaw grid used.
    pub yaw_grid: YawGrid,
    /// The fixed initial stance of this plan, one `[x, y, z]` per leg.
    pub start: Vec<[f64; 3]>,
    /// The trunk yaw of the initial stance.
    pub start_yaw: f64,
}

impl ContactModel {
    /// Declares the MICP of one plan with the standard parts of `input.formulation`
    /// ([`ContactParts::from_formulation`]).
    pub fn build(input: &PlanInput) -> Result<ContactModel, PlannerError> {
        ContactParts::from_formulation(&input.formulation).build(input)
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
