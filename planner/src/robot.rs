//! Robot descriptions: legs and their nominal foot offsets, the stage-1 kinematic boxes, the
//! centroidal parameters of stage 2, and which legs may swing together.
//!
//! Implements the robot model of FORMULATION.md §1 (LittleDog constants, §12 quick reference),
//! generalised to any number of legs ≥ 3:
//!
//! - leg `ℓ` has a hip radius `L_ℓ` and hip angle `φ_ℓ`; its nominal foot position about the trunk
//!   at `p` with yaw `θ` is `p_xy + L_ℓ (cos(θ + φ_ℓ), sin(θ + φ_ℓ))` (S8, [`Robot::nominal_foot`]);
//! - the stance-shape box half-side `d_lim` (S9), the reach box half-side `l_bnd` (S10), the
//!   largest step height change `dz` (S12) and the largest yaw change per cycle (S11);
//! - mass, body inertia (diagonal) and nominal CoM height `h_c` above the feet (§3, §4);
//! - swing sets (S16): a group of legs may swing in the same phase iff it is a subset of one swing
//!   set; a single leg may always swing alone. LittleDog's sets are the diagonal pairs {FL, BR} and
//!   {FR, BL}, which gives trot, crawl and their mixes.
//!
//! Robots other than the built-in LittleDog load from JSON ([`Robot::from_json_str`],
//! [`Robot::from_json_file`], or inline in a scenario). The format (see `planner/robots/README.md`):
//!
//! ```json
//! { "name": "littledog",
//!   "legs": [ { "name": "FL", "hip_radius": 0.0991, "hip_angle": 0.8339 }, ... ],
//!   "shape_half_side": 0.01, "reach_half_side": 0.1,
//!   "max_step_height_change": 0.05, "max_yaw_change": 0.39269908169872414,
//!   "mass": 2.7464, "inertia": [0.001625, 0.009178, 0.008794], "com_height": 0.1305,
//!   "swing_sets": [["FL", "BR"], ["FR", "BL"]] }
//! ```
//!
//! Every field is required, unknown fields are rejected, and every error names the field
//! (`robot.legs[2].name: duplicate leg name "FL"`).

use std::f64::consts::PI;
use std::path::Path;

use serde::{Deserialize, Deserializer, Serialize, Serializer};
use serde_json::{json, Value};

use crate::error::PlannerError;
use crate::scenario::json::{self as js, Obj};

/// One leg: its name and the polar coordinates of its nominal foot offset in the trunk frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Leg {
    /// Leg name, unique within the robot (e.g. `FL`).
    pub name: String,
    /// Hip radius `L` (m): distance of the nominal foot from the trunk centre in the xy plane.
    pub hip_radius: f64,
    /// Hip angle `φ` (rad): the nominal foot offset in the trunk frame is `L (cos φ, sin φ)`.
    pub hip_angle: f64,
}

impl Leg {
    /// The nominal foot offset in the world xy plane for trunk yaw `yaw`:
    /// `L (cos(yaw + φ), sin(yaw + φ))`.
    pub fn nominal_offset(&self, yaw: f64) -> [f64; 2] {
        let a = yaw + self.hip_angle;
        [self.hip_radius * a.cos(), self.hip_radius * a.sin()]
    }
}

