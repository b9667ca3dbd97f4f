//! Scenarios: the terrain, the robot, where it starts and where it should go, validated on load.
//!
//! Implements the scenario format of `scenarios/README.md` (the contract) with the scenario
//! semantics of FORMULATION.md §9 and the robot model of §1:
//!
//! - `regions` are the safe footstep regions of §2.3 S13: planar convex polygons,
//!   counter-clockwise seen from above with an upward normal; each gets its xy halfspaces
//!   `A^xy (x, y) ≤ b` (unit rows) and its plane `n · p = n · o` ([`Region`]);
//! - a `terrain` (a height map, see [`crate::terrain`]) resolves at load time into more regions,
//!   named `terrain-<segment>-<piece>`, after the typed ones; a relative `terrain.heightmap` is
//!   relative to the scenario file ([`Scenario::from_file`]);
//! - the start stance `f⁰` (S1) is `start.feet` if given, else the robot's nominal stance about
//!   `start.position` and `start.yaw`, each foot at the height of the region under it (the highest
//!   one if several overlap); every start foot must lie inside some region;
//! - the goal stance `g` (§2.4, J₁) is the nominal stance at the goal pose, each foot at the height
//!   of the region under it, or at its start height if no region is under it;
//! - `horizon.steps` is `N_f`, the movable footsteps per plan, a multiple of the number of legs
//!   (§2.1); `horizon.plans` receding-horizon plans are chained (§2.6);
//! - `contact` and `motion` override the stage-1 and stage-2 settings of §12
//!   ([`ContactSettings`], [`MotionSettings`]).
//!
//! Validation rejects, with an error naming the field (`regions[2].vertices: polygon is not
//! convex ...`): syntax errors and numbers out of range (as [`PlannerError::Json`] with line and
//! column), duplicate keys, missing and unknown fields, non-finite numbers, μ ≤ 0, fewer than 3
//! friction-cone edges, non-planar / non-convex / degenerate / clockwise polygons, duplicate region
//! names, a step count that is not a multiple of the number of legs, unknown leg names and start
//! feet outside every region. No input makes the loader panic.

pub(crate) mod json;
pub(crate) mod region;
pub(crate) mod settings;
#[cfg(test)]
mod tests;

use std::path::{Path, PathBuf};

use serde::{Deserialize, Deserializer, Serialize, Serializer};
use serde_json::{json, Map, Value};

use crate::error::PlannerError;
use crate::limits;
use crate::robot::Robot;
use json::Obj;

pub use crate::limits::MAX_FRICTION;
pub use region::{Halfspace, Region, CONTAINS_TOL, PLANARITY_TOL};
pub use settings::{ContactSettings, MotionSettings};

/// Largest vertical distance (m) of an explicit start foot from the plane of the region under it.
pub const START_FOOT_PLANE_TOL: f64 = 1e-4;

/// Default number of edges of the linearised friction cone (FORMULATION.md §4.1).
pub const DEFAULT_FRICTION_EDGES: usize = 4;

/// A trunk pose in the plane: position and yaw.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TrunkPose {
    /// Trunk position `[x, y]` (m).
    pub position: [f64; 2],
    /// Trunk yaw (rad).
    pub yaw: f64,
}

/// The start of a scenario as written: the trunk pose and, optionally, explicit foot positions.
#[derive(Debug, Clone, PartialEq)]
pub struct Start {
    /// Trunk pose.
    pub pose: TrunkPose,
    /// Explicit foot positions `[x, y, z]` in the robot's leg order, if `start.feet` was given.
    pub feet: Option<Vec<[f64; 3]>>,
}

/// The planning horizon: movable steps per plan and number of chained plans.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Horizon {
    /// Movable footsteps per plan `N_f` (a multiple of the number of legs, ≥ 1).
    pub steps: usize,
    /// Plans solved one after another (receding horizon, §2.6), ≥ 1.
    pub plans: usize,
}

/// A validated scenario (format: `scenarios/README.md`).
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    name: String,
    description: Option<String>,
    source: Option<String>,
    generator: Option<Value>,
    robot: Robot,
    robot_preset: Option<String>,
    friction: f64,
    friction_edges: usize,
    regions: Vec<Region>,
    start: Start,
    goal: TrunkPose,
    horizon: Horizon,
    contact: ContactSettings,
    motion: MotionSettings,
    start_stance: Vec<[f64; 3]>,
    start_regions: Vec<usize>,
    goal_stance: Vec<[f64; 3]>,
    goal_regions: Vec<Option<usize>>,
}

