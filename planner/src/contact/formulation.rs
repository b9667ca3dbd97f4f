//! The switches of the stage-1 formulation: [`ContactFormulation`] (equivalent formulations, the
//! same feasible plans and optimum), the gait encoding and the first-phase rule (FORMULATION.md
//! §2 and Decision 8). What each switch declares is in `contact/parts/`.

use super::patterns::{swing_patterns, MAX_PATTERNS};
use crate::robot::Robot;
use modeling::SegmentFormulation;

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
    /// Per-step region pruning by reachability ([`Reachability`](super::Reachability)): a step
    /// gets a region binary only for the regions it can reach within the horizon (none when one
    /// is left), and its position bounds come from those regions. Exact (same feasible plans); off = every step gets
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
    /// With pruning, add the region-transition extended formulation
    /// ([`RegionTransitionPart`](super::parts::RegionTransitionPart)): one continuous `y` per pair
    /// of regions a leg can step between, transport rows, `δ_j ≥ Σ_{apart} y` and displacement
    /// rows. Exact and much tighter on many-region terrains, but larger; off by default (measured
    /// in solvers/BENCHMARKS.md, "Region transitions").
    pub region_transitions: bool,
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
            region_transitions: false,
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
            region_transitions: false,
            segments: SegmentFormulation::BigM,
            gait: GaitEncoding::Matrix,
            first_swing: FirstSwing::FirstLeg,
        }
    }
}

/// How the first plan restricts the first phase (see `contact/symmetry.rs`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum FirstSwing {
    /// `T[m(0), 1] ≤ T[0, 1]` when the plan is mirror-symmetric, nothing otherwise (valid: never
    /// cuts off the optimum).
    #[default]
    Auto,
    /// The paper's `T₁₁ = 1`: leg 0 swings in phase 1 (may cut off the optimum on asymmetric
    /// terrain).
    FirstLeg,
    /// No restriction.
    Free,
}
