//! Generated scenarios: terrain families built from a seed and a few documented parameters
//! (`strider generate FAMILY --seed N [--param k=v ...]`).
//!
//! Families (one file each, registered in [`FAMILIES`]): `stairs`, `stones`, `gap`, `beam`,
//! `slope`, `turn`, `rubble` and `mixed`. Every family writes an ordinary scenario
//! (`scenarios/README.md`): planar convex counter-clockwise regions with upward normals, the start
//! and goal trunk poses, a horizon and μ, plus `description`, `source` (the command line that
//! reproduces it) and `generator` (`{"family", "seed", "robot", "params"}` with every parameter's
//! resolved value). The same seed and parameters give a byte-identical file: all randomness comes
//! from one `ChaCha8Rng` seeded with the seed, drawn in a fixed order, and the JSON is written with
//! sorted keys and coordinates rounded to 1e-7 m.
//!
//! ## Reachability by construction: the witness walk
//!
//! Stage 1 is always feasible (standing still satisfies every row of §2.3), so what a generator
//! must guarantee is that the goal can be *reached*. Each family designs its terrain around a
//! trunk path (straight along +x, a circular arc, or a turn in place) and then
//! [`witness`] walks the robot along that path greedily: each block takes the farthest path point
//! whose nominal stance (S8, with the piecewise-linear sin/cos of S3 — the values the MICP uses)
//! satisfies the reach box S10 against the previous block's nominal stance (with 5 mm to spare),
//! the yaw step S11, the height step S12 (2 mm to spare) and puts every foot at least
//! [`FOOT_MARGIN`] inside a region (S13), on its plane. Feet at the nominal stance satisfy the
//! shape box S9 exactly. The walk is a feasible stage-1 solution with one block per stance; if the
//! walk does not reach the end of the path the generator fails with
//! [`PlannerError::Generate`] (the tests run every family over many seeds, so this is a bug, not an
//! expected outcome). Families that remove pieces at random (missing stones) keep a removal only if
//! the walk still reaches the goal. [`verify_witness`] re-checks a walk against the *loaded*
//! scenario (after rounding), independently of the search.
//!
//! The horizon is derived from the walk: `steps` = 3 blocks (12 steps) for a quadruped, 2 blocks
//! for robots with more legs, and `plans` = ⌈walk blocks / blocks per plan⌉ + 1, so the receding
//! plans have room to reach the goal; both can be overridden with the common parameters `steps`
//! and `plans`.
//!
//! `--heightmap` ([`heightmap`]) rasterises the same regions into a 16-bit PNG height map.
//!
//! Hand-written here: the greedy witness walk and its check (they are the planner's own rows
//! S8–S13 evaluated at a point), a 2-D convex hull (Andrew's monotone chain, 20 lines) for merged
//! stones, and the rasteriser. Randomness is `rand`'s ChaCha8, PNG encoding the `image` crate.

mod beam;
mod design;
mod gap;
pub mod heightmap;
mod mixed;
pub mod params;
mod rubble;
mod sections;
mod shapes;
mod slope;
mod stairs;
mod stone;
mod stones;
mod turn;
pub mod witness;

use rand::SeedableRng;
use serde_json::{json, Map, Value};

use crate::error::PlannerError;
use crate::robot::Robot;
use crate::scenario::{Scenario, TrunkPose};
pub use design::Geometry;
use design::{Design, Rng};
pub use heightmap::Heightmap;
pub use params::{ParamKind, ParamSpec, ParamValue, Params, Resolved};
pub use witness::{verify_witness, FOOT_MARGIN};

/// A generator family: its name, what it builds, its parameters and its builder.
pub struct Family {
    /// The name on the command line (`stairs`).
    pub name: &'static str,
    /// One sentence: what the terrain is and what it tests.
    pub summary: &'static str,
    /// The family's own parameters (the [`COMMON_PARAMS`] apply to every family as well).
    pub params: &'static [ParamSpec],
    build: fn(&Resolved, &Geometry, &mut Rng) -> Result<Design, PlannerError>,
}

