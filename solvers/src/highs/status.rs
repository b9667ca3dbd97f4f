//! HiGHS model statuses (`kHighsModelStatus*`) and their meaning in the `modeling` contract.
//!
//! | HiGHS | [`Status`] / error |
//! |---|---|
//! | `kOptimal` | `Optimal` |
//! | `kModelEmpty` | `Optimal` (no columns: the objective is its constant) |
//! | `kInfeasible` | `Infeasible` |
//! | `kUnbounded` | `Unbounded` |
//! | `kUnboundedOrInfeasible` | `InfeasibleOrUnbounded` (the backend tries to tell them apart first) |
//! | `kTimeLimit` | `TimeLimit` |
//! | `kIterationLimit` | `IterationLimit` |
//! | `kSolutionLimit` (node, leaf or improving-solution limit) | `NodeLimit` |
//! | `kObjectiveBound`, `kObjectiveTarget`, `kInterrupt`, `kHighsInterrupt`, `kUnknown` | `Other` |
//! | `kNotset`, `kLoadError`, `kModelError`, `kPresolveError`, `kSolveError`, `kPostsolveError`, `kMemoryLimit` | `SolveError::Backend` |

use modeling::Status;

/// A HiGHS model status, one variant per `kHighsModelStatus*` constant.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ModelStatus {
    /// `kHighsModelStatusNotset`: nothing was solved.
    Notset,
    /// `kHighsModelStatusLoadError`.
    LoadError,
    /// `kHighsModelStatusModelError`: HiGHS rejected the model data.
    ModelError,
    /// `kHighsModelStatusPresolveError`.
    PresolveError,
    /// `kHighsModelStatusSolveError` (also HiGHS's answer to an MIQP).
    SolveError,
    /// `kHighsModelStatusPostsolveError`.
    PostsolveError,
    /// `kHighsModelStatusModelEmpty`: no columns.
    ModelEmpty,
    /// `kHighsModelStatusOptimal`.
    Optimal,
    /// `kHighsModelStatusInfeasible`.
    Infeasible,
    /// `kHighsModelStatusUnboundedOrInfeasible`.
    UnboundedOrInfeasible,
    /// `kHighsModelStatusUnbounded`.
    Unbounded,
    /// `kHighsModelStatusObjectiveBound`: the `objective_bound` option was reached.
    ObjectiveBound,
    /// `kHighsModelStatusObjectiveTarget`: the `objective_target` option was reached.
    ObjectiveTarget,
    /// `kHighsModelStatusTimeLimit`.
    TimeLimit,
    /// `kHighsModelStatusIterationLimit`.
    IterationLimit,
    /// `kHighsModelStatusUnknown`.
    Unknown,
    /// `kHighsModelStatusSolutionLimit`: node, leaf or improving-solution limit of the MIP solver.
    SolutionLimit,
    /// `kHighsModelStatusInterrupt`: a user callback interrupted the run.
    Interrupt,
    /// `kHighsModelStatusMemoryLimit`.
    MemoryLimit,
    /// `kHighsModelStatusHighsInterrupt`: HiGHS interrupted itself.
    HighsInterrupt,
    /// A code this wrapper does not know (a newer HiGHS).
    Unrecognised(i32),
}

impl ModelStatus {
    /// From the raw `kHighsModelStatus*` code.
    pub fn from_raw(code: i32) -> Self {
        use highs_sys as s;
        match code {
            s::MODEL_STATUS_NOTSET => ModelStatus::Notset,
            s::MODEL_STATUS_LOAD_ERROR => ModelStatus::LoadError,
            s::MODEL_STATUS_MODEL_ERROR => ModelStatus::ModelError,
            s::MODEL_STATUS_PRESOLVE_ERROR => ModelStatus::PresolveError,
            s::MODEL_STATUS_SOLVE_ERROR => ModelStatus::SolveError,
            s::MODEL_STATUS_POSTSOLVE_ERROR => ModelStatus::PostsolveError,
            s::MODEL_STATUS_MODEL_EMPTY => ModelStatus::ModelEmpty,
            s::MODEL_STATUS_OPTIMAL => ModelStatus::Optimal,
            s::MODEL_STATUS_INFEASIBLE => ModelStatus::Infeasible,
            s::MODEL_STATUS_UNBOUNDED_OR_INFEASIBLE => ModelStatus::UnboundedOrInfeasible,
            s::MODEL_STATUS_UNBOUNDED => ModelStatus::Unbounded,
            s::MODEL_STATUS_OBJECTIVE_BOUND => ModelStatus::ObjectiveBound,
            s::MODEL_STATUS_OBJECTIVE_TARGET => ModelStatus::ObjectiveTarget,
            s::MODEL_STATUS_REACHED_TIME_LIMIT => ModelStatus::TimeLimit,
            s::MODEL_STATUS_REACHED_ITERATION_LIMIT => ModelStatus::IterationLimit,
            s::MODEL_STATUS_UNKNOWN => ModelStatus::Unknown,
            s::MODEL_STATUS_REACHED_SOLUTION_LIMIT => ModelStatus::SolutionLimit,
            s::MODEL_STATUS_REACHED_INTERRUPT => ModelStatus::Interrupt,
            s::MODEL_STATUS_REACHED_MEMORY_LIMIT => ModelStatus::MemoryLimit,
            s::MODEL_STATUS_HIGHS_INTERRUPT => ModelStatus::HighsInterrupt,
            other => ModelStatus::Unrecognised(other),
        }
    }

