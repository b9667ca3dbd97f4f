//! placeholder (in progress)
/// placeholder
pub struct GoodLp;