/// A legged robot as the planner sees it (FORMULATION.md §1).
///
/// Build one with [`Robot::littledog`], [`Robot::hexapod`] or from JSON; a value built by hand can
/// be checked with [`Robot::validate`].
#[derive(Debug, Clone, PartialEq)]
pub struct Robot {
    /// Robot name.
    pub name: String,
    /// Legs in the robot's order; footsteps cycle through the legs in this order (§2.1).
    pub legs: Vec<Leg>,
    /// Stance-shape box half-side `d_lim` (m) (S9).
    pub shape_half_side: f64,
    /// Reach box half-side `l_bnd` (m) (S10).
    pub reach_half_side: f64,
    /// Largest height change of one step `dz` (m) (S12).
    pub max_step_height_change: f64,
    /// Largest trunk yaw change per cycle (rad) (S11).
    pub max_yaw_change: f64,
    /// Total mass `m` (kg).
    pub mass: f64,
    /// Diagonal of the body inertia (kg·m²) (x, y, z).
    pub inertia: [f64; 3],
    /// Nominal CoM height above the feet `h_c` (m).
    pub com_height: f64,
    /// Sets of legs (indices into [`Robot::legs`], sorted) that may swing together; any subset of
    /// a set may swing together, and a single leg may always swing alone.
    pub swing_sets: Vec<Vec<usize>>,
}

/// LittleDog's planner hip angle φ of the front-left leg (rad) (FORMULATION.md §1).
const LITTLEDOG_PHI: f64 = 0.8339;

impl Robot {
    /// Boston Dynamics' LittleDog with the constants of FORMULATION.md §1 and §12: legs FL, FR, BL,
    /// BR with `L = 0.0991` and `φ = (0.8339, −0.8339, π − 0.8339, −π + 0.8339)`; `d_lim = 0.01`,
    /// `l_bnd = 0.1`, `dz = 0.05`, yaw step π/8; `m = 2.7464`, inertia
    /// diag(0.001625, 0.009178, 0.008794), `h_c = 0.1305`; swing sets {FL, BR} and {FR, BL}.
    pub fn littledog() -> Robot {
        let leg = |name: &str, hip_angle: f64| Leg {
            name: name.to_owned(),
            hip_radius: 0.0991,
            hip_angle,
        };
        Robot {
            name: "littledog".to_owned(),
            legs: vec![
                leg("FL", LITTLEDOG_PHI),
                leg("FR", -LITTLEDOG_PHI),
                leg("BL", PI - LITTLEDOG_PHI),
                leg("BR", -PI + LITTLEDOG_PHI),
            ],
            shape_half_side: 0.01,
            reach_half_side: 0.1,
            max_step_height_change: 0.05,
            max_yaw_change: PI / 8.0,
            mass: 2.7464,
            inertia: [0.001625, 0.009178, 0.008794],
            com_height: 0.1305,
            swing_sets: vec![vec![0, 3], vec![1, 2]],
        }
    }

    /// A plausible small hexapod (the robot of `planner/robots/hexapod.json`): legs LF, LM, LR,
    /// RF, RM, RR with `L = 0.16` at hip angles ±π/4, ±π/2, ±3π/4 (left positive); 2.0 kg,
    /// body inertia diag(0.0022, 0.0060, 0.0077), `h_c = 0.10`; `d_lim = 0.01`, `l_bnd = 0.08`,
    /// `dz = 0.04`, yaw step π/8; swing sets are the two tripods {LF, RM, LR} and {RF, LM, RR}.
    pub fn hexapod() -> Robot {
        let leg = |name: &str, hip_angle: f64| Leg {
            name: name.to_owned(),
            hip_radius: 0.16,
            hip_angle,
        };
        Robot {
            name: "hexapod".to_owned(),
            legs: vec![
                leg("LF", PI / 4.0),
                leg("LM", PI / 2.0),
                leg("LR", 3.0 * PI / 4.0),
                leg("RF", -PI / 4.0),
                leg("RM", -PI / 2.0),
                leg("RR", -3.0 * PI / 4.0),
            ],
            shape_half_side: 0.01,
            reach_half_side: 0.08,
            max_step_height_change: 0.04,
            max_yaw_change: PI / 8.0,
            mass: 2.0,
            inertia: [0.0022, 0.0060, 0.0077],
            com_height: 0.10,
            swing_sets: vec![vec![0, 2, 4], vec![1, 3, 5]],
        }
    }

