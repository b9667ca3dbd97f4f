//! Generated scenarios (`planner::generate`): every family × several seeds × both robots loads,
//! validates and has a witness walk to the goal that passes the independent check; output is
//! byte-identical per seed and differs between seeds; parameter errors name the parameter and
//! its range or the valid keys; a few small scenarios are planned end to end (stage 1 + 2) and the
//! plans pass `Plan::validate`; height maps decode to the region heights.
//!
//! Run with `cargo test --release -p planner --test integration generate::`.

use planner::generate::{families, generate, verify_witness, Params};
use planner::robot::Robot;
use planner::scenario::Scenario;
use planner::PlannerError;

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
                        failures.push(format!(
                            "{} seed {seed} robot {}: {e}",
                            fam.name, robot.name
                        ));
                        continue;
                    }
                };
                // The file text loads again to the same scenario.
                let again = Scenario::from_json_str(&g.to_json_string())
                    .unwrap_or_else(|e| panic!("{} seed {seed}: reload: {e}", fam.name));
                assert_eq!(again, g.scenario);
                let problems = verify_witness(&again, &g.witness);
                assert!(
                    problems.is_empty(),
                    "{} seed {seed}: {problems:?}",
                    fam.name
                );
                assert!(
                    g.witness.len() >= 2,
                    "{} seed {seed}: walk of {} poses",
                    fam.name,
                    g.witness.len()
                );
                let h = again.horizon();
                let legs = robot.num_legs();
                let blocks = g.witness.len() - 1;
                assert_eq!(h.steps % legs, 0);
                assert!(
                    h.plans * h.steps / legs > blocks,
                    "{}: horizon {h:?} vs {blocks} blocks",
                    fam.name
                );
                assert_eq!(g.json["generator"]["family"], fam.name);
                assert_eq!(g.json["generator"]["seed"], seed);
                count += 1;
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert_eq!(count, 2 * 8 * 12);
}

#[test]
fn same_seed_gives_identical_json_and_different_seeds_differ() {
    let robot = Robot::littledog();
    for fam in families() {
        let a = generate(fam.name, 7, &Params::new(), &robot).expect("seed 7");
        let b = generate(fam.name, 7, &Params::new(), &robot).expect("seed 7 again");
        assert_eq!(a.to_json_string(), b.to_json_string(), "{}", fam.name);
        let c = generate(fam.name, 8, &Params::new(), &robot).expect("seed 8");
        assert_ne!(
            a.json["regions"], c.json["regions"],
            "{}: seeds 7 and 8 give the same terrain",
            fam.name
        );
        assert_ne!(a.to_json_string(), c.to_json_string());
    }
}

#[test]
fn the_source_command_line_reproduces_the_file() {
    let robot = Robot::hexapod();
    let params = Params::new()
        .with_text("direction", "down")
        .with("count", 4.0)
        .with("rise", 0.02)
        .with("friction", 0.6);
    let g = generate("stairs", 11, &params, &robot).expect("stairs");
    let source = g.json["source"].as_str().expect("source").to_owned();
    assert_eq!(
        source,
        "strider generate stairs --seed 11 --robot hexapod --param direction=down --param count=4 --param rise=0.02 --param friction=0.6"
    );
    let pairs: Vec<String> = source
        .split(" --param ")
        .skip(1)
        .map(str::to_owned)
        .collect();
    let again = generate(
        "stairs",
        11,
        &Params::parse_pairs(&pairs).expect("pairs"),
        &robot,
    )
    .expect("again");
    assert_eq!(g.to_json_string(), again.to_json_string());
    assert_eq!(g.scenario.friction(), 0.6);
    // Down: every tread lower than the one before, by 0.02 ± 0.005.
    let z: Vec<f64> = g
        .scenario
        .regions()
        .iter()
        .map(|r| r.vertices()[0][2])
        .collect();
    assert_eq!(z.len(), 2 + 4, "start, 4 treads, goal");
    for k in 1..z.len() - 1 {
        let d = z[k - 1] - z[k];
        assert!(
            (0.015 - 1e-9..=0.025 + 1e-9).contains(&d),
            "tread {k}: drop {d}"
        );
    }
    assert_eq!(z[4], z[5], "the goal landing is at the last tread's height");
}

