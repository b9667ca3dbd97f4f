//! placeholder (in progress)
/// placeholder
pub struct Clarabel;