const TOP_KEYS: &[&str] = &[
    "name",
    "description",
    "source",
    "generator",
    "robot",
    "friction",
    "friction_edges",
    "regions",
    "terrain",
    "start",
    "goal",
    "horizon",
    "contact",
    "motion",
];

/// What the command line overrides in a scenario file ([`Scenario::from_file_with`]).
#[derive(Clone, Copy, Debug, Default)]
pub struct Overrides<'a> {
    /// The robot: a built-in name or a robot JSON file (relative to the current directory).
    pub robot: Option<&'a str>,
    /// `horizon.steps`.
    pub steps: Option<usize>,
    /// `horizon.plans`.
    pub plans: Option<usize>,
}

/// Largest robot file accepted (bytes).
const MAX_ROBOT_BYTES: u64 = 1 << 20;

/// The robot of a scenario's `"robot"` field: a built-in name ([`Robot::PRESETS`]), a path to a
/// robot JSON file (relative to `base_dir`, the scenario's directory), or an inline robot
/// object. Returns the robot and the preset name to write back (`None` for a file or an
/// inline object, which [`Scenario::to_json_value`] writes inline).
fn robot_from_value(
    value: &Value,
    base_dir: Option<&Path>,
) -> Result<(Robot, Option<String>), PlannerError> {
    match value {
        Value::String(s) => {
            if let Some(r) = Robot::preset(s) {
                return Ok((r, Some(s.clone())));
            }
            let path = match base_dir {
                Some(d) if Path::new(s).is_relative() => d.join(s),
                _ => PathBuf::from(s),
            };
            if !path.is_file() {
                return Err(json::invalid(
                    "robot",
                    format!(
                        "{s:?} is neither a built-in robot ({}) nor a robot file ({} not found)",
                        Robot::PRESETS.join(", "),
                        path.display()
                    ),
                ));
            }
            limits::check_file_size(&path, MAX_ROBOT_BYTES)?;
            let text = std::fs::read_to_string(&path).map_err(|e| PlannerError::Io {
                path: path.display().to_string(),
                message: e.to_string(),
            })?;
            let v = json::parse_strict(&text).map_err(|e| match e {
                PlannerError::Json(m) => PlannerError::Json(format!("{}: {m}", path.display())),
                other => other,
            })?;
            if !v.is_object() {
                return Err(json::invalid(
                    "robot",
                    format!(
                        "{}: expected a robot object, found {}",
                        path.display(),
                        json::describe(&v)
                    ),
                ));
            }
            robot_from_object(&v, &format!("robot ({})", path.display())).map(|r| (r, None))
        }
        Value::Object(_) => robot_from_object(value, "robot").map(|r| (r, None)),
        other => Err(json::invalid(
            "robot",
            format!(
                "expected a built-in robot name ({}), a robot file path or a robot object, found {}",
                Robot::PRESETS.join(", "),
                json::describe(other)
            ),
        )),
    }
}

/// An inline robot object, its leg count bounded before the loader iterates over legs.
fn robot_from_object(value: &Value, field: &str) -> Result<Robot, PlannerError> {
    if let Some(Value::Array(legs)) = value.get("legs") {
        limits::check_count(
            &format!("{field}.legs"),
            "legs",
            legs.len(),
            limits::MAX_LEGS,
        )?;
    }
    Robot::from_json_value(value, field)
}

impl Scenario {
    /// Parses and validates a scenario from JSON text.
    pub fn from_json_str(text: &str) -> Result<Scenario, PlannerError> {
        let value = json::parse_strict(text)?;
        Scenario::from_json_value(&value)
    }

