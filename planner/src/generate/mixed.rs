//! `mixed`: a course of `sections` random sections between landings of length `landing`.
//!
//! Each section is drawn uniformly from stairs up, stairs down, stones, gap, slope, beam (bridge
//! or rails) and rubble, built with that family's default parameters; heights carry over from one
//! section to the next. The witness walk covers the whole course.

use super::design::{Design, Geometry, Rng};
use super::params::{ParamSpec, Params, Resolved};
use super::sections::{end_landing, landing_half_width, robot_limit, start_landing_end, SectionFn};
use super::shapes::{rect, straight_path};
use super::{beam, gap, rubble, slope, stairs, stones};
use crate::error::PlannerError;
use rand::RngExt;

/// Parameters of `mixed`.
pub(crate) const PARAMS: &[ParamSpec] = &[
    ParamSpec::integer("sections", "number of sections", 3, 1, 6),
    ParamSpec::number(
        "landing",
        "flat landing between sections (m); ≥ stance length + 0.04",
        0.3,
        0.2,
        0.6,
    ),
];

type Kind = (
    &'static str,
    &'static [ParamSpec],
    SectionFn,
    &'static [(&'static str, &'static str)],
);

const KINDS: &[Kind] = &[
    (
        "stairs up",
        stairs::PARAMS,
        stairs::section,
        &[("direction", "up")],
    ),
    (
        "stairs down",
        stairs::PARAMS,
        stairs::section,
        &[("direction", "down")],
    ),
    ("stones", stones::PARAMS, stones::section, &[]),
    ("gap", gap::PARAMS, gap::section, &[]),
    ("slope", slope::PARAMS, slope::section, &[]),
    ("bridge", beam::PARAMS, beam::section, &[("mode", "bridge")]),
    ("rails", beam::PARAMS, beam::section, &[("mode", "rails")]),
    ("rubble", rubble::PARAMS, rubble::section, &[]),
];

pub(crate) fn build(p: &Resolved, g: &Geometry, rng: &mut Rng) -> Result<Design, PlannerError> {
    let landing = p.num("landing");
    if landing < 2.0 * g.hx + 0.04 - 1e-12 {
        return Err(robot_limit(
            "landing",
            format!(
                "{landing} m is shorter than robot {}'s stance length {:.3} m + 0.04",
                g.robot,
                2.0 * g.hx
            ),
        ));
    }
    let hw = landing_half_width(g);
    let mut x = start_landing_end(g);
    let mut z = 0.0;
    let mut regions = vec![("start".to_owned(), rect(-g.hx - 0.2, x, -hw, hw, 0.0))];
    let mut names = Vec::new();
    let n = p.int("sections").max(1) as usize;
    for k in 0..n {
        let (name, specs, f, set) = KINDS[rng.random_range(0..KINDS.len())];
        let mut params = Params::new();
        for (key, v) in set {
            params = params.with_text(key, v);
        }
        let rp = Resolved::new(name, specs, &params)?;
        let s = f(&rp, g, rng, x, z, &format!("s{}_", k + 1))?;
        regions.extend(s.regions);
        names.push(name);
        x = s.x_end;
        z = s.z_end;
        if k + 1 < n {
            regions.push((
                format!("landing{}", k + 1),
                rect(x, x + landing, -hw, hw, z),
            ));
            x += landing;
        }
    }
    let (goal, end) = end_landing(g, x);
    regions.push(("goal".to_owned(), rect(x, end, -hw, hw, z)));
    Ok(Design {
        regions,
        path: straight_path(0.0, goal),
        description: format!("A mixed course: {}.", names.join(", then ")),
    })
}
