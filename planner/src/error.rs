//! The planner crate's error type: every message says what was wrong and where
//! (scenario field, leg, region, stance).

use thiserror::Error;

/// Everything that can go wrong while loading inputs or planning.
#[derive(Debug, Error)]
pub enum PlannerError {
    // --- scenario and robot loading (robot.rs, scenario.rs) ---
    /// A scenario or robot field is malformed; `field` is a JSON path such as `regions[2].vertices`.
    #[error("{field}: {message}")]
    InvalidField {
        /// JSON path of the offending field.
        field: String,
        /// What is wrong with it.
        message: String,
    },
    /// The input is not valid JSON (or not the expected shape).
    #[error("invalid JSON: {0}")]
    Json(String),
    /// A file could not be read.
    #[error("cannot read {path}: {message}")]
    Io {
        /// The file.
        path: String,
        /// The OS error.
        message: String,
    },
    // --- planning (contact/, motion/) ---
    /// A model could not be declared (a bug or an input the DSL rejects); the message names it.
    #[error("model: {0}")]
    Model(#[from] modeling::ModelError),
    /// A backend failed or refused the model.
    #[error("solver: {0}")]
    Solve(#[from] modeling::SolveError),
    /// A stage found no plan: infeasible, or a limit hit before any incumbent.
    #[error("{stage} plan {plan}: no plan ({status}); {hint}")]
    NoPlan {
        /// `contact` or `motion`.
        stage: &'static str,
        /// Which receding plan (0-based).
        plan: usize,
        /// The solver status.
        status: String,
        /// What to try.
        hint: String,
    },
    /// Receding planning stopped making progress toward the goal (issue 10, part 7); `report`
    /// names the position reached, the distance left and the regions no foot reached.
    #[error("contact plan {plan}: goal not reached: {report}")]
    Stalled {
        /// The receding plan (0-based) that made no progress.
        plan: usize,
        /// The [`crate::plan::Shortfall`] as text.
        report: String,
    },
    /// A solution failed the independent check in the original model.
    #[error("{stage} plan {plan}: the solver's answer violates the model: {violations}")]
    Unverified {
        /// `contact` or `motion`.
        stage: &'static str,
        /// Which receding plan (0-based).
        plan: usize,
        /// The first violations.
        violations: String,
    },
    // --- scenario generation (generate/) ---
    /// A scenario generator could not build a scenario whose goal is reachable (its witness walk
    /// fails); the message says where.
    #[error("generate {family} --seed {seed}: {message}")]
    Generate {
        /// The family.
        family: String,
        /// The seed.
        seed: u64,
        /// What failed.
        message: String,
    },
    // --- contact wrench cones (cwc/) ---
    /// A contact handed to the wrench-cone code is invalid (non-finite position, normal not a unit
    /// vector or not pointing up, friction not positive); `which` names it, e.g. `contact 2`.
    #[error("{which}: {message}")]
    InvalidContact {
        /// Which contact, e.g. `contact 2` (index into the slice given).
        which: String,
        /// What is wrong with it.
        message: String,
    },
    /// A contact wrench cone was requested for an empty stance.
    #[error("contact wrench cone: the stance has no contacts (at least one is required)")]
    EmptyStance,
    /// A wrench-cone or margin parameter is out of range (edge count, Q_w, p_d, a wrench, a tolerance).
    #[error("contact wrench cone: {name}: {message}")]
    InvalidCwcParameter {
        /// The parameter, e.g. `edges` or `q_w[3]`.
        name: String,
        /// What is wrong with it.
        message: String,
    },
    /// The double-description result failed its own verification, or a decomposition did not
    /// converge; the message says which check and by how much.
    #[error("contact wrench cone: numerical failure: {message}")]
    CwcNumerical {
        /// Which check failed, with the offending values.
        message: String,
    },
    /// A stance of the schedule whose contact wrench cone stage 2 cannot use: the feet coincide
    /// (the cone cannot resist any moment), or the cone computation failed even on its exact
    /// fallback route.
    #[error("stance at t = {t:.3} s ({feet}) is degenerate: {reason}")]
    DegenerateStance {
        /// Sample time (s).
        t: f64,
        /// The stance feet: leg names and positions, e.g. `FL (0.100, 0.005, 0.000)`.
        feet: String,
        /// Why the cone cannot be used.
        reason: String,
    },
}