    /// Reads, parses and validates a scenario file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Scenario, PlannerError> {
        Scenario::from_file_with(path, &Overrides::default())
    }

    /// Reads a scenario file with the command line's [`Overrides`] applied before validation:
    /// the robot (a built-in name, [`Robot::PRESETS`], or a robot JSON file relative to the
    /// current directory; `strider plan --robot`) and `horizon.steps` / `horizon.plans`. The
    /// start stance, when `start.feet` is not given, is the new robot's nominal stance; explicit
    /// `start.feet` must match its legs.
    pub fn from_file_with(
        path: impl AsRef<Path>,
        overrides: &Overrides<'_>,
    ) -> Result<Scenario, PlannerError> {
        let path = path.as_ref();
        limits::check_file_size(path, limits::MAX_SCENARIO_BYTES)?;
        let text = std::fs::read_to_string(path).map_err(|e| PlannerError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        let base = path.parent().filter(|d| !d.as_os_str().is_empty());
        let robot = match overrides.robot {
            Some(r) if Robot::preset(r).is_none() => Some(
                std::path::absolute(r)
                    .map_err(|e| PlannerError::Io {
                        path: r.to_string(),
                        message: e.to_string(),
                    })?
                    .display()
                    .to_string(),
            ),
            other => other.map(str::to_string),
        };
        json::parse_strict(&text)
            .and_then(|mut value| {
                if let Some(top) = value.as_object_mut() {
                    if let Some(r) = &robot {
                        top.insert("robot".into(), Value::String(r.clone()));
                    }
                    for (key, v) in [("steps", overrides.steps), ("plans", overrides.plans)] {
                        if let Some(v) = v {
                            let h = top.entry("horizon").or_insert_with(|| json!({}));
                            if let Some(h) = h.as_object_mut() {
                                h.insert(key.into(), json!(v));
                            }
                        }
                    }
                }
                Scenario::from_json_value_in(&value, base)
            })
            .map_err(|e| match e {
                PlannerError::Json(m) => PlannerError::Json(format!("{}: {m}", path.display())),
                other => other,
            })
    }

    /// Validates a scenario given as a JSON value (a relative `terrain.heightmap` is resolved
    /// against the current directory).
    pub fn from_json_value(value: &Value) -> Result<Scenario, PlannerError> {
        Scenario::from_json_value_in(value, None)
    }

    /// Validates a scenario given as a JSON value whose relative `terrain.heightmap` path is
    /// resolved against `base_dir` (the scenario file's directory).
    pub fn from_json_value_in(
        value: &Value,
        base_dir: Option<&Path>,
    ) -> Result<Scenario, PlannerError> {
        let top = Obj::new(value, "", TOP_KEYS)?;
        let name = json::name(top.req("name")?, "name")?;
        let description = optional_string(&top, "description")?;
        let source = optional_string(&top, "source")?;
        let generator = read_generator(&top)?;
        let (robot, robot_preset) = robot_from_value(top.req("robot")?, base_dir)?;
        limits::check_count("robot.legs", "legs", robot.num_legs(), limits::MAX_LEGS)?;
        let (friction, friction_edges) = read_friction(&top)?;
        let regions = read_regions(&top, base_dir)?;
        let start = read_start(&top, &robot)?;
        let g = Obj::new(top.req("goal")?, "goal", &["position", "yaw"])?;
        let goal = pose(&g)?;

        let horizon = read_horizon(&top, &robot)?;
        let (contact, motion) = read_settings(&top)?;
        check_work(&robot, &regions, &horizon, &contact, &motion)?;

        let (start_stance, start_regions) = resolve_start(&robot, &regions, &start)?;
        let (goal_stance, goal_regions) = resolve_goal(&robot, &regions, &goal, &start_stance);

        Ok(Scenario {
            name,
            description,
            source,
            generator,
            robot,
            robot_preset,
            friction,
            friction_edges,
            regions,
            start,
            goal,
            horizon,
            contact,
            motion,
            start_stance,
            start_regions,
            goal_stance,
            goal_regions,
        })
    }

    /// The scenario in the file format (defaults written out; `start.feet` only if given).
    pub fn to_json_value(&self) -> Value {
        let mut top = Map::new();
        top.insert("name".into(), json!(self.name));
        if let Some(d) = &self.description {
            top.insert("description".into(), json!(d));
        }
        if let Some(s) = &self.source {
            top.insert("source".into(), json!(s));
        }
        if let Some(g) = &self.generator {
            top.insert("generator".into(), g.clone());
        }
        let robot = match &self.robot_preset {
            Some(p) => json!(p),
            None => self.robot.to_json_value(),
        };
        top.insert("robot".into(), robot);
        top.insert("friction".into(), json::num(self.friction));
        top.insert("friction_edges".into(), json!(self.friction_edges));
        let regions: Vec<Value> = self
            .regions
            .iter()
            .map(|r| {
                let mut o = Map::new();
                o.insert("name".into(), json!(r.name()));
                o.insert(
                    "vertices".into(),
                    Value::Array(r.vertices().iter().map(|v| json::nums(v)).collect()),
                );
                if let Some(mu) = r.friction() {
                    o.insert("friction".into(), json::num(mu));
                }
                Value::Object(o)
            })
            .collect();
        top.insert("regions".into(), Value::Array(regions));
        let mut start = Map::new();
        start.insert("position".into(), json::nums(&self.start.pose.position));
        start.insert("yaw".into(), json::num(self.start.pose.yaw));
        if let Some(feet) = &self.start.feet {
            let map: Map<String, Value> = self
                .robot
                .legs
                .iter()
                .zip(feet)
                .map(|(l, f)| (l.name.clone(), json::nums(f)))
                .collect();
            start.insert("feet".into(), Value::Object(map));
        }
        top.insert("start".into(), Value::Object(start));
        top.insert(
            "goal".into(),
            json!({"position": json::nums(&self.goal.position), "yaw": json::num(self.goal.yaw)}),
        );
        top.insert(
            "horizon".into(),
            json!({"steps": self.horizon.steps, "plans": self.horizon.plans}),
        );
        top.insert(
            "contact".into(),
            serde_json::to_value(&self.contact).unwrap_or(Value::Null),
        );
        top.insert(
            "motion".into(),
            serde_json::to_value(&self.motion).unwrap_or(Value::Null),
        );
        Value::Object(top)
    }

    /// Short identifier.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// What the scenario tests, if given.
    pub fn description(&self) -> Option<&str> {
        self.description.as_deref()
    }

    /// Where its numbers come from, if given.
    pub fn source(&self) -> Option<&str> {
        self.source.as_deref()
    }

    /// The `generator` object of a generated scenario (family, seed, params), kept as written.
    pub fn generator(&self) -> Option<&Value> {
        self.generator.as_ref()
    }

    /// The robot (the built-in LittleDog for `"robot": "littledog"`).
    pub fn robot(&self) -> &Robot {
        &self.robot
    }

    /// The scenario's Coulomb friction coefficient μ.
    pub fn friction(&self) -> f64 {
        self.friction
    }

    /// The friction coefficient of region `r`: its override, else the scenario's μ.
    ///
    /// # Panics
    /// If `r >= self.regions().len()`.
    pub fn region_friction(&self, r: usize) -> f64 {
        self.regions[r].friction().unwrap_or(self.friction)
    }

    /// Number of edges `n_e` of the linearised friction cones.
    pub fn friction_edges(&self) -> usize {
        self.friction_edges
    }

    /// The safe regions in file order.
    pub fn regions(&self) -> &[Region] {
        &self.regions
    }

    /// Index of the region called `name`.
    pub fn region_index(&self, name: &str) -> Option<usize> {
        self.regions.iter().position(|r| r.name() == name)
    }

    /// The region under `(x, y)`: among the regions whose polygon contains the point seen from
    /// above, the one whose plane is highest there (the first in file order on a tie).
    pub fn region_under(&self, x: f64, y: f64) -> Option<usize> {
        region_under(&self.regions, x, y)
    }

    /// The start as written (trunk pose, explicit feet if any).
    pub fn start(&self) -> &Start {
        &self.start
    }

    /// The goal trunk pose.
    pub fn goal(&self) -> &TrunkPose {
        &self.goal
    }

    /// The planning horizon.
    pub fn horizon(&self) -> Horizon {
        self.horizon
    }

    /// Stage-1 settings (defaults of FORMULATION.md §12 with the scenario's overrides).
    pub fn contact(&self) -> &ContactSettings {
        &self.contact
    }

    /// Stage-2 settings (defaults of FORMULATION.md §12 with the scenario's overrides).
    pub fn motion(&self) -> &MotionSettings {
        &self.motion
    }

    /// The start stance `f⁰` `[x, y, z]`, one foot per leg in the robot's order (S1).
    pub fn start_stance(&self) -> Vec<[f64; 3]> {
        self.start_stance.clone()
    }

    /// The region each start foot stands in, in leg order.
    pub fn start_regions(&self) -> &[usize] {
        &self.start_regions
    }

    /// The goal stance `g` `[x, y, z]`: the nominal stance at the goal pose, one foot per leg;
    /// each foot at the height of the region under it, else at its start height.
    pub fn goal_stance(&self) -> Vec<[f64; 3]> {
        self.goal_stance.clone()
    }

    /// The region under each goal foot, if any, in leg order.
    pub fn goal_regions(&self) -> &[Option<usize>] {
        &self.goal_regions
    }

    /// The same terrain, robot and settings with a new start (trunk pose and, optionally,
    /// explicit feet) and goal, validated as the loader validates `start` and `goal`: finite
    /// coordinates within [`MAX_COORDINATE`](crate::limits::MAX_COORDINATE), `|yaw| ≤ 4π`, one
    /// foot per leg, every start foot inside a region at its height. Errors name the field
    /// (`start.feet.FL[2]`, `goal.yaw`, ...). This is what [`crate::contact::Replanner`] calls
    /// before every replan.
    pub fn retarget(&self, start: &Start, goal: &TrunkPose) -> Result<Scenario, PlannerError> {
        if let Some(feet) = &start.feet {
            if feet.len() != self.robot.num_legs() {
                return Err(json::invalid(
                    "start.feet",
                    format!(
                        "expected one foot per leg ({}), found {}",
                        self.robot.num_legs(),
                        feet.len()
                    ),
                ));
            }
            for (l, f) in self.robot.legs.iter().zip(feet) {
                let path = json::join("start.feet", &l.name);
                for (i, &x) in f.iter().enumerate() {
                    json::check_coordinate(x, &json::index(&path, i))?;
                }
            }
        }
        check_pose(&start.pose, "start")?;
        check_pose(goal, "goal")?;
        let (start_stance, start_regions) = resolve_start(&self.robot, &self.regions, start)?;
        let (goal_stance, goal_regions) =
            resolve_goal(&self.robot, &self.regions, goal, &start_stance);
        Ok(Scenario {
            start: start.clone(),
            goal: *goal,
            start_stance,
            start_regions,
            goal_stance,
            goal_regions,
            ..self.clone()
        })
    }

    /// Replaces the stage-1 settings after validating them (errors at `contact.*`).
    pub fn set_contact(&mut self, contact: ContactSettings) -> Result<(), PlannerError> {
        contact.validate("contact")?;
        check_work(
            &self.robot,
            &self.regions,
            &self.horizon,
            &contact,
            &self.motion,
        )?;
        self.contact = contact;
        Ok(())
    }

    /// Replaces the stage-2 settings after validating them (errors at `motion.*`).
    pub fn set_motion(&mut self, motion: MotionSettings) -> Result<(), PlannerError> {
        motion.validate("motion")?;
        check_work(
            &self.robot,
            &self.regions,
            &self.horizon,
            &self.contact,
            &motion,
        )?;
        self.motion = motion;
        Ok(())
    }

    /// Replaces the horizon after validating it (errors at `horizon.*`).
    pub fn set_horizon(&mut self, horizon: Horizon) -> Result<(), PlannerError> {
        check_horizon(&horizon, &self.robot)?;
        check_work(
            &self.robot,
            &self.regions,
            &horizon,
            &self.contact,
            &self.motion,
        )?;
        self.horizon = horizon;
        Ok(())
    }
}

