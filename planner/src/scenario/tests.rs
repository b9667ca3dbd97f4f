//! Tests of the scenario loader: the public scenario files, derived region data, and one error
//! test per validation rule.

use super::*;
use nalgebra::Vector3;
use serde_json::json;

fn scenario_path(file: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../scenarios")
        .join(file)
}

fn load(file: &str) -> Scenario {
    match Scenario::from_file(scenario_path(file)) {
        Ok(s) => s,
        Err(e) => panic!("{file}: {e}"),
    }
}

fn raw(file: &str) -> Value {
    let text = std::fs::read_to_string(scenario_path(file)).unwrap();
    serde_json::from_str(&text).unwrap()
}

/// The error of loading `v`, asserting it names `field` and its message contains `needle`.
fn expect_err(v: &Value, field: &str, needle: &str) -> PlannerError {
    let e = match Scenario::from_json_value(v) {
        Ok(_) => panic!("expected an error at {field}, but the scenario loaded"),
        Err(e) => e,
    };
    match &e {
        PlannerError::InvalidField { field: f, message } => {
            assert_eq!(f, field, "wrong field in {e}");
            assert!(message.contains(needle), "{e:?} lacks {needle:?}");
        }
        other => panic!("expected InvalidField at {field}, got {other:?}"),
    }
    let shown = e.to_string();
    assert!(shown.starts_with(&format!("{field}: ")), "{shown}");
    e
}

fn square(x0: f64, y0: f64, side: f64, z: f64) -> Value {
    json!([
        [x0, y0, z],
        [x0 + side, y0, z],
        [x0 + side, y0 + side, z],
        [x0, y0 + side, z]
    ])
}

/// flat.json with a second region appended (index 1).
fn with_region(vertices: Value) -> Value {
    let mut v = raw("flat.json");
    v["regions"]
        .as_array_mut()
        .unwrap()
        .push(json!({"name": "extra", "vertices": vertices}));
    v
}

fn remove(v: &mut Value, pointer: &str, key: &str) {
    v.pointer_mut(pointer)
        .and_then(Value::as_object_mut)
        .unwrap()
        .remove(key)
        .unwrap();
}

#[test]
fn public_scenarios_load() {
    // (file, regions, μ, steps, plans)
    let cases = [
        ("flat.json", 1, 1.0, 16, 1),
        ("steps.json", 5, 0.5, 12, 4),
        ("blocks.json", 13, 1.0, 12, 4),
        ("tilted.json", 4, 1.0, 12, 2),
    ];
    for (file, n_regions, mu, steps, plans) in cases {
        let s = load(file);
        assert_eq!(s.regions().len(), n_regions, "{file}");
        assert_eq!(s.friction(), mu, "{file}");
        assert_eq!(s.horizon(), Horizon { steps, plans }, "{file}");
        assert_eq!(s.friction_edges(), 4, "{file}");
        assert_eq!(s.robot(), &Robot::littledog(), "{file}");
        assert_eq!(s.contact(), &ContactSettings::default(), "{file}");
        assert_eq!(s.motion(), &MotionSettings::default(), "{file}");
        assert_eq!(s.start_stance().len(), 4);
        assert_eq!(s.goal_stance().len(), 4);
        assert!(s.description().is_some() && s.source().is_some());
        for r in 0..n_regions {
            assert_eq!(s.region_friction(r), mu);
        }
    }
    assert_eq!(load("flat.json").name(), "flat");
}

