//! [`ContactPlan`]: the result of stage 1 — footsteps, the gait phase diagram and per-plan solve
//! statistics — in the shape PLAN_FORMAT.md's `footsteps`, `phases` and `contact_solves` fields take.

use serde::{Deserialize, Serialize};

/// One footstep of the merged plan.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Footstep {
    /// Position in the merged list (initial stance first).
    pub index: usize,
    /// Leg name.
    pub leg: String,
    /// Leg index in the robot's order.
    #[serde(default)]
    pub leg_index: usize,
    /// Foot position `[x, y, z]`.
    pub position: [f64; 3],
    /// Trunk yaw of the step's block.
    pub yaw: f64,
    /// Name of the assigned region.
    pub region: String,
    /// Global phase in which the leg swings to this foothold (0 for the initial stance).
    pub phase: usize,
    /// Which receding plan produced it (0-based; the initial stance belongs to plan 0).
    #[serde(default)]
    pub plan: usize,
}

/// One gait phase: the legs that swing in it.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Phase {
    /// Global phase index (1, 2, …).
    pub index: usize,
    /// Names of the swinging legs, in the robot's leg order.
    pub swing: Vec<String>,
}

/// Statistics of one receding plan's solve.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ContactSolve {
    /// Which plan (0-based).
    pub plan: usize,
    /// Backend name.
    pub backend: String,
    /// Solver status (`optimal`, `time-limit`, …).
    pub status: String,
    /// Objective J₁.
    pub objective: f64,
    /// Best proven bound.
    pub best_bound: f64,
    /// Relative gap.
    pub gap: f64,
    /// Wall-clock seconds of the solve.
    pub seconds: f64,
    /// Branch-and-bound nodes (or master iterations).
    pub nodes: u64,
    /// Variables in the model.
    #[serde(default)]
    pub variables: usize,
    /// Integer variables in the model.
    #[serde(default)]
    pub integers: usize,
    /// Declared constraints in the model.
    #[serde(default)]
    pub constraints: usize,
}

/// The merged stage-1 plan of all receding plans (FORMULATION.md §2.6).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ContactPlan {
    /// Leg names in the robot's order.
    pub legs: Vec<String>,
    /// Initial stance first (phase 0), then every planned step, block by block.
    pub footsteps: Vec<Footstep>,
    /// The phase diagram.
    pub phases: Vec<Phase>,
    /// One entry per receding plan.
    pub solves: Vec<ContactSolve>,
}

impl ContactPlan {
    /// Number of legs.
    pub fn num_legs(&self) -> usize {
        self.legs.len()
    }
    /// The footsteps of block `b` (block 0 = initial stance).
    pub fn block(&self, b: usize) -> &[Footstep] {
        let n = self.num_legs();
        let lo = (b * n).min(self.footsteps.len());
        let hi = ((b + 1) * n).min(self.footsteps.len());
        &self.footsteps[lo..hi]
    }
    /// Number of blocks, the initial stance included.
    pub fn num_blocks(&self) -> usize {
        self.footsteps.len() / self.num_legs().max(1)
    }
    /// The previous footstep of the same leg (`None` for the initial stance).
    pub fn previous_of(&self, index: usize) -> Option<&Footstep> {
        index
            .checked_sub(self.num_legs())
            .and_then(|i| self.footsteps.get(i))
    }
    /// Σ of the global phase indices of the planned steps.
    pub fn phase_sum(&self) -> usize {
        self.footsteps.iter().map(|f| f.phase).sum()
    }
    /// The gait as text, e.g. `{FL,BR} {FR,BL} {FL,BR} …`.
    pub fn gait_string(&self) -> String {
        self.phases
            .iter()
            .map(|p| format!("{{{}}}", p.swing.join(",")))
            .collect::<Vec<_>>()
            .join(" ")
    }
}