impl Family {
    /// Every parameter: the family's own, then the [`COMMON_PARAMS`].
    pub fn all_params(&self) -> Vec<ParamSpec> {
        self.params.iter().chain(COMMON_PARAMS).copied().collect()
    }
}

/// Parameters every family accepts.
pub const COMMON_PARAMS: &[ParamSpec] = &[
    ParamSpec::number("friction", "Coulomb friction coefficient μ of every region", 1.0, 0.3, 1.5),
    ParamSpec::integer(
        "steps",
        "movable steps per receding plan (a multiple of the legs; 0 = 3 blocks for a quadruped, 2 otherwise)",
        0,
        0,
        48,
    ),
    ParamSpec::integer(
        "plans",
        "receding plans (0 = enough for the witness walk plus one)",
        0,
        0,
        50,
    ),
];

/// The families, in documentation order.
pub const FAMILIES: &[Family] = &[
    Family {
        name: "stairs",
        summary: "a flight of stairs up or down between two landings (rise, run, jittered per step)",
        params: stairs::PARAMS,
        build: stairs::build,
    },
    Family {
        name: "stones",
        summary: "stepping stones in one lane per foot line, with spacing, missing stones and height jitter",
        params: stones::PARAMS,
        build: stones::build,
    },
    Family {
        name: "gap",
        summary: "a gap across the path that every foot must step over",
        params: gap::PARAMS,
        build: gap::build,
    },
    Family {
        name: "beam",
        summary: "a narrow bridge of planks, or two narrow rails (one per side), over empty space",
        params: beam::PARAMS,
        build: beam::build,
    },
    Family {
        name: "slope",
        summary: "a run of tilted boards (random pitch and roll) between flat landings",
        params: slope::PARAMS,
        build: slope::build,
    },
    Family {
        name: "turn",
        summary: "a turn in place on flat ground, or a walk along a curved corridor",
        params: turn::PARAMS,
        build: turn::build,
    },
    Family {
        name: "rubble",
        summary: "many small convex stones at random heights, a path of them under the feet and more around",
        params: rubble::PARAMS,
        build: rubble::build,
    },
    Family {
        name: "mixed",
        summary: "a course of random sections (stairs, stones, gap, slope, beam, rubble) between short landings",
        params: mixed::PARAMS,
        build: mixed::build,
    },
];

/// The families with their parameter documentation.
pub fn families() -> &'static [Family] {
    FAMILIES
}

/// The family called `name`.
pub fn family(name: &str) -> Option<&'static Family> {
    FAMILIES.iter().find(|f| f.name == name)
}

/// A generated scenario: the JSON written to the file, the validated scenario, and the witness
/// walk that shows the goal is reachable.
#[derive(Debug, Clone)]
pub struct GeneratedScenario {
    /// The family's name.
    pub family: &'static str,
    /// The seed.
    pub seed: u64,
    /// Every parameter's value (defaults filled in).
    pub params: Resolved,
    /// The scenario file's contents (with `regions`).
    pub json: Value,
    /// The same scenario, loaded and validated by [`Scenario::from_json_value`].
    pub scenario: Scenario,
    /// The witness walk: one trunk pose per block, from the start pose to the goal pose; the feet
    /// stand at the nominal stance (piecewise-linear yaw) of each pose.
    pub witness: Vec<TrunkPose>,
}

impl GeneratedScenario {
    /// The scenario file as pretty JSON text (a trailing newline included).
    pub fn to_json_string(&self) -> String {
        let mut s = serde_json::to_string_pretty(&self.json).unwrap_or_default();
        s.push('\n');
        s
    }

    /// The regions rasterised into a height map with `resolution` metres per pixel.
    pub fn heightmap(&self, resolution: f64) -> Result<Heightmap, PlannerError> {
        Heightmap::rasterise(self.scenario.regions(), resolution)
    }

