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
//! previous step's regions whose heights can come within the S17 threshold of `r`'s). An exact
//! extended formulation, off by default (`ContactFormulation::region_transitions`,
//! `contact/parts/transitions.rs`), adds one continuous `y[j,r',r]` per pair of regions a leg can
//! step between, transport rows, `δ_j ≥ Σ_{apart} y` and per-pair displacement bounds.
//!
//! The model is declared by named parts ([`ContactParts`], `contact/parts/`): one per group of
//! rows above, each replaceable.
//!
//! Phase windows (cheap, exact): a step of movable block β can only swing in phases
//! `[(β−1)·m + 1, N_t − (B−β)·m]`, `m = ⌈n / largest swing group⌉`; `T` outside is fixed to 0 by bounds.

use super::gait_vars::GaitVars;
use super::reachability::Reachability;
use super::yaw::YawGrid;
use modeling::{LinExpr, Model, Solution, Var};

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
