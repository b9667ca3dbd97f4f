//! placeholder (in progress)
/// placeholder
pub struct Highs;