#[test]
fn halfspaces_contain_the_vertices() {
    for file in ["flat.json", "steps.json", "blocks.json", "tilted.json"] {
        let s = load(file);
        for r in s.regions() {
            let n = r.vertices().len();
            assert_eq!(r.halfspaces().len(), n);
            assert_eq!(r.a_xy().len(), n);
            assert_eq!(r.b().len(), n);
            for (i, h) in r.halfspaces().iter().enumerate() {
                assert!((h.a[0].hypot(h.a[1]) - 1.0).abs() < 1e-12, "row norm");
                for (k, v) in r.vertices().iter().enumerate() {
                    let viol = h.violation(v[0], v[1]);
                    assert!(
                        viol <= 1e-12,
                        "{file}/{}: vertex {k} outside edge {i}",
                        r.name()
                    );
                    if k == i || k == (i + 1) % n {
                        assert!(
                            viol.abs() <= 1e-12,
                            "edge {i} does not pass through vertex {k}"
                        );
                    }
                }
            }
            for v in r.vertices() {
                assert!(r.contains_xy(v[0], v[1]));
                assert!((r.height_at(v[0], v[1]) - v[2]).abs() < 1e-9);
                assert!(r.plane_distance(*v).abs() < 1e-9);
            }
            let o = r.origin();
            assert!(r.contains_xy(o[0], o[1]));
            assert!(r.halfspaces().iter().all(|h| h.violation(o[0], o[1]) < 0.0));
            assert!(r.normal()[2] > 0.0);
            assert!(r.area() > 0.0);
        }
    }
    let flat = load("flat.json");
    let g = &flat.regions()[0];
    assert_eq!(g.normal(), [0.0, 0.0, 1.0]);
    assert!((g.area() - 20.0).abs() < 1e-9);
    assert!(g.contains_xy(8.0, 1.0) && !g.contains_xy(8.001, 0.0) && !g.contains_xy(0.0, -1.001));
    assert_eq!(flat.region_under(0.0, 0.0), Some(0));
    assert_eq!(flat.region_under(9.0, 0.0), None);
}

#[test]
fn tilted_normals() {
    let s = load("tilted.json");
    let (sin3, cos3) = 3f64.to_radians().sin_cos();
    let expect = [
        ("board_a", [0.0, -sin3, cos3]),
        ("ground_mid", [0.0, 0.0, 1.0]),
        ("board_b", [0.0, sin3, cos3]),
        ("ground_end", [0.0, 0.0, 1.0]),
    ];
    for (name, n) in expect {
        let r = &s.regions()[s.region_index(name).unwrap()];
        for (got, want) in r.normal().iter().zip(n) {
            assert!((got - want).abs() < 1e-6, "{name}: {:?}", r.normal());
        }
        let nn = r.normal_vector().norm();
        assert!((nn - 1.0).abs() < 1e-12);
    }
    // The boards' planes pass through z = 0.03 on y = 0.
    let a = &s.regions()[0];
    assert!((a.height_at(0.0, 0.0) - 0.03).abs() < 1e-9);
    assert!((a.plane_offset() - a.normal_vector().dot(&Vector3::from(a.origin()))).abs() < 1e-15);
    // Start feet stand on board_a at 0.03 ± 0.0734 tan 3°.
    let stance = s.start_stance();
    for (leg, f) in stance.iter().enumerate() {
        assert_eq!(s.start_regions()[leg], 0);
        let z = 0.03 + f[1] * (sin3 / cos3);
        assert!((f[2] - z).abs() < 1e-6, "leg {leg}: {f:?}");
    }
    // The goal (1.0, 0.1) lies on ground_end, which overlaps board_b's edge only at x = 0.8..0.82.
    for (f, r) in s.goal_stance().iter().zip(s.goal_regions()) {
        assert_eq!(*r, s.region_index("ground_end"));
        assert_eq!(f[2], 0.0);
    }
}

#[test]
fn flat_start_and_goal_stance() {
    let s = load("flat.json");
    let expect = [
        [0.0667, 0.0735],
        [0.0667, -0.0735],
        [-0.0667, 0.0735],
        [-0.0667, -0.0735],
    ];
    for (f, e) in s.start_stance().iter().zip(expect) {
        assert!(
            (f[0] - e[0]).abs() < 2e-4 && (f[1] - e[1]).abs() < 2e-4,
            "{f:?}"
        );
        assert_eq!(f[2], 0.0);
    }
    assert_eq!(s.start_regions(), &[0, 0, 0, 0]);
    for (f, s0) in s.goal_stance().iter().zip(s.start_stance()) {
        assert!((f[0] - s0[0] - 3.0).abs() < 1e-12 && (f[1] - s0[1]).abs() < 1e-12);
        assert_eq!(f[2], 0.0);
    }
    assert!(s.start().feet.is_none());
    assert_eq!(s.start().pose.position, [0.0, 0.0]);
    assert_eq!(s.goal().position, [3.0, 0.0]);
}