impl Serialize for Scenario {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        self.to_json_value().serialize(serializer)
    }
}

impl<'de> Deserialize<'de> for Scenario {
    /// Deserialises through [`Scenario::from_json_value`], so the result is validated.
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let value = Value::deserialize(deserializer)?;
        Scenario::from_json_value(&value).map_err(serde::de::Error::custom)
    }
}

/// `generator`: the object a generated scenario records (family, seed, params), if any.
fn read_generator(top: &Obj<'_>) -> Result<Option<Value>, PlannerError> {
    let generator = top.opt("generator").cloned();
    if let Some(g) = &generator {
        if !g.is_object() {
            return Err(json::invalid(
                "generator",
                format!(
                    "expected an object (family, seed, params), found {}",
                    json::describe(g)
                ),
            ));
        }
    }
    Ok(generator)
}

/// `friction` (0 < μ ≤ [`MAX_FRICTION`]) and `friction_edges` (3 to the limit).
fn read_friction(top: &Obj<'_>) -> Result<(f64, usize), PlannerError> {
    let friction = json::positive(top.req("friction")?, "friction")?;
    if friction > MAX_FRICTION {
        return Err(PlannerError::InvalidField {
            field: "friction".into(),
            message: format!(
                "μ = {friction} is not a friction coefficient (0 < μ ≤ {MAX_FRICTION})"
            ),
        });
    }
    let friction_edges = match top.opt("friction_edges") {
        None => DEFAULT_FRICTION_EDGES,
        Some(v) => {
            let n = json::integer(v, "friction_edges")?;
            if n < 3 {
                return Err(json::invalid(
                    "friction_edges",
                    format!("must be >= 3, found {n}"),
                ));
            }
            let n = usize::try_from(n).unwrap_or(usize::MAX);
            limits::check_count(
                "friction_edges",
                "friction-cone edges",
                n,
                limits::MAX_FRICTION_EDGES,
            )?;
            n
        }
    };
    Ok((friction, friction_edges))
}

