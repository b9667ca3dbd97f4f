//! [`Model::dump`]: the declared model, before lowering.

use crate::algebra::constraint::Cone;
use crate::model::{ConstraintEntry, ConstraintView, Model, ObjectiveSense};
use crate::text::number::num;
use crate::text::terms::range;
use std::fmt::Write;

impl Model {
    /// The canonical dump of the declared model (before lowering). Big-M values are the ones the
    /// lowering will use.
    pub fn dump(&self) -> String {
        let vars = self.var_store();
        let mut s = String::new();
        let _ = writeln!(s, "model {} ({})", self.name(), self.class());
        let sense = if self.objective().sense == ObjectiveSense::Minimize {
            "minimize"
        } else {
            "maximize"
        };
        let _ = writeln!(s, "{sense} {}", vars.quad_text(&self.objective().expr));
        let _ = writeln!(s, "variables {}", vars.len());
        for d in vars.data() {
            let origin = d
                .origin
                .as_ref()
                .map(|o| format!("  (from {o})"))
                .unwrap_or_default();
            let _ = writeln!(
                s,
                "  {} {} [{}, {}]{origin}",
                d.name,
                d.kind.tag(),
                num(d.lo),
                num(d.hi)
            );
        }
        let _ = writeln!(s, "constraints {}", self.num_constraints());
        for c in self.constraints() {
            let head = format!("  {} ({}, {}):", c.name, c.group, c.kind.kind_name());
            let _ = writeln!(s, "{head} {}", self.constraint_text(c));
        }
        s
    }

    /// The text of one constraint after its head.
    fn constraint_text(&self, c: &ConstraintEntry) -> String {
        let vars = self.var_store();
        match c.kind.view() {
            ConstraintView::Linear(l) => range(l.lo, l.hi, &vars.lin_text(&l.expr)),
            ConstraintView::Cone(Cone::SecondOrder { t, entries }) => {
                let e: Vec<String> = entries.iter().map(|e| vars.lin_text(e)).collect();
                format!("||({})|| <= {}", e.join(", "), vars.lin_text(t))
            }
            ConstraintView::Cone(Cone::RotatedSecondOrder { u, v, entries }) => {
                let e: Vec<String> = entries.iter().map(|e| vars.lin_text(e)).collect();
                format!(
                    "||({})||^2 <= 2 ({}) ({}), both >= 0",
                    e.join(", "),
                    vars.lin_text(u),
                    vars.lin_text(v)
                )
            }
            ConstraintView::Reformulation(r) => r.describe(vars, &c.name),
        }
    }
}