fn field_error(r: Result<planner::generate::GeneratedScenario, PlannerError>) -> (String, String) {
    match r {
        Err(PlannerError::InvalidField { field, message }) => (field, message),
        Err(e) => panic!("expected a field error, got {e}"),
        Ok(_) => panic!("expected an error"),
    }
}

#[test]
fn parameter_errors_name_the_parameter_and_its_range() {
    let ld = Robot::littledog();
    let gen = |fam: &str, p: Params| generate(fam, 0, &p, &ld);
    let (f, m) = field_error(gen("stairs", Params::new().with("height", 0.1)));
    assert_eq!(f, "params.height");
    assert!(m.contains("valid keys: direction, count, rise, rise_jitter, run, run_jitter, gap, friction, steps, plans"), "{m}");
    let (f, m) = field_error(gen("stairs", Params::new().with("rise", 0.07)));
    assert_eq!(f, "params.rise");
    assert!(
        m.contains("0.07 is out of range") && m.contains("[0, 0.05]"),
        "{m}"
    );
    let (f, m) = field_error(gen("stairs", Params::new().with("rise", 0.045)));
    assert_eq!(f, "params.rise");
    assert!(m.contains("littledog") && m.contains("0.048"), "{m}");
    let (f, m) = field_error(gen(
        "stairs",
        Params::new().with_text("direction", "sideways"),
    ));
    assert_eq!(f, "params.direction");
    assert!(m.contains("one of up, down"), "{m}");
    let (f, m) = field_error(gen("stairs", Params::new().with("count", 2.5)));
    assert_eq!(f, "params.count");
    assert!(m.contains("not an integer"), "{m}");
    let (f, m) = field_error(gen("stones", Params::new().with_text("size", "big")));
    assert_eq!(f, "params.size");
    assert!(m.contains("not a number"), "{m}");
    let (f, m) = field_error(gen("gap", Params::new().with("width", 0.08)));
    assert_eq!(f, "params.width");
    assert!(m.contains("blocks"), "{m}");
    let (f, m) = field_error(gen("stairs", Params::new().with("steps", 10.0)));
    assert_eq!(f, "params.steps");
    assert!(m.contains("not a multiple of the robot's 4 legs"), "{m}");
    let (f, m) = field_error(gen("lava", Params::new()));
    assert_eq!(f, "family");
    assert!(
        m.contains("stairs, stones, gap, beam, slope, turn, rubble, mixed"),
        "{m}"
    );
    // The same parameter is fine for LittleDog and beyond the hexapod's limits.
    let hex = Robot::hexapod();
    assert!(generate(
        "slope",
        0,
        &Params::new().with("pitch", 12.0).with("roll", 6.0),
        &ld
    )
    .is_ok());
    let (f, m) = field_error(generate(
        "slope",
        0,
        &Params::new().with("pitch", 12.0).with("roll", 6.0),
        &hex,
    ));
    assert_eq!(f, "params.pitch");
    assert!(m.contains("hexapod"), "{m}");
    for s in [["k"].as_slice(), ["=1"].as_slice(), ["k="].as_slice()] {
        assert!(Params::parse_pairs(s).is_err(), "{s:?}");
    }
}

#[test]
fn every_family_parameter_is_documented_and_unique() {
    let mut total = 0;
    for fam in families() {
        let all = fam.all_params();
        let mut names: Vec<&str> = all.iter().map(|p| p.name).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(
            names.len(),
            all.len(),
            "{}: duplicate parameter names",
            fam.name
        );
        for p in &all {
            assert!(!p.doc.is_empty(), "{}.{}", fam.name, p.name);
            // The default is accepted.
            let v = p.default_text();
            let params = Params::parse_pairs(&[format!("{}={v}", p.name)]).expect("pair");
            generate(fam.name, 0, &params, &Robot::littledog())
                .unwrap_or_else(|e| panic!("{}.{} = default {v}: {e}", fam.name, p.name));
            total += 1;
        }
    }
    assert_eq!(total, 7 + 7 + 5 + 7 + 5 + 8 + 5 + 2 + 8 * 3);
}