    /// The names [`Robot::preset`] knows.
    pub const PRESETS: &'static [&'static str] = &["littledog", "hexapod"];

    /// A built-in robot by name: `"littledog"` or `"hexapod"`.
    pub fn preset(name: &str) -> Option<Robot> {
        match name {
            "littledog" => Some(Robot::littledog()),
            "hexapod" => Some(Robot::hexapod()),
            _ => None,
        }
    }

    /// Parses and validates a robot from JSON text (format in the module docs). Syntax errors are
    /// [`PlannerError::Json`] with line and column; everything else names the field.
    pub fn from_json_str(text: &str) -> Result<Robot, PlannerError> {
        let value = js::parse_strict(text)?;
        Robot::from_json_value(&value, "")
    }

    /// Reads, parses and validates a robot JSON file.
    pub fn from_json_file(path: impl AsRef<Path>) -> Result<Robot, PlannerError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| PlannerError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Robot::from_json_str(&text).map_err(|e| match e {
            PlannerError::Json(m) => PlannerError::Json(format!("{}: {m}", path.display())),
            other => other,
        })
    }

    /// Parses and validates a robot from a JSON value; error paths are prefixed with `path`
    /// (`"robot"` inside a scenario, `""` for a robot file).
    pub fn from_json_value(value: &Value, path: &str) -> Result<Robot, PlannerError> {
        let obj = Obj::new(
            value,
            path,
            &[
                "name",
                "legs",
                "shape_half_side",
                "reach_half_side",
                "max_step_height_change",
                "max_yaw_change",
                "mass",
                "inertia",
                "com_height",
                "swing_sets",
            ],
        )?;
        let name = js::name(obj.req("name")?, &obj.path_of("name"))?;
        let legs_path = obj.path_of("legs");
        let legs_json = js::array(obj.req("legs")?, &legs_path)?;
        let legs = parse_legs(legs_json, &legs_path)?;
        let pos = |key: &str| -> Result<f64, PlannerError> {
            js::positive(obj.req(key)?, &obj.path_of(key))
        };
        let shape_half_side = pos("shape_half_side")?;
        let reach_half_side = pos("reach_half_side")?;
        let max_step_height_change = pos("max_step_height_change")?;
        let max_yaw_change = pos("max_yaw_change")?;
        let mass = pos("mass")?;
        let inertia = js::positive_array::<3>(obj.req("inertia")?, &obj.path_of("inertia"))?;
        let com_height = pos("com_height")?;

        // Leg names must be known before swing sets can be resolved.
        check_legs(&legs, &legs_path)?;
        let sets_path = obj.path_of("swing_sets");
        let sets_json = js::array(obj.req("swing_sets")?, &sets_path)?;
        let swing_sets = parse_swing_sets(sets_json, &sets_path, &legs)?;
        let robot = Robot {
            name,
            legs,
            shape_half_side,
            reach_half_side,
            max_step_height_change,
            max_yaw_change,
            mass,
            inertia,
            com_height,
            swing_sets,
        };
        robot.validate_at(path)?;
        Ok(robot.normalised())
    }

    /// The robot as a JSON value in the format of the module docs (swing sets by leg name).
    pub fn to_json_value(&self) -> Value {
        let legs: Vec<Value> = self
            .legs
            .iter()
            .map(|l| json!({"name": l.name, "hip_radius": js::num(l.hip_radius), "hip_angle": js::num(l.hip_angle)}))
            .collect();
        let sets: Vec<Value> = self
            .swing_sets
            .iter()
            .map(|set| {
                Value::Array(
                    set.iter()
                        .map(|&i| {
                            self.legs
                                .get(i)
                                .map_or(Value::Null, |l| Value::String(l.name.clone()))
                        })
                        .collect(),
                )
            })
            .collect();
        json!({
            "name": self.name,
            "legs": legs,
            "shape_half_side": js::num(self.shape_half_side),
            "reach_half_side": js::num(self.reach_half_side),
            "max_step_height_change": js::num(self.max_step_height_change),
            "max_yaw_change": js::num(self.max_yaw_change),
            "mass": js::num(self.mass),
            "inertia": js::nums(&self.inertia),
            "com_height": js::num(self.com_height),
            "swing_sets": sets,
        })
    }

    /// Checks a robot built by hand: at least 3 legs with unique non-empty names, finite positive
    /// radii, finite angles, finite positive constants, swing sets of valid distinct leg indices
    /// that leave at least two legs in stance, a yaw change per cycle in (0, π]. Errors name the
    /// field (`legs[2].name`).
    pub fn validate(&self) -> Result<(), PlannerError> {
        self.validate_at("")
    }

    /// [`Robot::validate`] with error paths prefixed by `path`.
    pub(crate) fn validate_at(&self, path: &str) -> Result<(), PlannerError> {
        let field = |key: &str| js::join(path, key);
        if self.name.trim().is_empty() {
            return Err(js::invalid(&field("name"), "must not be empty"));
        }
        let legs_path = field("legs");
        check_legs(&self.legs, &legs_path)?;
        for (i, leg) in self.legs.iter().enumerate() {
            let leg_path = js::index(&legs_path, i);
            js::check_positive(leg.hip_radius, &js::join(&leg_path, "hip_radius"))?;
            js::check_finite(leg.hip_angle, &js::join(&leg_path, "hip_angle"))?;
        }
        js::check_positive(self.shape_half_side, &field("shape_half_side"))?;
        js::check_positive(self.reach_half_side, &field("reach_half_side"))?;
        js::check_positive(
            self.max_step_height_change,
            &field("max_step_height_change"),
        )?;
        js::check_positive(self.max_yaw_change, &field("max_yaw_change"))?;
        if self.max_yaw_change > std::f64::consts::PI {
            return Err(js::invalid(
                &field("max_yaw_change"),
                "must be at most π per cycle",
            ));
        }
        js::check_positive(self.mass, &field("mass"))?;
        for (k, &x) in self.inertia.iter().enumerate() {
            js::check_positive(x, &js::index(&field("inertia"), k))?;
        }
        js::check_positive(self.com_height, &field("com_height"))?;
        let sets_path = field("swing_sets");
        for (s, set) in self.swing_sets.iter().enumerate() {
            let set_path = js::index(&sets_path, s);
            if set.is_empty() {
                return Err(js::invalid(
                    &set_path,
                    "a swing set must name at least one leg",
                ));
            }
            for (k, &leg) in set.iter().enumerate() {
                if leg >= self.legs.len() {
                    return Err(js::invalid(
                        &js::index(&set_path, k),
                        format!("leg index {leg} out of range ({} legs)", self.legs.len()),
                    ));
                }
                if set[..k].contains(&leg) {
                    return Err(js::invalid(
                        &js::index(&set_path, k),
                        format!("leg {} appears twice in the set", self.legs[leg].name),
                    ));
                }
            }
            if set.len() + 2 > self.legs.len() {
                return Err(js::invalid(
                    &set_path,
                    "a swing set must leave at least two legs in stance (a single foot has no wrench cone)",
                ));
            }
        }
        Ok(())
    }

    /// Sorts each swing set's indices (a canonical form, so equal robots compare equal).
    fn normalised(mut self) -> Robot {
        for set in &mut self.swing_sets {
            set.sort_unstable();
        }
        self
    }

    /// Number of legs.
    pub fn num_legs(&self) -> usize {
        self.legs.len()
    }

    /// Leg names in order.
    pub fn leg_names(&self) -> Vec<&str> {
        self.legs.iter().map(|l| l.name.as_str()).collect()
    }

    /// Index of the leg called `name`.
    pub fn leg_index(&self, name: &str) -> Option<usize> {
        self.legs.iter().position(|l| l.name == name)
    }

    /// Nominal xy position of foot `leg` for the trunk at `trunk_xy` with yaw `yaw`:
    /// `trunk_xy + L (cos(yaw + φ), sin(yaw + φ))` (FORMULATION.md S8).
    ///
    /// # Panics
    /// If `leg >= self.num_legs()` (a programming error, like slice indexing).
    pub fn nominal_foot(&self, leg: usize, trunk_xy: [f64; 2], yaw: f64) -> [f64; 2] {
        let [dx, dy] = self.legs[leg].nominal_offset(yaw);
        [trunk_xy[0] + dx, trunk_xy[1] + dy]
    }

    /// Nominal xy positions of all feet, in leg order, for the trunk pose (`trunk_xy`, `yaw`).
    pub fn nominal_stance(&self, trunk_xy: [f64; 2], yaw: f64) -> Vec<[f64; 2]> {
        (0..self.legs.len())
            .map(|leg| self.nominal_foot(leg, trunk_xy, yaw))
            .collect()
    }

    /// Whether the legs in `group` may swing in the same phase: a single leg always may, a larger
    /// group iff it is a subset of one swing set. Repeated or out-of-range indices give `false`;
    /// an empty group gives `true`.
    pub fn can_swing_together(&self, group: &[usize]) -> bool {
        if group.iter().any(|&l| l >= self.legs.len()) {
            return false;
        }
        if group
            .iter()
            .enumerate()
            .any(|(k, l)| group[..k].contains(l))
        {
            return false;
        }
        group.len() <= 1
            || self
                .swing_sets
                .iter()
                .any(|set| group.iter().all(|l| set.contains(l)))
    }

    /// Every group of two or more legs that may swing together (non-trivial subsets of the swing
    /// sets), each sorted, without duplicates, in lexicographic order. Singletons are implied.
    pub fn swing_groups(&self) -> Vec<Vec<usize>> {
        let mut groups: Vec<Vec<usize>> = Vec::new();
        for set in &self.swing_sets {
            let mut set = set.clone();
            set.sort_unstable();
            set.dedup();
            // Swing sets are small (fewer legs than the robot); enumerate subsets by bit mask.
            let n = set.len().min(20);
            for mask in 1u32..(1u32 << n) {
                if mask.count_ones() < 2 {
                    continue;
                }
                let g: Vec<usize> = (0..n)
                    .filter(|b| mask & (1 << b) != 0)
                    .map(|b| set[b])
                    .collect();
                if !groups.contains(&g) {
                    groups.push(g);
                }
            }
        }
        groups.sort();
        groups
    }

    /// Pairs of legs `(a, b)` with `a < b` that never swing together (no swing set holds both).
    /// For stage 1's pairwise rule `T_ak + T_bk ≤ 1` (S16); exact when every group whose pairs are
    /// all allowed is itself allowed, as for LittleDog's diagonal pairs and the hexapod's tripods.
    pub fn forbidden_pairs(&self) -> Vec<(usize, usize)> {
        let n = self.legs.len();
        let mut out = Vec::new();
        for a in 0..n {
            for b in a + 1..n {
                if !self.can_swing_together(&[a, b]) {
                    out.push((a, b));
                }
            }
        }
        out
    }
}