#[test]
fn blocks_start_on_the_box() {
    let s = load("blocks.json");
    let start_box = s.region_index("box_start").unwrap();
    for (f, r) in s.start_stance().iter().zip(s.start_regions()) {
        assert_eq!(f[2], 0.5);
        assert_eq!(*r, start_box);
        assert!((f[0] - 0.85).abs() < 0.07);
    }
    assert!((s.goal().yaw - std::f64::consts::PI / 8.0).abs() < 1e-15);
    let goal_box = s.region_index("box_goal");
    for (f, r) in s.goal_stance().iter().zip(s.goal_regions()) {
        assert_eq!(f[2], 0.5);
        assert_eq!(*r, goal_box);
    }
}

#[test]
fn steps_goal_on_last_platform() {
    let s = load("steps.json");
    for (f, r) in s.goal_stance().iter().zip(s.goal_regions()) {
        assert_eq!(*r, s.region_index("R5"));
        assert_eq!(f[2], 0.0);
    }
    assert_eq!(s.region_under(0.5, 0.0), s.region_index("R3"));
    assert_eq!(s.region_under(0.43, 0.0), None, "gap");
    let r3 = &s.regions()[2];
    assert!((r3.height_at(0.5, 0.1) - 0.06).abs() < 1e-12);
}

#[test]
fn goal_off_terrain_keeps_start_height() {
    let mut v = raw("blocks.json");
    v["goal"]["position"] = json!([5.0, 0.0]);
    let s = Scenario::from_json_value(&v).unwrap();
    assert!(s.goal_regions().iter().all(Option::is_none));
    assert!(s.goal_stance().iter().all(|f| f[2] == 0.5));
}

#[test]
fn serialisation_round_trips() {
    for file in ["flat.json", "steps.json", "blocks.json", "tilted.json"] {
        let s = load(file);
        let text = serde_json::to_string(&s).unwrap();
        let back = Scenario::from_json_str(&text).unwrap();
        assert_eq!(back, s, "{file}");
        let via_serde: Scenario = serde_json::from_str(&text).unwrap();
        assert_eq!(via_serde, s);
    }
}

#[test]
fn explicit_start_feet_and_overrides() {
    let mut v = raw("flat.json");
    v["start"]["feet"] = json!({
        "FL": [0.07, 0.07, 0.0], "FR": [0.07, -0.07, 0.0],
        "BL": [-0.07, 0.07, 0.0], "BR": [-0.07, -0.07, 0.0]
    });
    v["friction_edges"] = json!(6);
    v["regions"][0]["friction"] = json!(0.4);
    v["contact"] = json!({"time_weight": 3.0, "goal_weights": [1, 2, 3, 4]});
    v["motion"] = json!({"dt": 0.05, "com_ellipsoid": [0.02, 0.02, 0.01]});
    let s = Scenario::from_json_value(&v).unwrap();
    assert_eq!(s.start_stance()[3], [-0.07, -0.07, 0.0]);
    assert_eq!(s.friction_edges(), 6);
    assert_eq!(s.region_friction(0), 0.4);
    assert_eq!(s.friction(), 1.0);
    assert_eq!(s.contact().time_weight, 3.0);
    assert_eq!(s.contact().goal_weights, [1.0, 2.0, 3.0, 4.0]);
    assert_eq!(s.contact().terrain_weight, 100.0);
    assert_eq!(s.motion().dt, 0.05);
    assert_eq!(s.motion().com_ellipsoid, [0.02, 0.02, 0.01]);
    assert_eq!(s.motion().phase_hold, 1.0);
    let back = Scenario::from_json_value(&s.to_json_value()).unwrap();
    assert_eq!(back, s);

    let mut s = s;
    assert!(s.set_horizon(Horizon { steps: 6, plans: 1 }).is_err());
    s.set_horizon(Horizon { steps: 8, plans: 2 }).unwrap();
    let m = MotionSettings {
        dt: -1.0,
        ..Default::default()
    };
    let e = s.set_motion(m).unwrap_err();
    assert!(e.to_string().starts_with("motion.dt: "), "{e}");
    let c = ContactSettings {
        octagon_radius: 0.9,
        ..Default::default()
    };
    let e = s.set_contact(c).unwrap_err();
    assert!(e.to_string().starts_with("contact.octagon_radius: "), "{e}");
}