    /// HiGHS's name of the status (`kOptimal`, `kTimeLimit`, …).
    pub fn name(self) -> &'static str {
        match self {
            ModelStatus::Notset => "kNotset",
            ModelStatus::LoadError => "kLoadError",
            ModelStatus::ModelError => "kModelError",
            ModelStatus::PresolveError => "kPresolveError",
            ModelStatus::SolveError => "kSolveError",
            ModelStatus::PostsolveError => "kPostsolveError",
            ModelStatus::ModelEmpty => "kModelEmpty",
            ModelStatus::Optimal => "kOptimal",
            ModelStatus::Infeasible => "kInfeasible",
            ModelStatus::UnboundedOrInfeasible => "kUnboundedOrInfeasible",
            ModelStatus::Unbounded => "kUnbounded",
            ModelStatus::ObjectiveBound => "kObjectiveBound",
            ModelStatus::ObjectiveTarget => "kObjectiveTarget",
            ModelStatus::TimeLimit => "kTimeLimit",
            ModelStatus::IterationLimit => "kIterationLimit",
            ModelStatus::Unknown => "kUnknown",
            ModelStatus::SolutionLimit => "kSolutionLimit",
            ModelStatus::Interrupt => "kInterrupt",
            ModelStatus::MemoryLimit => "kMemoryLimit",
            ModelStatus::HighsInterrupt => "kHighsInterrupt",
            ModelStatus::Unrecognised(_) => "unrecognised",
        }
    }

    /// True for the statuses that mean HiGHS failed rather than answered.
    pub fn is_error(self) -> bool {
        self.to_status().is_err()
    }

    /// The `modeling` status, or the message of a backend error for failures.
    pub fn to_status(self) -> Result<Status, String> {
        match self {
            ModelStatus::Optimal | ModelStatus::ModelEmpty => Ok(Status::Optimal),
            ModelStatus::Infeasible => Ok(Status::Infeasible),
            ModelStatus::Unbounded => Ok(Status::Unbounded),
            ModelStatus::UnboundedOrInfeasible => Ok(Status::InfeasibleOrUnbounded),
            ModelStatus::TimeLimit => Ok(Status::TimeLimit),
            ModelStatus::IterationLimit => Ok(Status::IterationLimit),
            ModelStatus::SolutionLimit => Ok(Status::NodeLimit),
            ModelStatus::ObjectiveBound
            | ModelStatus::ObjectiveTarget
            | ModelStatus::Interrupt
            | ModelStatus::HighsInterrupt
            | ModelStatus::Unknown => Ok(Status::Other),
            ModelStatus::Notset => Err("no model status (HiGHS did not solve the model)".into()),
            ModelStatus::LoadError => Err("HiGHS could not load the model (kLoadError)".into()),
            ModelStatus::ModelError => Err("HiGHS rejected the model data (kModelError)".into()),
            ModelStatus::PresolveError => Err("HiGHS presolve failed (kPresolveError)".into()),
            ModelStatus::SolveError => Err("HiGHS solver failed (kSolveError)".into()),
            ModelStatus::PostsolveError => Err("HiGHS postsolve failed (kPostsolveError)".into()),
            ModelStatus::MemoryLimit => Err("HiGHS reached its memory limit (kMemoryLimit)".into()),
            ModelStatus::Unrecognised(c) => Err(format!("unrecognised HiGHS model status {c}")),
        }
    }
}

impl std::fmt::Display for ModelStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_code_round_trips_to_a_distinct_variant() {
        let all: Vec<ModelStatus> = (0..=19).map(ModelStatus::from_raw).collect();
        for (k, s) in all.iter().enumerate() {
            assert!(!matches!(s, ModelStatus::Unrecognised(_)), "code {k}");
            assert_eq!(all.iter().filter(|t| *t == s).count(), 1, "code {k}");
        }
        assert_eq!(ModelStatus::from_raw(42), ModelStatus::Unrecognised(42));
    }

    #[test]
    fn mapping_of_answers_and_failures() {
        assert_eq!(ModelStatus::Optimal.to_status(), Ok(Status::Optimal));
        assert_eq!(ModelStatus::Infeasible.to_status(), Ok(Status::Infeasible));
        assert_eq!(ModelStatus::Unbounded.to_status(), Ok(Status::Unbounded));
        assert_eq!(
            ModelStatus::UnboundedOrInfeasible.to_status(),
            Ok(Status::InfeasibleOrUnbounded)
        );
        assert_eq!(ModelStatus::TimeLimit.to_status(), Ok(Status::TimeLimit));
        assert_eq!(
            ModelStatus::SolutionLimit.to_status(),
            Ok(Status::NodeLimit)
        );
        assert_eq!(
            ModelStatus::IterationLimit.to_status(),
            Ok(Status::IterationLimit)
        );
        assert_eq!(ModelStatus::Interrupt.to_status(), Ok(Status::Other));
        for s in [
            ModelStatus::Notset,
            ModelStatus::LoadError,
            ModelStatus::ModelError,
            ModelStatus::PresolveError,
            ModelStatus::SolveError,
            ModelStatus::PostsolveError,
            ModelStatus::MemoryLimit,
        ] {
            let msg = s.to_status().expect_err("a failure");
            assert!(msg.contains(s.name()) || s == ModelStatus::Notset, "{msg}");
            assert!(s.is_error());
        }
    }
}