/// The legs of a robot file's `legs` array (at `legs_path`).
fn parse_legs(legs_json: &[Value], legs_path: &str) -> Result<Vec<Leg>, PlannerError> {
    let mut legs = Vec::with_capacity(legs_json.len());
    for (i, leg_json) in legs_json.iter().enumerate() {
        let leg_path = js::index(legs_path, i);
        let leg = Obj::new(leg_json, &leg_path, &["name", "hip_radius", "hip_angle"])?;
        legs.push(Leg {
            name: js::name(leg.req("name")?, &leg.path_of("name"))?,
            hip_radius: js::positive(leg.req("hip_radius")?, &leg.path_of("hip_radius"))?,
            hip_angle: js::number(leg.req("hip_angle")?, &leg.path_of("hip_angle"))?,
        });
    }
    Ok(legs)
}

/// The swing sets (leg indices) of a robot file's `swing_sets` array (at `sets_path`), naming
/// `legs`.
fn parse_swing_sets(
    sets_json: &[Value],
    sets_path: &str,
    legs: &[Leg],
) -> Result<Vec<Vec<usize>>, PlannerError> {
    let mut swing_sets = Vec::with_capacity(sets_json.len());
    for (s, set_json) in sets_json.iter().enumerate() {
        let set_path = js::index(sets_path, s);
        let members = js::array(set_json, &set_path)?;
        let mut set = Vec::with_capacity(members.len());
        for (k, member) in members.iter().enumerate() {
            let member_path = js::index(&set_path, k);
            let leg_name = js::string(member, &member_path)?;
            let leg = legs
                .iter()
                .position(|l| l.name == leg_name)
                .ok_or_else(|| {
                    js::invalid(
                        &member_path,
                        format!(
                            "unknown leg name {leg_name:?} (legs: {})",
                            leg_names(legs).join(", ")
                        ),
                    )
                })?;
            set.push(leg);
        }
        swing_sets.push(set);
    }
    Ok(swing_sets)
}