#[test]
fn defaults_match_formulation() {
    let c = ContactSettings::default();
    assert_eq!(c.goal_weights, [1000.0, 1000.0, 10.0, 10.0]);
    assert_eq!((c.time_weight, c.terrain_weight), (2.0, 100.0));
    assert_eq!((c.height_scale, c.height_threshold), (10.0, 0.005));
    assert!((c.octagon_radius - 1.1107).abs() < 1e-4);
    let m = MotionSettings::default();
    assert_eq!(
        (m.dt, m.first_hold, m.phase_hold, m.min_swing),
        (0.1, 1.5, 1.0, 0.75)
    );
    assert_eq!((m.swing_speed, m.swing_clearance), (0.25, 0.01));
    assert_eq!(m.phase_hold / 2.0 + m.final_recovery, 2.0);
    assert_eq!(m.com_ellipsoid, [0.01, 0.01, 0.005]);
    assert!((m.disturbance_weights[3] - 7.513).abs() < 1e-3);
    assert_eq!(m.momentum_norm_weights, [10.0, 10.0, 10.0]);
    assert_eq!(
        (m.momentum_weight, m.margin_weight, m.acceleration_weight),
        (1.0, 0.01, 1e-4)
    );
    c.validate("contact").unwrap();
    m.validate("motion").unwrap();
}

#[test]
fn hexapod_inline_robot() {
    let mut v = raw("flat.json");
    v["robot"] = Robot::hexapod().to_json_value();
    v["horizon"]["steps"] = json!(12);
    let s = Scenario::from_json_value(&v).unwrap();
    assert_eq!(s.robot().num_legs(), 6);
    assert_eq!(s.start_stance().len(), 6);
    v["horizon"]["steps"] = json!(16);
    expect_err(&v, "horizon.steps", "not a multiple of the robot's 6 legs");
    let mut v = raw("flat.json");
    v["robot"] = Robot::littledog().to_json_value();
    v["robot"]["legs"][2]["name"] = json!("FL");
    expect_err(&v, "robot.legs[2].name", "duplicate leg name");
    v["robot"] = json!("bigdog");
    expect_err(
        &v,
        "robot",
        "neither a built-in robot (littledog, hexapod) nor a robot file",
    );
    v["robot"] = json!(3);
    expect_err(
        &v,
        "robot",
        "expected a built-in robot name (littledog, hexapod)",
    );
}

/// `"robot"` as a built-in name, a file relative to the scenario and an inline object all give
/// the same robot; `from_file_with` overrides it (name or file); bad files are named.
/// Overrides with only the robot.
fn robot(robot: Option<&str>) -> Overrides<'_> {
    Overrides {
        robot,
        ..Overrides::default()
    }
}