    /// The scenario file for the height-map input: the same JSON with `"terrain"` (naming
    /// `png_name`, relative to the scenario file) instead of `"regions"`.
    pub fn heightmap_json(&self, map: &Heightmap, png_name: &str) -> Value {
        let mut v = self.json.clone();
        if let Value::Object(m) = &mut v {
            m.remove("regions");
            m.insert("terrain".into(), map.terrain_json(png_name));
        }
        v
    }
}

fn round7(x: f64) -> f64 {
    let r = (x * 1e7).round() / 1e7;
    if r == 0.0 {
        0.0
    } else {
        r
    }
}

fn num(x: f64) -> Value {
    json!(round7(x))
}

fn robot_json(robot: &Robot) -> Value {
    if *robot == Robot::littledog() {
        json!("littledog")
    } else {
        robot.to_json_value()
    }
}

/// Generates the scenario of `family` for `seed` with `params` (unset parameters take their
/// defaults) for `robot`.
///
/// Errors: an unknown family ([`PlannerError::InvalidField`] at `family`, listing the families),
/// a parameter that is unknown or out of range (at `params.KEY`, naming the range or the valid
/// keys), and [`PlannerError::Generate`] if the witness walk cannot reach the goal.
pub fn generate(
    family_name: &str,
    seed: u64,
    params: &Params,
    robot: &Robot,
) -> Result<GeneratedScenario, PlannerError> {
    let fam = family(family_name).ok_or_else(|| PlannerError::InvalidField {
        field: "family".into(),
        message: format!(
            "unknown family {family_name:?} (families: {})",
            FAMILIES
                .iter()
                .map(|f| f.name)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    })?;
    robot.validate()?;
    check_centred_offsets(fam, seed, robot)?;
    let specs = fam.all_params();
    let resolved = Resolved::new(fam.name, &specs, params)?;
    let geom = Geometry::of(robot);
    let mut rng = Rng::seed_from_u64(seed);
    let design = (fam.build)(&resolved, &geom, &mut rng)?;
    let fail = |message: String| PlannerError::Generate {
        family: fam.name.to_owned(),
        seed,
        message,
    };
    if design.path.is_empty() {
        return Err(fail("the family produced an empty path".into()));
    }
    let ground = witness::Ground::new(&design.regions)?;
    let walk = witness::search(&ground, &design.path, robot).map_err(|m| {
        fail(format!(
            "{m}: robot {} cannot cross this terrain with these parameters (try less extreme values)",
            robot.name
        ))
    })?;
    let (steps, plans) = horizon(&resolved, robot.num_legs(), walk.len())?;
    let value = ScenarioFile {
        fam,
        seed,
        robot,
        geom: &geom,
        resolved: &resolved,
        specs: &specs,
        design: &design,
        walk: &walk,
        steps,
        plans,
    }
    .to_json();
    let scenario = Scenario::from_json_value(&value)
        .map_err(|e| fail(format!("the generated scenario does not load: {e}")))?;
    let witness: Vec<TrunkPose> = walk
        .iter()
        .map(|p| TrunkPose {
            position: [round7(p[0]), round7(p[1])],
            yaw: round7(p[2]),
        })
        .collect();
    let problems = verify_witness(&scenario, &witness);
    if let Some(first) = problems.first() {
        return Err(fail(format!(
            "the witness walk fails on the written scenario: {first} ({} problems)",
            problems.len()
        )));
    }
    Ok(GeneratedScenario {
        family: fam.name,
        seed,
        params: resolved,
        json: value,
        scenario,
        witness,
    })
}

/// Rejects a robot whose nominal foot offsets do not sum to zero (the witness walk takes the
/// trunk at the stance centroid, S7).
fn check_centred_offsets(fam: &Family, seed: u64, robot: &Robot) -> Result<(), PlannerError> {
    let (sx, sy) = robot.legs.iter().fold((0.0, 0.0), |(a, b), l| {
        let o = l.nominal_offset(0.0);
        (a + o[0], b + o[1])
    });
    if sx.hypot(sy) > 1e-9 {
        return Err(PlannerError::Generate {
            family: fam.name.to_owned(),
            seed,
            message: format!(
                "robot {}: the nominal foot offsets must sum to zero (the witness walk takes the trunk at the stance centroid, S7); they sum to ({sx:.4}, {sy:.4})",
                robot.name
            ),
        });
    }
    Ok(())
}

/// The horizon `(steps, plans)` from the `steps` and `plans` parameters (0: from the witness walk
/// of `walk_len` poses) for a robot with `legs` legs.
fn horizon(
    resolved: &Resolved,
    legs: usize,
    walk_len: usize,
) -> Result<(usize, usize), PlannerError> {
    let blocks = walk_len.saturating_sub(1).max(1);
    let steps = match resolved.int("steps") {
        0 => legs * if legs == 4 { 3 } else { 2 },
        n => {
            let n = n as usize;
            if n.checked_rem(legs) != Some(0) {
                return Err(PlannerError::InvalidField {
                    field: "params.steps".into(),
                    message: format!("{n} is not a multiple of the robot's {legs} legs"),
                });
            }
            n
        }
    };
    let plans = match resolved.int("plans") {
        0 => blocks.div_ceil((steps / legs).max(1)) + 1,
        n => n as usize,
    };
    Ok((steps, plans))
}

/// Everything the generated scenario file is written from.
struct ScenarioFile<'a> {
    fam: &'a Family,
    seed: u64,
    robot: &'a Robot,
    geom: &'a Geometry,
    resolved: &'a Resolved,
    specs: &'a [ParamSpec],
    design: &'a Design,
    walk: &'a [[f64; 3]],
    steps: usize,
    plans: usize,
}