/// At least 3 legs with unique non-empty names.
fn check_legs(legs: &[Leg], legs_path: &str) -> Result<(), PlannerError> {
    if legs.len() < 3 {
        return Err(js::invalid(
            legs_path,
            format!("a robot needs at least 3 legs, found {}", legs.len()),
        ));
    }
    for (i, leg) in legs.iter().enumerate() {
        let name_path = js::join(&js::index(legs_path, i), "name");
        if leg.name.trim().is_empty() {
            return Err(js::invalid(&name_path, "must not be empty"));
        }
        if legs[..i].iter().any(|l| l.name == leg.name) {
            return Err(js::invalid(
                &name_path,
                format!("duplicate leg name {:?}", leg.name),
            ));
        }
    }
    Ok(())
}

fn leg_names(legs: &[Leg]) -> Vec<&str> {
    legs.iter().map(|l| l.name.as_str()).collect()
}

impl Serialize for Robot {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        self.to_json_value().serialize(serializer)
    }
}

impl<'de> Deserialize<'de> for Robot {
    /// Deserialises through [`Robot::from_json_value`], so the result is validated.
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let value = Value::deserialize(deserializer)?;
        Robot::from_json_value(&value, "").map_err(serde::de::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn robots_dir() -> std::path::PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("robots")
    }

