//! placeholder (in progress)
/// placeholder
pub struct BranchAndBound;
