//! A short plan on each synthetic height map (issue 9): the scenario gives only a `"terrain"`
//! (a `.npy` map written to a temporary directory), the pipeline plans on the extracted regions,
//! the plan passes `Plan::validate` (what `strider check` runs), it lists the extracted regions
//! (PLAN_FORMAT's `regions`), and every foothold's z matches the height map under the foot
//! within 1 cm. Plans are kept small (8 steps, one plan, goal close) so this runs in seconds.

use crate::terrain_maps;

use planner::scenario::Scenario;
use planner::{Pipeline, Plan};
use serde_json::json;
use terrain_maps::{Synth, RES};

fn plan_on(synth: Synth) {
    let dir = terrain_maps::temp_dir(&format!("plan-{}", synth.name));
    let file = dir.join(format!("{}.npy", synth.name));
    terrain_maps::write_npy(&synth.map, &file);
    let origin = synth.map.origin();
    let v = json!({
        "name": synth.name,
        "robot": "littledog",
        "friction": 0.8,
        "terrain": {"heightmap": file.to_string_lossy(), "resolution": RES, "origin": origin},
        "start": {"position": synth.start, "yaw": 0.0},
        "goal": {"position": synth.goal, "yaw": 0.0},
        "horizon": {"steps": 8, "plans": 1}
    });
    let scenario = Scenario::from_json_value(&v).unwrap_or_else(|e| panic!("{}: {e}", synth.name));
    let oa = solvers::OuterApproximation::new();
    let clarabel = solvers::Clarabel::new();
    let plan: Plan = Pipeline::new(&oa, &clarabel)
        .run(&scenario)
        .unwrap_or_else(|e| panic!("{}: {e}", synth.name));
    let violations = plan.validate(&scenario);
    assert!(violations.is_empty(), "{}: {violations:#?}", synth.name);
    // Through plan.json and back, as `strider check` reads it.
    let text = serde_json::to_string(&plan).unwrap();
    let back: Plan = serde_json::from_str(&text).unwrap();
    assert!(back.validate(&scenario).is_empty());
    let names: Vec<&str> = plan.regions.iter().map(|r| r.name.as_str()).collect();
    let want: Vec<&str> = scenario.regions().iter().map(|r| r.name()).collect();
    assert_eq!(names, want, "{}: plan.json regions", synth.name);
    assert!(names.iter().all(|n| n.starts_with("terrain-")));
    assert!(plan.footsteps.len() >= 8 + 4);
    for f in &plan.footsteps {
        let [x, y, z] = f.position;
        let hz = synth.map.height_at(x, y).unwrap_or_else(|| {
            panic!(
                "{}: foothold {} at ({x}, {y}) on an unknown cell",
                synth.name, f.index
            )
        });
        assert!(
            (z - hz).abs() <= 0.01,
            "{}: foothold {} z = {z}, map {hz}",
            synth.name,
            f.index
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn plan_on_stairs() {
    plan_on(terrain_maps::stairs());
}

#[test]
fn plan_on_stepping_stones() {
    plan_on(terrain_maps::stepping_stones());
}

#[test]
fn plan_on_a_15_degree_ramp() {
    plan_on(terrain_maps::slope15());
}

#[test]
fn plan_on_a_noisy_floor() {
    plan_on(terrain_maps::noisy_floor());
}

#[test]
fn plan_on_a_narrow_beam() {
    plan_on(terrain_maps::narrow_beam());
}