    fn field_of(e: &PlannerError) -> String {
        match e {
            PlannerError::InvalidField { field, .. } => field.clone(),
            other => panic!("expected InvalidField, got {other:?}"),
        }
    }

    #[test]
    fn littledog_constants() {
        let r = Robot::littledog();
        assert_eq!(r.leg_names(), ["FL", "FR", "BL", "BR"]);
        r.validate().unwrap();
        // FORMULATION §1/§9: nominal feet at (±0.0667, ±0.0735) about the trunk.
        let s = r.nominal_stance([0.0, 0.0], 0.0);
        let expect = [
            [0.0667, 0.0735],
            [0.0667, -0.0735],
            [-0.0667, 0.0735],
            [-0.0667, -0.0735],
        ];
        for (f, e) in s.iter().zip(expect) {
            assert!(
                (f[0] - e[0]).abs() < 2e-4 && (f[1] - e[1]).abs() < 2e-4,
                "{f:?} vs {e:?}"
            );
        }
        assert!((r.legs[2].hip_angle - (PI - 0.8339)).abs() < 1e-15);
        assert!((r.legs[3].hip_angle - (-PI + 0.8339)).abs() < 1e-15);
        assert_eq!(r.mass, 2.7464);
        assert_eq!(r.max_yaw_change, PI / 8.0);
    }

