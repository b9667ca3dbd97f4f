//! Start values (a MIP start, JuMP's `set_start_value`): a point the solver may try first.
//!
//! A start is a hint, never a constraint: a backend that uses it (branch-and-bound and outer
//! approximation do) rounds its integer values, checks the point in the model and, when the check
//! fails, fixes the integers and solves the continuous rest; a point that passes becomes the first
//! incumbent, anything else is dropped. Start values are kept out of the model's text dump and its
//! lowered form, so snapshots do not change when they are set.

use super::Model;
use crate::algebra::variable::Var;
use crate::error::{ModelError, Result};

impl Model {
    /// Sets the start value of `v` (a finite number; it may lie outside `v`'s bounds, in which
    /// case the point fails the check and only its integer values can help). Errors for a
    /// variable of another model and a NaN or infinite value, naming the variable.
    pub fn set_start(&mut self, v: Var, value: f64) -> Result<()> {
        self.vars.own(v, "set_start")?;
        if !value.is_finite() {
            return Err(ModelError::NonFiniteCoefficient {
                context: "set_start".to_string(),
                term: self.var_name(v).to_string(),
                value,
            });
        }
        self.starts.insert(v.index(), value);
        Ok(())
    }

    /// The start value of `v`, if one was set.
    pub fn start(&self, v: Var) -> Option<f64> {
        self.starts.get(&v.index()).copied()
    }

    /// Removes every start value.
    pub fn clear_starts(&mut self) {
        self.starts.clear();
    }

    /// Whether any start value is set.
    pub fn has_start(&self) -> bool {
        !self.starts.is_empty()
    }

    /// The start point, one value per variable in creation order (`None` when no start value is
    /// set): a variable without a start value takes the point of its bounds nearest to 0.
    pub fn start_point(&self) -> Option<Vec<f64>> {
        if self.starts.is_empty() {
            return None;
        }
        let point = self
            .vars()
            .map(|v| match self.start(v) {
                Some(x) => x,
                None => {
                    let (lo, hi) = self.bounds(v);
                    0.0_f64.clamp(lo.min(hi), hi.max(lo))
                }
            })
            .collect();
        Some(point)
    }
}

#[cfg(test)]
mod tests {
    use crate::{Model, ModelError};

    #[test]
    fn the_start_point_fills_unset_variables_with_the_bound_nearest_zero(
    ) -> Result<(), Box<dyn std::error::Error>> {
        let mut m = Model::new("s");
        let x = m.continuous("x", 1.0, 4.0)?;
        let y = m.integer("y", -3.0, 5.0)?;
        m.continuous("z", -5.0, -2.0)?;
        assert_eq!(m.start_point(), None);
        m.set_start(y, 2.0)?;
        assert_eq!(m.start(y), Some(2.0));
        assert_eq!(m.start(x), None);
        assert_eq!(m.start_point(), Some(vec![1.0, 2.0, -2.0]));
        m.clear_starts();
        assert!(!m.has_start());
        Ok(())
    }

    #[test]
    fn bad_start_values_are_errors_that_name_the_variable() -> Result<(), Box<dyn std::error::Error>>
    {
        let mut m = Model::new("s");
        let x = m.continuous("x", 0.0, 1.0)?;
        let e = m.set_start(x, f64::NAN).err().ok_or("NaN accepted")?;
        assert!(matches!(e, ModelError::NonFiniteCoefficient { .. }));
        assert!(e.to_string().contains("`x`"), "{e}");
        let mut o = Model::new("o");
        let b = o.binary("b")?;
        let e = m.set_start(b, 1.0).err().ok_or("foreign accepted")?;
        assert!(matches!(e, ModelError::ForeignVariable { .. }), "{e}");
        Ok(())
    }
}
