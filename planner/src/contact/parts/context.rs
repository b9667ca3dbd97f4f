//! The contract of a stage-1 part: [`ContactPart`] declares into a [`ContactContext`], which holds
//! the model being built, the plan's input and what earlier parts declared.

use crate::contact::gait_vars::GaitVars;
use crate::contact::input::PlanInput;
use crate::contact::reachability::{bounding_box, Interval, Reachability};
use crate::contact::yaw::YawGrid;
use crate::error::PlannerError;
use modeling::{sum, LinExpr, Model, QuadExpr, Var};

/// One named piece of the stage-1 model.
pub trait ContactPart: Send + Sync {
    /// The part's name in a [`ContactParts`](super::ContactParts) list (`yaw`, `gait`, ...).
    fn name(&self) -> &str;
    /// Declares the part's variables, constraints and objective terms into `cx`.
    fn declare(&self, cx: &mut ContactContext) -> Result<(), PlannerError>;
}

/// The model being built and every variable the parts have declared.
pub struct ContactContext<'i, 'a> {
    /// The plan's input (robot, regions, stances, settings, formulation).
    pub input: &'i PlanInput<'a>,
    /// The model.
    pub model: Model,
    pub(super) legs: usize,
    pub(super) steps: usize,
    pub(super) map: [Interval; 3],
    pub(crate) yaw_grid: Option<YawGrid>,
    pub(crate) yaw: Vec<Var>,
    pub(crate) yaw_expr: Vec<LinExpr>,
    pub(crate) cos: Vec<LinExpr>,
    pub(crate) sin: Vec<LinExpr>,
    pub(crate) reach: Option<Reachability>,
    pub(crate) feet: Vec<[Var; 3]>,
    pub(crate) pos: Vec<[LinExpr; 3]>,
    pub(crate) trunk: Vec<[LinExpr; 2]>,
    pub(crate) region: Vec<Vec<Var>>,
    pub(crate) region_ids: Vec<Vec<usize>>,
    pub(crate) dz: Vec<Var>,
    pub(crate) delta: Vec<Var>,
    pub(crate) phase: Vec<LinExpr>,
    pub(crate) gait: Option<GaitVars>,
    pub(crate) terrain_cost: QuadExpr,
    pub(super) objective: QuadExpr,
    pub(super) part: String,
}

pub(crate) fn missing(part: &str, what: &str, declarer: &str) -> PlannerError {
    PlannerError::InvalidField {
        field: "formulation".into(),
        message: format!(
            "part `{part}` needs {what}, which the `{declarer}` part declares: it is not in the \
             list, or it comes later"
        ),
    }
}

impl<'i, 'a> ContactContext<'i, 'a> {
    pub(crate) fn new(input: &'i PlanInput<'a>) -> Self {
        let n = input.robot.legs.len();
        let nf = input.steps;
        // Honest bounds: every foot lies in some region, so in the regions' bounding box. The
        // start stance may sit a hair off its plane (explicit feet, or a previous plan's
        // solution): its heights join the height range so that `dz` can absorb it.
        let mut map = bounding_box(input.regions.iter().flat_map(|r| r.vertices()));
        for p in &input.start {
            map[2].lo = map[2].lo.min(p[2]);
            map[2].hi = map[2].hi.max(p[2]);
        }
        let pos = input
            .start
            .iter()
            .map(|p| p.map(LinExpr::constant))
            .collect();
        ContactContext {
            input,
            model: Model::new(format!("contact_n{n}_nf{nf}")),
            legs: n,
            steps: nf,
            map,
            yaw_grid: None,
            yaw: Vec::new(),
            yaw_expr: vec![LinExpr::constant(input.start_yaw)],
            cos: vec![LinExpr::constant(input.start_yaw.cos())],
            sin: vec![LinExpr::constant(input.start_yaw.sin())],
            reach: None,
            feet: Vec::new(),
            pos,
            trunk: Vec::new(),
            region: Vec::new(),
            region_ids: Vec::new(),
            dz: Vec::new(),
            delta: Vec::new(),
            phase: Vec::new(),
            gait: None,
            terrain_cost: QuadExpr::new(),
            objective: QuadExpr::new(),
            part: String::new(),
        }
    }