/// `regions` and the regions extracted from `terrain` (names unique across both).
fn read_regions(top: &Obj<'_>, base_dir: Option<&Path>) -> Result<Vec<Region>, PlannerError> {
    let terrain = top.opt("terrain");
    let regions_json = match (top.opt("regions"), terrain) {
        (Some(v), _) => json::array(v, "regions")?,
        (None, Some(_)) => &[],
        (None, None) => {
            return Err(json::invalid(
                "regions",
                "missing field (give \"regions\" or \"terrain\")",
            ))
        }
    };
    if regions_json.is_empty() && terrain.is_none() {
        return Err(json::invalid("regions", "at least one region is required"));
    }
    limits::check_count(
        "regions",
        "regions",
        regions_json.len(),
        limits::MAX_REGIONS,
    )?;
    let mut regions: Vec<Region> = Vec::with_capacity(regions_json.len());
    for (i, rv) in regions_json.iter().enumerate() {
        let rpath = json::index("regions", i);
        let r = Obj::new(rv, &rpath, &["name", "vertices", "friction"])?;
        let rname = json::name(r.req("name")?, &r.path_of("name"))?;
        if let Some(j) = regions.iter().position(|q| q.name() == rname) {
            return Err(json::invalid(
                &r.path_of("name"),
                format!("duplicate region name {rname:?} (also regions[{j}])"),
            ));
        }
        let vpath = r.path_of("vertices");
        let vjson = json::array(r.req("vertices")?, &vpath)?;
        limits::check_count(&vpath, "vertices", vjson.len(), limits::MAX_VERTICES)?;
        let vertices = vjson
            .iter()
            .enumerate()
            .map(|(k, v)| json::point::<3>(v, &json::index(&vpath, k)))
            .collect::<Result<Vec<_>, _>>()?;
        let rfriction = match r.opt("friction") {
            None => None,
            Some(v) => Some(json::positive(v, &r.path_of("friction"))?),
        };
        regions.push(Region::build(&rpath, rname, vertices, rfriction)?);
    }
    // A height map resolves into ordinary regions here (crate::terrain).
    if let Some(tv) = terrain {
        let spec = crate::terrain::TerrainSpec::from_value(tv, "terrain", base_dir)?;
        for r in spec.regions()? {
            if let Some(j) = regions.iter().position(|q| q.name() == r.name()) {
                return Err(json::invalid(
                    &format!("regions[{j}].name"),
                    format!(
                        "{:?} is also the name of a region extracted from the terrain",
                        r.name()
                    ),
                ));
            }
            regions.push(r);
        }
    }
    Ok(regions)
}

