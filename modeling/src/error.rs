//! The modeling crate's error type. Every message names the variable, constraint or field at fault.

use thiserror::Error;

/// Everything the DSL rejects. Nothing in `modeling` panics on user input; it returns one of these.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ModelError {
    /// Two variables or two constraints with the same name.
    #[error("duplicate {what} name `{name}`")]
    DuplicateName {
        /// `"variable"` or `"constraint"`.
        what: &'static str,
        /// The clashing name.
        name: String,
    },
    /// A name that is empty or contains whitespace (LP/MPS files could not carry it).
    #[error("invalid {what} name `{name}`: names must be non-empty and contain no whitespace")]
    InvalidName {
        /// `"variable"` or `"constraint"`.
        what: &'static str,
        /// The rejected name.
        name: String,
    },
    /// A bound that is NaN, a lower bound above the upper bound, or `lo = +∞` / `hi = −∞`.
    #[error("variable `{var}`: invalid bounds [{lo}, {hi}]")]
    InvalidBounds {
        /// Variable name.
        var: String,
        /// Lower bound given.
        lo: f64,
        /// Upper bound given.
        hi: f64,
    },
    /// A NaN or infinite coefficient or constant in a constraint or objective.
    #[error("{context}: non-finite coefficient {value} on `{term}`")]
    NonFiniteCoefficient {
        /// The constraint name, or `"objective"`.
        context: String,
        /// The variable (or `"constant"`) carrying it.
        term: String,
        /// The offending value.
        value: f64,
    },
    /// A variable handle that belongs to another model.
    #[error("{context}: variable #{index} belongs to another model")]
    ForeignVariable {
        /// Where it was used.
        context: String,
        /// Its index in its own model.
        index: usize,
    },
    /// The big-M of an implication cannot be derived because the needed side of `a·x − b` is unbounded.
    #[error(
        "implication `{constraint}`: cannot derive big-M, `{var}` has no finite {side} bound \
         (give it one, or pass an explicit M)"
    )]
    UnboundedImplication {
        /// The implication's name.
        constraint: String,
        /// The variable whose bound is missing.
        var: String,
        /// `"lower"` or `"upper"`.
        side: &'static str,
    },
    /// An indicator (or product factor) that must be binary is not.
    #[error("{context}: `{var}` must be a binary variable")]
    NotBinary {
        /// Where it was used.
        context: String,
        /// The variable.
        var: String,
    },
    /// A product's continuous factor lacks a finite bound, so no exact linearisation exists.
    #[error("product `{context}`: `{var}` needs finite lower and upper bounds")]
    UnboundedProduct {
        /// The product's name.
        context: String,
        /// The variable.
        var: String,
    },
    /// A malformed piecewise-linear function for segment selection.
    #[error("segment selection `{context}`: {message}")]
    InvalidSegments {
        /// The selection's name.
        context: String,
        /// What is wrong.
        message: String,
    },
    /// A malformed integer square (range empty, infinite or too long).
    #[error("integer square `{context}`: {message}")]
    InvalidIntegerSquare {
        /// The declaration's name.
        context: String,
        /// What is wrong.
        message: String,
    },
    /// A malformed cone (empty, or a non-finite entry).
    #[error("cone `{context}`: {message}")]
    InvalidCone {
        /// The constraint name.
        context: String,
        /// What is wrong.
        message: String,
    },
    /// A quadratic objective that is not convex (for minimisation) or concave (for maximisation).
    #[error("objective is not convex: {message}")]
    NonConvexObjective {
        /// Which variables form the offending block.
        message: String,
    },
    /// An explicit big-M that is negative or not finite.
    #[error("implication `{constraint}`: explicit M must be finite and non-negative, got {m}")]
    InvalidBigM {
        /// The implication's name.
        constraint: String,
        /// The value given.
        m: f64,
    },
    /// A linear constraint whose range is empty (`lo > hi`) or NaN.
    #[error("constraint `{constraint}`: empty or invalid range [{lo}, {hi}]")]
    InvalidRange {
        /// The constraint name.
        constraint: String,
        /// Lower side.
        lo: f64,
        /// Upper side.
        hi: f64,
    },
    /// A lowered form was requested that cannot hold the model (e.g. cones in a `MilpForm`).
    #[error("cannot lower to {form}: {message}")]
    Lowering {
        /// The target form.
        form: &'static str,
        /// Why.
        message: String,
    },
    /// An LP/MPS file could not be parsed.
    #[error("{format} line {line}: {message}")]
    Parse {
        /// `"MPS"` or `"LP"`.
        format: &'static str,
        /// 1-based line number.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// No constraint or variable with that name.
    #[error("no {what} named `{name}`")]
    UnknownName {
        /// `"variable"` or `"constraint"`.
        what: &'static str,
        /// The name looked up.
        name: String,
    },
}

/// Result alias of the modeling crate.
pub type Result<T> = std::result::Result<T, ModelError>;