#[test]
fn missing_stones_and_curves_follow_their_parameters() {
    let ld = Robot::littledog();
    // Missing stones: none removed at 0; some removed at 0.6 (LittleDog can step over a hole at the
    // auto spacing), and the walk still reaches the goal.
    let full = generate("stones", 3, &Params::new().with("missing", 0.0), &ld).expect("full");
    let holes = generate("stones", 3, &Params::new().with("missing", 0.6), &ld).expect("holes");
    let n = |g: &planner::generate::GeneratedScenario| g.scenario.regions().len();
    assert!(n(&holes) < n(&full), "{} vs {}", n(&holes), n(&full));
    assert!(verify_witness(&holes.scenario, &holes.witness).is_empty());
    // Curve: the goal yaw is the turn angle (within its jitter), left turns end at y > 0.
    let p = Params::new()
        .with_text("mode", "curve")
        .with_text("side", "left")
        .with("angle", 60.0)
        .with("angle_jitter", 0.0);
    let g = generate("turn", 1, &p, &ld).expect("curve");
    assert!((g.scenario.goal().yaw - 60f64.to_radians()).abs() < 1e-6);
    assert!(g.scenario.goal().position[1] > 0.2);
    let yaw_steps: Vec<f64> = g.witness.windows(2).map(|w| w[1].yaw - w[0].yaw).collect();
    assert!(yaw_steps
        .iter()
        .all(|d| *d >= -1e-12 && *d <= ld.max_yaw_change));
}

/// Plans stage 1 + 2 on small generated scenarios (8 movable steps, 1–2 plans) and re-validates
/// the plans.
#[test]
fn small_generated_scenarios_plan_and_validate() {
    let oa = solvers::OuterApproximation::new();
    let clarabel = solvers::Clarabel::new();
    let pipeline = planner::Pipeline::new(&oa, &clarabel);
    let ld = Robot::littledog();
    let cases: [(&str, Params, usize); 4] = [
        ("stairs", Params::new().with("count", 2.0), 2),
        ("stones", Params::new().with("count", 3.0), 1),
        ("slope", Params::new().with("boards", 1.0), 1),
        ("turn", Params::new().with("angle", 40.0), 1),
    ];
    for (fam, params, plans) in cases {
        let g = generate(
            fam,
            2,
            &params.with("steps", 8.0).with("plans", plans as f64),
            &ld,
        )
        .unwrap_or_else(|e| panic!("{fam}: {e}"));
        let s = &g.scenario;
        assert_eq!(s.horizon().steps, 8);
        let t = std::time::Instant::now();
        let plan = pipeline.run(s).unwrap_or_else(|e| panic!("{fam}: {e}"));
        let v = plan.validate(s);
        eprintln!(
            "{fam}: {} regions, {} plan(s) of 8 steps: objectives {:?}, {:.2} s; {} violations",
            s.regions().len(),
            plans,
            plan.contact_solves
                .iter()
                .map(|c| c.objective)
                .collect::<Vec<_>>(),
            t.elapsed().as_secs_f64(),
            v.len()
        );
        assert!(v.is_empty(), "{fam}: {v:?}");
        assert_eq!(plan.contact_solves.len(), plans);
        assert!(
            plan.contact_solves.iter().all(|c| c.status == "optimal"),
            "{fam}"
        );
    }
}