impl ScenarioFile<'_> {
    /// The command line that regenerates the file.
    fn source(&self) -> String {
        let (fam, seed) = (self.fam, self.seed);
        let mut source = format!("strider generate {} --seed {seed}", fam.name);
        if self.geom.robot != "littledog" {
            source.push_str(&format!(" --robot {}", self.geom.robot));
        }
        for p in self.resolved.non_default_pairs(self.specs) {
            source.push_str(&format!(" --param {p}"));
        }
        source
    }

    /// The scenario file's JSON (with `regions`).
    fn to_json(&self) -> Value {
        let (fam, seed, design, resolved) = (self.fam, self.seed, self.design, self.resolved);
        let start = design.path[0];
        let goal = design.path[design.path.len() - 1];
        let source = self.source();
        let regions: Vec<Value> = design
            .regions
            .iter()
            .map(|(name, vs)| {
                json!({
                    "name": name,
                    "vertices": vs.iter().map(|v| Value::Array(v.iter().map(|&x| num(x)).collect())).collect::<Vec<_>>(),
                })
            })
            .collect();
        let mut top = Map::new();
        top.insert("name".into(), json!(format!("{}_{seed}", fam.name)));
        top.insert(
            "description".into(),
            json!(format!(
                "{} Generated; a witness walk of {} blocks reaches the goal.",
                design.description,
                self.walk.len() - 1
            )),
        );
        top.insert("source".into(), json!(source));
        top.insert(
            "generator".into(),
            json!({"family": fam.name, "seed": seed, "robot": self.geom.robot, "params": resolved.to_json()}),
        );
        top.insert("robot".into(), robot_json(self.robot));
        top.insert("friction".into(), num(resolved.num("friction")));
        top.insert("regions".into(), Value::Array(regions));
        top.insert(
            "start".into(),
            json!({"position": [num(start[0]), num(start[1])], "yaw": num(start[2])}),
        );
        top.insert(
            "goal".into(),
            json!({"position": [num(goal[0]), num(goal[1])], "yaw": num(goal[2])}),
        );
        top.insert(
            "horizon".into(),
            json!({"steps": self.steps, "plans": self.plans}),
        );
        Value::Object(top)
    }
}

// ---------------------------------------------------------------------------------------------
// Geometry helpers shared by the families
// ---------------------------------------------------------------------------------------------