/// `start`: the trunk pose and, if given, the feet.
fn read_start(top: &Obj<'_>, robot: &Robot) -> Result<Start, PlannerError> {
    let s = Obj::new(top.req("start")?, "start", &["position", "yaw", "feet"])?;
    let start_pose = pose(&s)?;
    let feet = match s.opt("feet") {
        None => None,
        Some(v) => Some(explicit_feet(v, &s.path_of("feet"), robot)?),
    };
    let start = Start {
        pose: start_pose,
        feet,
    };
    Ok(start)
}

/// `horizon`: steps per plan and plans, checked against the robot and the limits.
fn read_horizon(top: &Obj<'_>, robot: &Robot) -> Result<Horizon, PlannerError> {
    let h = Obj::new(top.req("horizon")?, "horizon", &["steps", "plans"])?;
    let steps = json::integer(h.req("steps")?, "horizon.steps")?;
    let plans = match h.opt("plans") {
        None => 1,
        Some(v) => json::integer(v, "horizon.plans")?,
    };
    // Saturate: anything beyond usize is beyond the limits checked next.
    let to_usize = |n: u64| usize::try_from(n).unwrap_or(usize::MAX);
    let horizon = Horizon {
        steps: to_usize(steps),
        plans: to_usize(plans),
    };
    check_horizon(&horizon, robot)?;
    Ok(horizon)
}