#[test]
fn heightmap_png_holds_the_region_heights_and_nodata_elsewhere() {
    let dir = std::env::temp_dir().join(format!("strider-generate-hm-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let ld = Robot::littledog();
    for (fam, params) in [
        ("stairs", Params::new().with("gap", 0.03)),
        ("slope", Params::new().with("gap", 0.03)),
        ("rubble", Params::new()),
    ] {
        let g = generate(fam, 4, &params, &ld).expect(fam);
        let map = g.heightmap(0.005).expect("rasterise");
        let path = dir.join(format!("{fam}.png"));
        map.write_png(&path).expect("write png");
        let img = image::open(&path).expect("decode").into_luma16();
        assert_eq!((img.width(), img.height()), (map.width, map.height));
        let terrain = g.heightmap_json(&map, &format!("{fam}.png"));
        assert!(terrain.get("regions").is_none());
        let t = &terrain["terrain"];
        assert_eq!(t["heightmap"], format!("{fam}.png"));
        let [z0, z1] = [
            t["height_range"][0].as_f64().unwrap_or(f64::NAN),
            t["height_range"][1].as_f64().unwrap_or(f64::NAN),
        ];
        let (ox, oy) = (
            t["origin"][0].as_f64().unwrap_or(f64::NAN),
            t["origin"][1].as_f64().unwrap_or(f64::NAN),
        );
        let res = t["resolution"].as_f64().unwrap_or(f64::NAN);
        let h = img.height();
        // The height of the pixel holding (x, y), decoded from the file alone.
        let height_at = |x: f64, y: f64| -> Option<f64> {
            let c = ((x - ox) / res).floor() as u32;
            let row = h - 1 - ((y - oy) / res).floor() as u32;
            let v = img.get_pixel(c, row).0[0];
            (v != 0).then(|| z0 + f64::from(v) / 65535.0 * (z1 - z0))
        };
        let quantum = (z1 - z0) / 65535.0;
        let mut checked = 0;
        for r in g.scenario.regions() {
            // The centroid, and the centre of the pixel holding it (where the height was sampled).
            let n = r.vertices().len() as f64;
            let cx = r.vertices().iter().map(|v| v[0]).sum::<f64>() / n;
            let cy = r.vertices().iter().map(|v| v[1]).sum::<f64>() / n;
            let px = ox + (((cx - ox) / res).floor() + 0.5) * res;
            let py = oy + (((cy - oy) / res).floor() + 0.5) * res;
            if !r.contains_xy(px, py) {
                continue;
            }
            let z = height_at(cx, cy)
                .unwrap_or_else(|| panic!("{fam}: no ground under region {}", r.name()));
            let want = g
                .scenario
                .regions()
                .iter()
                .filter(|q| q.contains_xy(px, py))
                .map(|q| q.height_at(px, py))
                .fold(f64::NEG_INFINITY, f64::max);
            assert!(
                (z - want).abs() <= quantum,
                "{fam} region {}: {z} vs {want}",
                r.name()
            );
            checked += 1;
        }
        assert!(
            checked >= g.scenario.regions().len() / 2,
            "{fam}: {checked} regions checked"
        );
        // Nodata: the corners of the image, and a point in the middle of a gap between two
        // regions along the path (stairs, slope: 3 cm gaps).
        assert_eq!(img.get_pixel(0, 0).0[0], 0);
        assert_eq!(img.get_pixel(img.width() - 1, h - 1).0[0], 0);
        if fam != "rubble" {
            let a = g.scenario.regions()[0]
                .vertices()
                .iter()
                .map(|v| v[0])
                .fold(f64::NEG_INFINITY, f64::max);
            assert_eq!(height_at(a + 0.015, 0.0), None, "{fam}: ground in the gap");
            assert!(height_at(a - 0.01, 0.0).is_some());
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// Every parameter at the ends of its range (one at a time, both robots): either a scenario whose
/// witness walk passes the check, or an error that names a parameter or the generator — never a
/// panic.
#[test]
fn parameter_extremes_give_a_checked_scenario_or_a_named_error() {
    use planner::generate::ParamKind;
    let (mut ok, mut refused) = (0, 0);
    for robot in robots() {
        for fam in families() {
            for p in fam.all_params() {
                let values: Vec<Params> = match p.kind {
                    ParamKind::Number { min, max, .. } => vec![
                        Params::new().with(p.name, min),
                        Params::new().with(p.name, max),
                    ],
                    ParamKind::Integer { min, max, .. } => vec![
                        Params::new().with(p.name, min as f64),
                        Params::new().with(p.name, max as f64),
                    ],
                    ParamKind::Choice(c) => c
                        .iter()
                        .map(|w| Params::new().with_text(p.name, w))
                        .collect(),
                };
                for params in values {
                    match generate(fam.name, 5, &params, &robot) {
                        Ok(g) => {
                            assert!(
                                verify_witness(&g.scenario, &g.witness).is_empty(),
                                "{}.{}",
                                fam.name,
                                p.name
                            );
                            ok += 1;
                        }
                        Err(PlannerError::InvalidField { field, .. }) => {
                            assert!(
                                field.starts_with("params."),
                                "{}.{}: {field}",
                                fam.name,
                                p.name
                            );
                            refused += 1;
                        }
                        Err(e @ PlannerError::Generate { .. }) => {
                            eprintln!("{}.{} ({}): {e}", fam.name, p.name, robot.name);
                            refused += 1;
                        }
                        Err(e) => panic!("{}.{}: {e}", fam.name, p.name),
                    }
                }
            }
        }
    }
    eprintln!("parameter extremes: {ok} generated, {refused} refused with a named error");
    assert!(ok > refused);
}
