//! [`CliError`]: the exit code and message of a failed command.

/// A failed command: the exit code and what to tell the user.
pub struct CliError {
    /// 1 (no plan / failed check) or 2 (bad input).
    pub code: u8,
    /// The message, naming the field, stage or file.
    pub message: String,
}

impl CliError {
    /// Bad input (exit code 2).
    pub fn input(message: impl Into<String>) -> Self {
        CliError {
            code: 2,
            message: message.into(),
        }
    }
    /// No plan or a failed check (exit code 1).
    pub fn failed(message: impl Into<String>) -> Self {
        CliError {
            code: 1,
            message: message.into(),
        }
    }
}

impl From<planner::PlannerError> for CliError {
    fn from(e: planner::PlannerError) -> Self {
        use planner::PlannerError as P;
        match e {
            P::InvalidField { .. } | P::Json(_) | P::Io { .. } => CliError::input(e.to_string()),
            _ => CliError::failed(e.to_string()),
        }
    }
}