    #[test]
    fn nominal_foot_rotates_with_yaw() {
        let r = Robot::littledog();
        let f = r.nominal_foot(0, [1.0, 2.0], PI / 2.0);
        // FL at (0.0667, 0.0735) in the trunk frame, rotated by 90°: (-0.0735, 0.0667).
        assert!((f[0] - (1.0 - 0.0735)).abs() < 2e-4, "{f:?}");
        assert!((f[1] - (2.0 + 0.0667)).abs() < 2e-4, "{f:?}");
        let o = r.legs[0].nominal_offset(0.3);
        assert!(((o[0].powi(2) + o[1].powi(2)).sqrt() - 0.0991).abs() < 1e-15);
    }

    #[test]
    fn littledog_json_file_equals_builtin() {
        let r = Robot::from_json_file(robots_dir().join("littledog.json")).unwrap();
        assert_eq!(r, Robot::littledog());
    }

    #[test]
    fn hexapod_json_file_equals_builtin() {
        let r = Robot::from_json_file(robots_dir().join("hexapod.json")).unwrap();
        assert_eq!(r, Robot::hexapod());
        assert_eq!(r.num_legs(), 6);
        assert_eq!(r.leg_names(), ["LF", "LM", "LR", "RF", "RM", "RR"]);
        let idx = |n: &str| r.leg_index(n).unwrap();
        assert!(r.can_swing_together(&[idx("LF"), idx("RM"), idx("LR")]));
        assert!(r.can_swing_together(&[idx("RF"), idx("LM"), idx("RR")]));
        assert!(!r.can_swing_together(&[idx("LF"), idx("LM")]));
        // Left legs have y > 0, right legs y < 0; front legs x > 0.
        let s = r.nominal_stance([0.0, 0.0], 0.0);
        assert!(s[0][1] > 0.0 && s[1][1] > 0.0 && s[2][1] > 0.0);
        assert!(s[3][1] < 0.0 && s[4][1] < 0.0 && s[5][1] < 0.0);
        assert!(s[0][0] > 0.0 && s[2][0] < 0.0 && s[3][0] > 0.0 && s[5][0] < 0.0);
    }

    #[test]
    fn json_roundtrip_and_serde() {
        for r in [Robot::littledog(), Robot::hexapod()] {
            let text = serde_json::to_string_pretty(&r).unwrap();
            let back: Robot = serde_json::from_str(&text).unwrap();
            assert_eq!(back, r);
            assert_eq!(Robot::from_json_str(&text).unwrap(), r);
        }
        assert_eq!(Robot::preset("littledog"), Some(Robot::littledog()));
        assert_eq!(Robot::preset("spot"), None);
    }

    #[test]
    fn swing_rules_littledog() {
        let r = Robot::littledog();
        assert!(r.can_swing_together(&[0, 3]));
        assert!(r.can_swing_together(&[2, 1]));
        assert!(r.can_swing_together(&[2]));
        assert!(!r.can_swing_together(&[0, 1]));
        assert!(!r.can_swing_together(&[0, 0]));
        assert!(!r.can_swing_together(&[7]));
        assert_eq!(r.swing_groups(), vec![vec![0, 3], vec![1, 2]]);
        assert_eq!(r.forbidden_pairs(), vec![(0, 1), (0, 2), (1, 3), (2, 3)]);
        let h = Robot::hexapod();
        // Two tripods: 3 pairs + 1 triple each.
        assert_eq!(h.swing_groups().len(), 8);
        assert_eq!(h.forbidden_pairs().len(), 15 - 6);
    }

    fn littledog_json() -> Value {
        Robot::littledog().to_json_value()
    }

    fn err_of(v: Value) -> PlannerError {
        Robot::from_json_value(&v, "robot").unwrap_err()
    }

    #[test]
    fn duplicate_leg_name() {
        let mut v = littledog_json();
        v["legs"][2]["name"] = json!("FL");
        let e = err_of(v);
        assert_eq!(field_of(&e), "robot.legs[2].name");
        assert!(e.to_string().contains("duplicate leg name"), "{e}");
    }

