//! placeholder (in progress)
/// placeholder
pub struct OuterApproximation;