#[test]
fn robot_as_name_file_or_object() {
    let robots = Path::new(env!("CARGO_MANIFEST_DIR")).join("robots");
    let dir = std::env::temp_dir().join(format!("strider-robot-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("sub")).unwrap();
    std::fs::copy(robots.join("hexapod.json"), dir.join("sub/hex.json")).unwrap();
    let mut v = raw("flat.json");
    v["horizon"]["steps"] = json!(12);
    let write = |v: &Value| {
        let f = dir.join("scenario.json");
        std::fs::write(&f, serde_json::to_string_pretty(v).unwrap()).unwrap();
        f
    };
    v["robot"] = json!("hexapod");
    let by_name = Scenario::from_file(write(&v)).unwrap();
    assert_eq!(by_name.robot(), &Robot::hexapod());
    assert_eq!(by_name.to_json_value()["robot"], json!("hexapod"));
    v["robot"] = json!("sub/hex.json");
    let by_file = Scenario::from_file(write(&v)).unwrap();
    assert_eq!(by_file.robot(), &Robot::hexapod());
    assert_eq!(by_file.start_stance().len(), 6);
    // Written back inline, so the file stands alone.
    assert!(by_file.to_json_value()["robot"].is_object());
    v["robot"] = Robot::hexapod().to_json_value();
    assert_eq!(
        Scenario::from_file(write(&v)).unwrap().robot(),
        &Robot::hexapod()
    );
    // Override: by name, and by a file relative to the current directory (absolute here).
    let f = write(&v);
    v["horizon"]["steps"] = json!(8);
    let f8 = dir.join("scenario8.json");
    std::fs::write(&f8, serde_json::to_string(&v).unwrap()).unwrap();
    let ld = Scenario::from_file_with(&f8, &robot(Some("littledog"))).unwrap();
    assert_eq!(ld.robot(), &Robot::littledog());
    let ld_file = robots.join("littledog.json");
    let ld2 = Scenario::from_file_with(&f8, &robot(ld_file.to_str())).unwrap();
    assert_eq!(ld2.robot(), &Robot::littledog());
    // 12 steps are a multiple of both robots' legs: the override loads.
    assert!(Scenario::from_file_with(&f, &robot(Some("littledog"))).is_ok());
    // A missing file, a file that is not a robot, a robot file with a bad field.
    let e = Scenario::from_file_with(&f, &robot(Some("no/such/robot.json"))).unwrap_err();
    assert!(e.to_string().contains("robot: "), "{e}");
    assert!(e.to_string().contains("not found"), "{e}");
    std::fs::write(dir.join("list.json"), "[1, 2]").unwrap();
    v["robot"] = json!("list.json");
    let e = Scenario::from_file(write(&v)).unwrap_err();
    assert!(e.to_string().contains("expected a robot object"), "{e}");
    let mut bad = Robot::hexapod().to_json_value();
    bad["mass"] = json!(-1.0);
    std::fs::write(dir.join("bad.json"), bad.to_string()).unwrap();
    v["robot"] = json!("bad.json");
    let e = Scenario::from_file(write(&v)).unwrap_err();
    assert!(e.to_string().contains("mass"), "{e}");
    assert!(e.to_string().contains("bad.json"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

// --- one error test per validation rule ---------------------------------------------------------

#[test]
fn error_non_convex() {
    let v = with_region(json!([
        [0, 0, 0],
        [2, 0, 0],
        [1, 0.5, 0],
        [2, 2, 0],
        [0, 2, 0]
    ]));
    expect_err(&v, "regions[1].vertices", "polygon is not convex");
    // A pentagram: every turn is a left turn, but the boundary winds twice.
    let star: Vec<Value> = (0..5)
        .map(|k| {
            let a = std::f64::consts::TAU * (2 * k) as f64 / 5.0;
            json!([a.cos(), a.sin(), 0.0])
        })
        .collect();
    let v = with_region(Value::Array(star));
    expect_err(&v, "regions[1].vertices", "polygon is not convex");
}

#[test]
fn error_clockwise() {
    let v = with_region(json!([[0, 0, 0], [0, 1, 0], [1, 1, 0], [1, 0, 0]]));
    expect_err(&v, "regions[1].vertices", "clockwise");
}

#[test]
fn error_vertical() {
    let v = with_region(json!([[0, 0, 0], [1, 0, 0], [1, 0, 1], [0, 0, 1]]));
    // Seen from above, the vertices coincide pairwise.
    expect_err(&v, "regions[1].vertices[2]", "coincide");
    let v = with_region(json!([[0, 0, 0], [1, 0, 0], [0.5, 0, 1]]));
    expect_err(&v, "regions[1].vertices", "polygon is vertical");
}

#[test]
fn error_non_planar() {
    let v = with_region(json!([[0, 0, 0], [1, 0, 0], [1, 1, 0.01], [0, 1, 0]]));
    expect_err(&v, "regions[1].vertices", "not planar");
    // Within 1e-6 m is accepted.
    let v = with_region(json!([[0, 0, 0], [1, 0, 0], [1, 1, 5e-7], [0, 1, 0]]));
    Scenario::from_json_value(&v).unwrap();
}

#[test]
fn error_degenerate() {
    let v = with_region(json!([[0, 0, 0], [1, 0, 0], [2, 0, 0]]));
    expect_err(&v, "regions[1].vertices", "degenerate");
    let v = with_region(json!([[0, 0, 0], [1, 0, 0], [1, 0, 0], [0, 1, 0]]));
    expect_err(&v, "regions[1].vertices[2]", "vertices 1 and 2 coincide");
    let v = with_region(json!([[0, 0, 0], [1, 0, 0]]));
    expect_err(&v, "regions[1].vertices", "at least 3 vertices");
    let v = with_region(json!([[0, 0, 0], [1, 0, 0], [1, 1]]));
    expect_err(&v, "regions[1].vertices[2]", "expected 3 numbers");
    let v = with_region(json!([
        [0, 0, 0],
        [1, 0, 0],
        [1, 0.5, 0],
        [1, 1, 0],
        [1, 0.5, 0]
    ]));
    expect_err(&v, "regions[1].vertices[4]", "coincide");
}

#[test]
fn error_fold_back() {
    // A spike: the boundary turns back on itself along a line.
    let v = with_region(json!([
        [0, 0, 0],
        [2, 0, 0],
        [2, 1, 0],
        [1, 1, 0],
        [1.5, 1, 0],
        [0, 1, 0]
    ]));
    expect_err(&v, "regions[1].vertices", "polygon is not convex");
}

#[test]
fn error_duplicate_region_names() {
    let mut v = with_region(square(0.0, 0.0, 1.0, 0.0));
    v["regions"][1]["name"] = json!("ground");
    expect_err(&v, "regions[1].name", "duplicate region name \"ground\"");
    v["regions"][1]["name"] = json!("");
    expect_err(&v, "regions[1].name", "must not be empty");
}

#[test]
fn error_nan_and_infinite_numbers() {
    let mut v = raw("flat.json");
    v["friction"] = json!("NaN");
    expect_err(&v, "friction", "expected a finite number");
    let mut v = raw("flat.json");
    v["regions"][0]["vertices"][2][1] = json!("inf");
    expect_err(&v, "regions[0].vertices[2][1]", "expected a finite number");
    let mut v = raw("flat.json");
    v["start"]["yaw"] = Value::Null;
    expect_err(&v, "start.yaw", "expected a finite number, found null");
    // serde_json rejects literals that overflow f64: a Json error with line and column.
    let text = std::fs::read_to_string(scenario_path("flat.json"))
        .unwrap()
        .replace("\"friction\": 1.0", "\"friction\": 1e999");
    match Scenario::from_json_str(&text) {
        Err(PlannerError::Json(m)) => {
            assert!(
                m.contains("number out of range") && m.contains("line 6"),
                "{m}"
            )
        }
        other => panic!("{other:?}"),
    }
    for lit in ["NaN", "Infinity", "-inf"] {
        let text = std::fs::read_to_string(scenario_path("flat.json"))
            .unwrap()
            .replace("\"friction\": 1.0", &format!("\"friction\": {lit}"));
        assert!(matches!(
            Scenario::from_json_str(&text),
            Err(PlannerError::Json(_))
        ));
    }
    // Finite but absurd coordinates are rejected before any geometry overflows.
    let v = with_region(json!([[0, 0, 0], [1e300, 0, 0], [0, 1e300, 0]]));
    expect_err(&v, "regions[1].vertices[1][0]", "out of range");
}

#[test]
fn error_friction_not_positive() {
    let mut v = raw("flat.json");
    v["friction"] = json!(0.0);
    expect_err(&v, "friction", "must be > 0");
    v["friction"] = json!(-0.5);
    expect_err(&v, "friction", "must be > 0");
    let mut v = raw("flat.json");
    v["regions"][0]["friction"] = json!(0);
    expect_err(&v, "regions[0].friction", "must be > 0");
    let mut v = raw("flat.json");
    v["friction_edges"] = json!(2);
    expect_err(&v, "friction_edges", "must be >= 3");
    v["friction_edges"] = json!(4.5);
    expect_err(&v, "friction_edges", "expected a non-negative integer");
}

#[test]
fn error_steps_not_multiple_of_legs() {
    let mut v = raw("flat.json");
    v["horizon"]["steps"] = json!(10);
    expect_err(&v, "horizon.steps", "not a multiple of the robot's 4 legs");
    v["horizon"]["steps"] = json!(0);
    expect_err(&v, "horizon.steps", "must be >= 1");
    v["horizon"]["steps"] = json!(-4);
    expect_err(&v, "horizon.steps", "non-negative integer");
    v["horizon"]["steps"] = json!(8);
    v["horizon"]["plans"] = json!(0);
    expect_err(&v, "horizon.plans", "must be >= 1");
}

#[test]
fn error_start_foot_outside_every_region() {
    let mut v = raw("flat.json");
    v["start"]["position"] = json!([-1.95, 0.0]);
    let e = expect_err(&v, "start.position", "not inside any region");
    assert!(e.to_string().contains("leg BL"), "{e}");
    let mut v = raw("steps.json");
    v["start"]["position"] = json!([0.145, 0.0]);
    let e = expect_err(&v, "start.position", "not inside any region");
    assert!(e.to_string().contains("leg FL"), "{e}");
    let mut v = raw("flat.json");
    v["start"]["feet"] = json!({
        "FL": [0.07, 0.07, 0.0], "FR": [0.07, -0.07, 0.0],
        "BL": [-0.07, 0.07, 0.0], "BR": [-0.07, -1.07, 0.0]
    });
    let e = expect_err(&v, "start.feet.BR", "not inside any region");
    assert!(e.to_string().contains("leg BR"), "{e}");
    v["start"]["feet"]["BR"] = json!([-0.07, -0.07, 0.05]);
    expect_err(&v, "start.feet.BR", "off the plane of region \"ground\"");
}

#[test]
fn error_unknown_leg_name() {
    let mut v = raw("flat.json");
    v["start"]["feet"] = json!({
        "FL": [0.07, 0.07, 0.0], "FR": [0.07, -0.07, 0.0],
        "BL": [-0.07, 0.07, 0.0], "RR": [-0.07, -0.07, 0.0]
    });
    expect_err(&v, "start.feet.RR", "unknown leg name \"RR\"");
    remove(&mut v, "/start/feet", "RR");
    expect_err(&v, "start.feet.BR", "missing field");
    v["start"]["feet"] = json!([[0, 0, 0]]);
    expect_err(&v, "start.feet", "expected an object");
}

#[test]
fn error_missing_field() {
    for (pointer, key, field) in [
        ("", "goal", "goal"),
        ("", "name", "name"),
        ("", "friction", "friction"),
        ("", "regions", "regions"),
        ("", "robot", "robot"),
        ("", "horizon", "horizon"),
        ("/start", "yaw", "start.yaw"),
        ("/goal", "position", "goal.position"),
        ("/horizon", "steps", "horizon.steps"),
        ("/regions/0", "vertices", "regions[0].vertices"),
        ("/regions/0", "name", "regions[0].name"),
    ] {
        let mut v = raw("flat.json");
        remove(&mut v, pointer, key);
        expect_err(&v, field, "missing field");
    }
    // Optional fields may be omitted.
    let mut v = raw("flat.json");
    remove(&mut v, "", "description");
    remove(&mut v, "", "source");
    remove(&mut v, "/horizon", "plans");
    let s = Scenario::from_json_value(&v).unwrap();
    assert_eq!(s.horizon().plans, 1);
    assert!(s.description().is_none());
    let mut v = raw("flat.json");
    v["regions"] = json!([]);
    expect_err(&v, "regions", "at least one region");
}

#[test]
fn error_unknown_field() {
    let mut v = raw("flat.json");
    v["frction"] = json!(1.0);
    expect_err(&v, "frction", "unknown field");
    let mut v = raw("flat.json");
    v["start"]["z"] = json!(0.0);
    expect_err(&v, "start.z", "unknown field");
    let mut v = raw("flat.json");
    v["regions"][0]["normal"] = json!([0, 0, 1]);
    expect_err(&v, "regions[0].normal", "unknown field");
    let mut v = raw("flat.json");
    v["motion"] = json!({"dt": 0.1, "dtt": 0.2});
    expect_err(&v, "motion.dtt", "unknown field `dtt`");
    let mut v = raw("flat.json");
    v["contact"] = json!({"q_t": 2.0});
    expect_err(&v, "contact.q_t", "unknown field `q_t`");
}

#[test]
fn error_wrong_types_and_settings() {
    let mut v = raw("flat.json");
    v["motion"] = json!({"dt": "fast"});
    expect_err(&v, "motion.dt", "invalid type");
    v["motion"] = json!({"com_ellipsoid": [0.01, 0.01]});
    expect_err(&v, "motion.com_ellipsoid", "invalid length");
    v["motion"] = json!({"dt": 0.0});
    expect_err(&v, "motion.dt", "must be > 0");
    v["motion"] = json!({"disturbance_weights": [1, 1, 1, 1, 1, -1]});
    expect_err(&v, "motion.disturbance_weights[5]", "must be > 0");
    v["motion"] = json!([]);
    expect_err(&v, "motion", "expected an object");
    let mut v = raw("flat.json");
    v["contact"] = json!({"terrain_weight": -1});
    expect_err(&v, "contact.terrain_weight", "must be >= 0");
    v["contact"] = json!({"octagon_sides": 2});
    expect_err(&v, "contact.octagon_sides", "must be >= 3");
    let mut v = raw("flat.json");
    v["name"] = json!(7);
    expect_err(&v, "name", "expected a string");
    let mut v = raw("flat.json");
    v["start"]["position"] = json!([0.0]);
    expect_err(&v, "start.position", "expected 2 numbers");
    let mut v = raw("flat.json");
    v["regions"] = json!({});
    expect_err(&v, "regions", "expected an array");
    expect_err(&json!([1, 2]), "(root)", "expected an object");
}

#[test]
fn error_syntax_and_duplicate_keys() {
    match Scenario::from_json_str("{\"name\": \"x\", \"name\": \"y\"}") {
        Err(PlannerError::Json(m)) => assert!(m.contains("duplicate key `name`"), "{m}"),
        other => panic!("{other:?}"),
    }
    match Scenario::from_json_str("{} trailing") {
        Err(PlannerError::Json(m)) => assert!(m.contains("line 1"), "{m}"),
        other => panic!("{other:?}"),
    }
    match Scenario::from_file(scenario_path("does_not_exist.json")) {
        Err(PlannerError::Io { path, .. }) => assert!(path.ends_with("does_not_exist.json")),
        other => panic!("{other:?}"),
    }
}

// --- robustness ---------------------------------------------------------------------------------

#[test]
fn truncated_scenarios_are_errors_not_panics() {
    for file in ["flat.json", "steps.json", "blocks.json", "tilted.json"] {
        let text = std::fs::read_to_string(scenario_path(file)).unwrap();
        let trimmed = text.trim_end();
        for (i, _) in trimmed.char_indices() {
            assert!(
                Scenario::from_json_str(&trimmed[..i]).is_err(),
                "{file}: prefix of {i} bytes accepted"
            );
        }
        assert!(Scenario::from_json_str(trimmed).is_ok());
    }
}

#[test]
fn mutated_scenarios_never_panic() {
    // Deterministic byte mutations (a small LCG): the loader must return, Ok or Err.
    let text = std::fs::read_to_string(scenario_path("tilted.json")).unwrap();
    let bytes = text.as_bytes();
    let alphabet = b"{}[],:\"0123456789.-eE \ntfnaxyz";
    let mut state: u64 = 0x2545_f491_4f6c_dd1d;
    let mut next = || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 33) as usize
    };
    let mut ok = 0;
    for _ in 0..3000 {
        let mut b = bytes.to_vec();
        for _ in 0..(1 + next() % 3) {
            let pos = next() % b.len();
            b[pos] = alphabet[next() % alphabet.len()];
        }
        if let Ok(s) = std::str::from_utf8(&b) {
            if Scenario::from_json_str(s).is_ok() {
                ok += 1;
            }
        }
    }
    // Some mutations land in strings or digits and still load; most do not.
    assert!(ok < 3000);
}

#[test]
fn removing_any_required_key_is_an_error() {
    // Walk every object key of blocks.json; removing it must fail unless the key is optional.
    let optional = [
        "description",
        "source",
        "plans",
        "friction_edges",
        "feet",
        "friction",
    ];
    let base = raw("blocks.json");
    let mut paths = Vec::new();
    fn collect(v: &Value, pointer: String, out: &mut Vec<(String, String)>) {
        match v {
            Value::Object(m) => {
                for (k, c) in m {
                    out.push((pointer.clone(), k.clone()));
                    collect(c, format!("{pointer}/{k}"), out);
                }
            }
            Value::Array(a) => {
                for (i, c) in a.iter().enumerate() {
                    collect(c, format!("{pointer}/{i}"), out);
                }
            }
            _ => {}
        }
    }
    collect(&base, String::new(), &mut paths);
    assert!(paths.len() > 40);
    for (pointer, key) in paths {
        let mut v = base.clone();
        remove(&mut v, &pointer, &key);
        let result = Scenario::from_json_value(&v);
        let top_friction = pointer.is_empty() && key == "friction";
        if optional.contains(&key.as_str()) && !top_friction {
            assert!(result.is_ok(), "{pointer}/{key}: {result:?}");
        } else {
            let e = result.unwrap_err();
            assert!(
                e.to_string().contains("missing field"),
                "{pointer}/{key}: {e}"
            );
        }
    }
}