    #[test]
    fn unknown_leg_in_swing_set() {
        let mut v = littledog_json();
        v["swing_sets"][1][0] = json!("XX");
        let e = err_of(v);
        assert_eq!(field_of(&e), "robot.swing_sets[1][0]");
        assert!(e.to_string().contains("unknown leg name \"XX\""), "{e}");
    }

    #[test]
    fn swing_set_of_all_legs_rejected() {
        let mut v = littledog_json();
        v["swing_sets"][0] = json!(["FL", "FR", "BL", "BR"]);
        assert_eq!(field_of(&err_of(v)), "robot.swing_sets[0]");
        let mut v = littledog_json();
        v["swing_sets"][0] = json!(["FL", "FL"]);
        assert_eq!(field_of(&err_of(v)), "robot.swing_sets[0][1]");
    }

    #[test]
    fn non_positive_and_non_finite_numbers() {
        let mut v = littledog_json();
        v["mass"] = json!(0.0);
        let e = err_of(v);
        assert_eq!(field_of(&e), "robot.mass");
        assert!(e.to_string().contains("must be > 0"), "{e}");
        let mut v = littledog_json();
        v["legs"][1]["hip_radius"] = json!(-0.1);
        assert_eq!(field_of(&err_of(v)), "robot.legs[1].hip_radius");
        let mut v = littledog_json();
        v["inertia"][2] = json!("NaN");
        assert_eq!(field_of(&err_of(v)), "robot.inertia[2]");
        let mut v = littledog_json();
        v["inertia"] = json!([1.0, 2.0]);
        assert_eq!(field_of(&err_of(v)), "robot.inertia");
        // A hand-built robot with a NaN.
        let mut r = Robot::littledog();
        r.legs[3].hip_angle = f64::NAN;
        let e = r.validate().unwrap_err();
        assert_eq!(field_of(&e), "legs[3].hip_angle");
        let mut r = Robot::littledog();
        r.com_height = f64::INFINITY;
        assert_eq!(field_of(&r.validate().unwrap_err()), "com_height");
    }

    #[test]
    fn too_few_legs_missing_and_unknown_fields() {
        let mut v = littledog_json();
        v["legs"] = json!([v["legs"][0], v["legs"][1]]);
        v["swing_sets"] = json!([]);
        let e = err_of(v);
        assert_eq!(field_of(&e), "robot.legs");
        assert!(e.to_string().contains("at least 3 legs"), "{e}");
        let mut v = littledog_json();
        v.as_object_mut().unwrap().remove("com_height");
        let e = err_of(v);
        assert_eq!(field_of(&e), "robot.com_height");
        assert!(e.to_string().contains("missing field"), "{e}");
        let mut v = littledog_json();
        v["legs"][0]["knee"] = json!(1.0);
        let e = err_of(v);
        assert_eq!(field_of(&e), "robot.legs[0].knee");
        assert!(e.to_string().contains("unknown field"), "{e}");
    }

    #[test]
    fn syntax_errors_and_missing_file() {
        match Robot::from_json_str("{\"name\": \"x\",") {
            Err(PlannerError::Json(m)) => assert!(m.contains("line 1"), "{m}"),
            other => panic!("{other:?}"),
        }
        match Robot::from_json_str("{\"name\": \"a\", \"name\": \"b\"}") {
            Err(PlannerError::Json(m)) => assert!(m.contains("duplicate key `name`"), "{m}"),
            other => panic!("{other:?}"),
        }
        assert!(matches!(
            Robot::from_json_file(robots_dir().join("no_such_robot.json")),
            Err(PlannerError::Io { .. })
        ));
    }

    #[test]
    fn truncated_robot_json_never_panics() {
        let text = serde_json::to_string_pretty(&Robot::hexapod()).unwrap();
        let trimmed = text.trim_end();
        for (i, _) in trimmed.char_indices() {
            assert!(
                Robot::from_json_str(&trimmed[..i]).is_err(),
                "prefix {i} accepted"
            );
        }
    }
}
