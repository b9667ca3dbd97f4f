//! Layer 1, text: the canonical number formats, expressions and ranges as text, and the one name
//! uniquifier. Used by the dumps, the provenance records and the file writers; knows no model.

pub mod number;
pub mod terms;
pub mod unique;
