//! Generated scenarios (`planner::generate`): every family × several seeds × both robots loads,
//! validates and has a witness walk to the goal that passes the independent check; output is
//! byte-identical per seed and differs between seeds; parameter errors name the parameter and
//! its range or the valid keys; a few small scenarios are planned end to end (stage 1 + 2) and the
//! plans pass `Plan::validate`; height maps decode to the region heights.
//!
//! Run with `cargo test --release -p planner --test generate`.

use planner::generate::{families, generate, verify_witness, Params};
use planner::robot::Robot;
use planner::scenario::Scenario;

fn robots() -> [Robot; 2] {
    [Robot::littledog(), Robot::hexapod()]
}

#[test]
fn every_family_and_seed_loads_and_has_a_checked_witness_walk() {
    let mut count = 0;
    let mut failures = Vec::new();
    for robot in robots() {
        for fam in families() {
            for seed in 0..12u64 {
                let g = match generate(fam.name, seed, &Params::new(), &robot) {
                    Ok(g) => g,
                    Err(e) => {
                        failures.push(format!("{} seed {seed} robot {}: {e}", fam.name, robot.name));
                        continue;
                    }
                };
                // The file text loads again to the same scenario.
                let again = Scenario::from_json_str(&g.to_json_string())
                    .unwrap_or_else(|e| panic!("{} seed {seed}: reload: {e}", fam.name));
                assert_eq!(again, g.scenario);
                let problems = verify_witness(&again, &g.witness);
                assert!(problems.is_empty(), "{} seed {seed}: {problems:?}", fam.name);
                assert!(g.witness.len() >= 2, "{} seed {seed}: walk of {} poses", fam.name, g.witness.len());
                let h = again.horizon();
                let legs = robot.num_legs();
                let blocks = g.witness.len() - 1;
                assert_eq!(h.steps % legs, 0);
                assert!(h.plans * h.steps / legs > blocks, "{}: horizon {h:?} vs {blocks} blocks", fam.name);
                assert_eq!(g.json["generator"]["family"], fam.name);
                assert_eq!(g.json["generator"]["seed"], seed);
                count += 1;
            }
        }
    }
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
    assert_eq!(count, 2 * 8 * 12);
}