    /// Number of legs `n`.
    pub fn legs(&self) -> usize {
        self.legs
    }
    /// Movable steps `N_f` (global steps `n..n+N_f−1`; `0..n` is the fixed initial stance).
    pub fn steps(&self) -> usize {
        self.steps
    }
    /// Movable blocks `N_f / n` (block 0 is the initial stance).
    pub fn blocks(&self) -> usize {
        self.steps / self.legs
    }
    /// The regions' bounding box (x, y, z; z also covers the start stance's heights).
    pub fn map_bounds(&self) -> [Interval; 3] {
        self.map
    }
    /// The yaw grid of the sin/cos segments (declared by `yaw`).
    pub fn yaw_grid(&self) -> Result<&YawGrid, PlannerError> {
        self.yaw_grid
            .as_ref()
            .ok_or_else(|| missing(&self.part, "the yaw grid", "yaw"))
    }
    fn block_expr(
        &self,
        v: &[LinExpr],
        b: usize,
        what: &str,
        by: &str,
    ) -> Result<LinExpr, PlannerError> {
        v.get(b)
            .cloned()
            .ok_or_else(|| missing(&self.part, &format!("{what} of block {b}"), by))
    }
    /// The trunk yaw of block `b` (block 0: the start yaw, a constant).
    pub fn yaw(&self, b: usize) -> Result<LinExpr, PlannerError> {
        self.block_expr(&self.yaw_expr, b, "the yaw", "yaw")
    }
    /// The piecewise-linear cos of block `b`'s yaw (S3).
    pub fn cos(&self, b: usize) -> Result<LinExpr, PlannerError> {
        self.block_expr(&self.cos, b, "cos", "yaw")
    }
    /// The piecewise-linear sin of block `b`'s yaw (S3).
    pub fn sin(&self, b: usize) -> Result<LinExpr, PlannerError> {
        self.block_expr(&self.sin, b, "sin", "yaw")
    }
    /// The yaw variables of the movable blocks 1..=B.
    pub fn yaw_vars(&self) -> &[Var] {
        &self.yaw
    }
    /// The reachability analysis behind region pruning (declared by `reachability`; `None`
    /// when pruning is off or the part was removed).
    pub fn reachability(&self) -> Option<&Reachability> {
        self.reach.as_ref()
    }
    /// Position `[x, y, z]` of global step `j` (constants for the initial stance).
    pub fn foot(&self, j: usize) -> Result<[LinExpr; 3], PlannerError> {
        self.pos.get(j).cloned().ok_or_else(|| {
            missing(
                &self.part,
                &format!("the position of step {j}"),
                "footholds",
            )
        })
    }
    /// The position variables of movable step `i` (global step `n + i`).
    pub fn foot_vars(&self, i: usize) -> Result<[Var; 3], PlannerError> {
        self.feet.get(i).copied().ok_or_else(|| {
            missing(
                &self.part,
                &format!("the variables of movable step {i}"),
                "footholds",
            )
        })
    }
    /// The centroid of block `b`'s footholds in the plane (block 0: the start stance's), which
    /// is S7's trunk position. The trunk the model uses is [`ContactContext::trunk_at`], declared
    /// by the `trunk` part (the standard one records exactly these centroids).
    pub fn trunk(&self, b: usize) -> Result<[LinExpr; 2], PlannerError> {
        let n = self.legs;
        let mut out = [LinExpr::new(), LinExpr::new()];
        for (axis, slot) in out.iter_mut().enumerate() {
            let mut terms = Vec::with_capacity(n);
            for l in 0..n {
                terms.push(self.foot(b * n + l)?[axis].clone());
            }
            *slot = sum(terms) * (1.0 / n as f64);
        }
        Ok(out)
    }
    /// The trunk position `p_j` (xy) the model uses for global step `j` (`0..n` is the start
    /// stance), declared by the `trunk` part: S7's block centroid `trunk(j / n)` in the
    /// standard model. The shape box, the reach box and J₁'s trunk term read it (through
    /// [`ContactContext::nominal_foot`] and directly).
    pub fn trunk_at(&self, j: usize) -> Result<[LinExpr; 2], PlannerError> {
        self.trunk.get(j).cloned().ok_or_else(|| {
            missing(
                &self.part,
                &format!("the trunk position of step {j}"),
                "trunk",
            )
        })
    }
    /// The nominal foot `r_nom_j` of step `j = b·n + l` (leg `l` of block `b`): the step's trunk
    /// [`ContactContext::trunk_at`] plus leg `l`'s hip offset turned by block `b`'s yaw (S8).
    pub fn nominal_foot(&self, b: usize, l: usize) -> Result<[LinExpr; 2], PlannerError> {
        let leg = &self.input.robot.legs[l];
        let (cp, sp) = (leg.hip_angle.cos(), leg.hip_angle.sin());
        let rad = leg.hip_radius;
        let [px, py] = self.trunk_at(b * self.legs + l)?;
        let (c, s) = (self.cos(b)?, self.sin(b)?);
        Ok([
            px + rad * cp * c.clone() - rad * sp * s.clone(),
            py + rad * sp * c + rad * cp * s,
        ])
    }
    /// The region binaries of movable step `i` and the regions they stand for (empty binaries:
    /// a single reachable region, no binary needed).
    pub fn regions_of(&self, i: usize) -> Result<(&[Var], &[usize]), PlannerError> {
        match (self.region.get(i), self.region_ids.get(i)) {
            (Some(h), Some(ids)) => Ok((h, ids)),
            _ => Err(missing(
                &self.part,
                &format!("the regions of movable step {i}"),
                "regions",
            )),
        }
    }
    /// Height change `dz` of movable step `i` (S12).
    pub fn dz(&self, i: usize) -> Result<Var, PlannerError> {
        self.dz
            .get(i)
            .copied()
            .ok_or_else(|| missing(&self.part, &format!("dz of movable step {i}"), "terrain"))
    }
    /// Height-change indicator `δ` of movable step `i` (S17).
    pub fn delta(&self, i: usize) -> Result<Var, PlannerError> {
        self.delta
            .get(i)
            .copied()
            .ok_or_else(|| missing(&self.part, &format!("δ of movable step {i}"), "terrain"))
    }
    /// The phase `t` of movable step `i` as an affine expression of the gait variables.
    pub fn phase(&self, i: usize) -> Result<LinExpr, PlannerError> {
        self.phase.get(i).cloned().ok_or_else(|| {
            missing(
                &self.part,
                &format!("the phase of movable step {i}"),
                "gait",
            )
        })
    }
    /// The gait variables (matrix `T` or swing-pattern selections).
    pub fn gait(&self) -> Result<&GaitVars, PlannerError> {
        self.gait
            .as_ref()
            .ok_or_else(|| missing(&self.part, "the gait variables", "gait"))
    }
    /// The terrain term of J₁ declared by the gait part (`q_d Σ σ_k²`).
    pub fn terrain_cost(&self) -> &QuadExpr {
        &self.terrain_cost
    }
    /// Records the yaw part's declarations (for a replacement `yaw` part): the grid, the yaw
    /// variables of blocks 1..=B and their cos / sin expressions (block 0's are the start yaw's
    /// constants, kept).
    pub fn set_yaw(&mut self, grid: YawGrid, yaw: Vec<Var>, cos: Vec<LinExpr>, sin: Vec<LinExpr>) {
        self.yaw_expr.truncate(1);
        self.yaw_expr.extend(yaw.iter().map(|&v| LinExpr::from(v)));
        self.cos.truncate(1);
        self.cos.extend(cos);
        self.sin.truncate(1);
        self.sin.extend(sin);
        self.yaw = yaw;
        self.yaw_grid = Some(grid);
    }
    /// Records the reachability analysis (for a replacement `reachability` part).
    pub fn set_reachability(&mut self, reach: Option<Reachability>) {
        self.reach = reach;
    }
    /// Records the foot variables of the movable steps (for a replacement `footholds` part).
    pub fn set_feet(&mut self, feet: Vec<[Var; 3]>) {
        self.pos.truncate(self.legs);
        self.pos
            .extend(feet.iter().map(|f| [f[0].into(), f[1].into(), f[2].into()]));
        self.feet = feet;
    }
    /// Records the trunk position `p_j` (xy) of every global step `j = 0..n + N_f` (for a
    /// replacement `trunk` part).
    pub fn set_trunk(&mut self, trunk: Vec<[LinExpr; 2]>) {
        self.trunk = trunk;
    }
    /// Records the region binaries and their region indices per movable step (for a
    /// replacement `regions` part; an empty binary list means a single region).
    pub fn set_regions(&mut self, region: Vec<Vec<Var>>, region_ids: Vec<Vec<usize>>) {
        self.region = region;
        self.region_ids = region_ids;
    }
    /// Records `dz` and `δ` per movable step (for a replacement `terrain` part).
    pub fn set_heights(&mut self, dz: Vec<Var>, delta: Vec<Var>) {
        self.dz = dz;
        self.delta = delta;
    }
    /// Records the phases, the terrain term and the gait variables (for a replacement `gait`
    /// part).
    pub fn set_gait(&mut self, phase: Vec<LinExpr>, terrain_cost: QuadExpr, vars: GaitVars) {
        self.phase = phase;
        self.terrain_cost = terrain_cost;
        self.gait = Some(vars);
    }
    /// Adds `term` to the objective (everything added is minimised once all parts ran).
    pub fn add_objective(&mut self, term: QuadExpr) {
        self.objective += term;
    }
}