/// `contact` and `motion`: the settings of both stages (defaults for missing keys), validated.
fn read_settings(top: &Obj<'_>) -> Result<(ContactSettings, MotionSettings), PlannerError> {
    let contact: ContactSettings = match top.opt("contact") {
        None => ContactSettings::default(),
        Some(v) => settings::from_value(v, "contact")?,
    };
    contact.validate("contact")?;
    let motion: MotionSettings = match top.opt("motion") {
        None => MotionSettings::default(),
        Some(v) => settings::from_value(v, "motion")?,
    };
    motion.validate("motion")?;
    Ok((contact, motion))
}

fn optional_string(obj: &Obj<'_>, key: &str) -> Result<Option<String>, PlannerError> {
    obj.opt(key)
        .map(|v| json::string(v, &obj.path_of(key)).map(str::to_owned))
        .transpose()
}

/// Largest accepted |yaw| (rad): the planner works with the yaw as a continuous angle, so a
/// value of many turns is almost certainly a unit mistake.
pub const MAX_ABS_YAW: f64 = 4.0 * std::f64::consts::PI;

fn pose(obj: &Obj<'_>) -> Result<TrunkPose, PlannerError> {
    let path = obj.path_of("yaw");
    let yaw = check_yaw(json::number(obj.req("yaw")?, &path)?, &path)?;
    Ok(TrunkPose {
        position: json::point::<2>(obj.req("position")?, &obj.path_of("position"))?,
        yaw,
    })
}

/// A pose given in code (not read from JSON): finite coordinates within range, `|yaw| ≤ 4π`;
/// errors name `{what}.position[i]` / `{what}.yaw`.
fn check_pose(p: &TrunkPose, what: &str) -> Result<(), PlannerError> {
    let path = format!("{what}.position");
    for (i, &x) in p.position.iter().enumerate() {
        json::check_coordinate(x, &json::index(&path, i))?;
    }
    let path = format!("{what}.yaw");
    check_yaw(json::check_finite(p.yaw, &path)?, &path)?;
    Ok(())
}

/// `yaw` if `|yaw| ≤ 4π`, else an error naming `path`.
fn check_yaw(yaw: f64, path: &str) -> Result<f64, PlannerError> {
    if yaw.abs() > MAX_ABS_YAW {
        return Err(json::invalid(
            path,
            format!("yaw {yaw} rad is more than two turns (|yaw| ≤ 4π); give it in radians"),
        ));
    }
    Ok(yaw)
}

/// `start.feet`: an object with one `[x, y, z]` per leg name, every leg present.
fn explicit_feet(v: &Value, path: &str, robot: &Robot) -> Result<Vec<[f64; 3]>, PlannerError> {
    let map = v.as_object().ok_or_else(|| {
        json::invalid(
            path,
            format!(
                "expected an object {{leg: [x, y, z]}}, found {}",
                json::describe(v)
            ),
        )
    })?;
    for key in map.keys() {
        if robot.leg_index(key).is_none() {
            return Err(json::invalid(
                &json::join(path, key),
                format!(
                    "unknown leg name {key:?} (legs: {})",
                    robot.leg_names().join(", ")
                ),
            ));
        }
    }
    robot
        .legs
        .iter()
        .map(|leg| {
            let fpath = json::join(path, &leg.name);
            let fv = map
                .get(&leg.name)
                .ok_or_else(|| json::invalid(&fpath, "missing field (give every leg's foot)"))?;
            json::point::<3>(fv, &fpath)
        })
        .collect()
}

fn check_horizon(h: &Horizon, robot: &Robot) -> Result<(), PlannerError> {
    let legs = robot.num_legs();
    if h.steps < 1 {
        return Err(json::invalid(
            "horizon.steps",
            format!("must be >= 1, found {}", h.steps),
        ));
    }
    if h.steps.checked_rem(legs) != Some(0) {
        return Err(json::invalid(
            "horizon.steps",
            format!("{} is not a multiple of the robot's {legs} legs", h.steps),
        ));
    }
    if h.plans < 1 {
        return Err(json::invalid(
            "horizon.plans",
            format!("must be >= 1, found {}", h.plans),
        ));
    }
    limits::check_count(
        "horizon.steps",
        "movable steps per plan",
        h.steps,
        limits::MAX_STEPS,
    )?;
    limits::check_count("horizon.plans", "plans", h.plans, limits::MAX_PLANS)?;
    Ok(())
}

