//! The readers' one error constructor: [`ModelError::Parse`] with the format, the 1-based line
//! and what is wrong.

use crate::error::ModelError;

/// A parse error of `format` at 1-based `line`.
pub(crate) fn parse_error(
    format: &'static str,
    line: usize,
    message: impl Into<String>,
) -> ModelError {
    ModelError::Parse {
        format,
        line,
        message: message.into(),
    }
}