/// The work a scenario asks for, bounded before anything is built: the estimated stage-1 model
/// size (the larger of the two gait encodings) and the estimated number of motion samples.
fn check_work(
    robot: &Robot,
    regions: &[Region],
    h: &Horizon,
    contact: &ContactSettings,
    motion: &MotionSettings,
) -> Result<(), PlannerError> {
    let edges: Vec<usize> = regions.iter().map(|r| r.halfspaces().len()).collect();
    for matrix in [false, true] {
        crate::estimate::ContactModelSize::estimate(
            robot,
            &edges,
            h.steps,
            contact.octagon_sides,
            matrix,
        )
        .check(h.steps, regions.len())?;
    }
    let samples =
        crate::estimate::max_samples_estimate(robot, motion, h.steps.saturating_mul(h.plans));
    if !(samples <= limits::MAX_SAMPLES as f64) {
        return Err(json::invalid(
            "horizon",
            format!(
                "{} plan(s) of {} steps with motion.dt = {} s could need up to {samples:.0} motion \
                 samples, more than the limit of {} (planner::limits::MAX_SAMPLES): plan fewer \
                 steps or plans, or raise motion.dt",
                h.plans,
                h.steps,
                motion.dt,
                limits::MAX_SAMPLES
            ),
        ));
    }
    Ok(())
}

fn region_under(regions: &[Region], x: f64, y: f64) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for (i, r) in regions.iter().enumerate() {
        if r.contains_xy(x, y) {
            let z = r.height_at(x, y);
            if !matches!(best, Some((_, bz)) if bz >= z) {
                best = Some((i, z));
            }
        }
    }
    best.map(|(i, _)| i)
}

fn fmt_point(p: &[f64]) -> String {
    let parts: Vec<String> = p.iter().map(|x| format!("{x:.4}")).collect();
    format!("({})", parts.join(", "))
}

/// The start stance and the region of each start foot.
fn resolve_start(
    robot: &Robot,
    regions: &[Region],
    start: &Start,
) -> Result<(Vec<[f64; 3]>, Vec<usize>), PlannerError> {
    let mut stance = Vec::with_capacity(robot.num_legs());
    let mut labels = Vec::with_capacity(robot.num_legs());
    match &start.feet {
        None => {
            for (leg, l) in robot.legs.iter().enumerate() {
                let [x, y] = robot.nominal_foot(leg, start.pose.position, start.pose.yaw);
                let r = region_under(regions, x, y).ok_or_else(|| {
                    json::invalid(
                        "start.position",
                        format!(
                            "the nominal foot of leg {} at {} is not inside any region",
                            l.name,
                            fmt_point(&[x, y])
                        ),
                    )
                })?;
                stance.push([x, y, regions[r].height_at(x, y)]);
                labels.push(r);
            }
        }
        Some(feet) => {
            for (l, f) in robot.legs.iter().zip(feet) {
                let [x, y, z] = *f;
                let fpath = json::join("start.feet", &l.name);
                let mut best: Option<(usize, f64)> = None;
                for (i, r) in regions.iter().enumerate() {
                    if r.contains_xy(x, y) {
                        let dz = (z - r.height_at(x, y)).abs();
                        if !matches!(best, Some((_, bd)) if bd <= dz) {
                            best = Some((i, dz));
                        }
                    }
                }
                match best {
                    None => {
                        return Err(json::invalid(
                            &fpath,
                            format!(
                                "the foot of leg {} at {} is not inside any region",
                                l.name,
                                fmt_point(f)
                            ),
                        ))
                    }
                    Some((i, dz)) if dz > START_FOOT_PLANE_TOL => {
                        return Err(json::invalid(
                            &fpath,
                            format!(
                            "the foot of leg {} at {} is {dz:.4} m off the plane of region {:?} \
                                 under it (tolerance {START_FOOT_PLANE_TOL:e} m)",
                            l.name,
                            fmt_point(f),
                            regions[i].name()
                        ),
                        ))
                    }
                    Some((i, _)) => {
                        stance.push(*f);
                        labels.push(i);
                    }
                }
            }
        }
    }
    Ok((stance, labels))
}

/// The goal stance and the region under each goal foot.
fn resolve_goal(
    robot: &Robot,
    regions: &[Region],
    goal: &TrunkPose,
    start_stance: &[[f64; 3]],
) -> (Vec<[f64; 3]>, Vec<Option<usize>>) {
    robot
        .nominal_stance(goal.position, goal.yaw)
        .into_iter()
        .zip(start_stance)
        .map(|([x, y], s)| match region_under(regions, x, y) {
            Some(r) => ([x, y, regions[r].height_at(x, y)], Some(r)),
            None => ([x, y, s[2]], None),
        })
        .unzip()
}
