//! Issue 10, parts 3 and 7, through the `strider` binary:
//!
//! - every limit of `planner::limits` exceeded gives exit 2 and a message naming the field and the
//!   limit (scenarios edited from `scenarios/flat.json`, plan files edited from a real plan);
//! - the three reported inputs (a plan.json coordinate of 9.2e18, `horizon.steps = 100000`,
//!   `horizon.plans = 1e9`) finish with exit 2 under a 1 GiB address-space cap (`ulimit -v`);
//! - a stall (0.4 m gap, 3 cm beam: `tests/data/`) exits 1 naming the plan, the position reached,
//!   the distance left and the region no foot reached; `--allow-partial` writes the partial plan
//!   flagged `goal_reached: false`, and `strider check` accepts it;
//! - replanning stops once the goal is reached (`tests/data/near_goal.json`: 1 of 5 plans solved).
//!
//! Run with `cargo test --release --test integration limits::`.

use serde_json::{json, Value};
use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

const BIN: &str = env!("CARGO_BIN_EXE_strider");

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn data(name: &str) -> PathBuf {
    root().join("tests").join("data").join(name)
}

fn flat() -> Value {
    let text = std::fs::read_to_string(root().join("scenarios/flat.json")).expect("read flat");
    serde_json::from_str(&text).expect("flat is JSON")
}

/// A temporary directory removed on drop.
struct Tmp(PathBuf);

impl Tmp {
    fn new(test: &str) -> Tmp {
        let dir =
            std::env::temp_dir().join(format!("strider-limits-{test}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("create temp dir");
        Tmp(dir)
    }
    fn join(&self, name: &str) -> PathBuf {
        self.0.join(name)
    }
    fn write_json(&self, name: &str, v: &Value) -> PathBuf {
        let p = self.join(name);
        std::fs::write(&p, serde_json::to_string(v).expect("serialise")).expect("write");
        p
    }
}

impl Drop for Tmp {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

struct Run {
    line: String,
    code: Option<i32>,
    stdout: String,
    stderr: String,
}

impl Run {
    fn describe(&self) -> String {
        format!(
            "`{}`\nexit code {:?}\n--- stdout ---\n{}\n--- stderr ---\n{}",
            self.line, self.code, self.stdout, self.stderr
        )
    }
    fn expect(&self, code: i32, needles: &[&str]) -> &Run {
        assert!(
            !self.stderr.contains("panicked"),
            "panicked:\n{}",
            self.describe()
        );
        assert_eq!(self.code, Some(code), "{}", self.describe());
        let all = format!("{}\n{}", self.stdout, self.stderr);
        for n in needles {
            assert!(all.contains(n), "output lacks {n:?}:\n{}", self.describe());
        }
        self
    }
}

/// Runs `strider ARGS`, optionally under `ulimit -v KB` through `sh -c`.
fn run_capped<S: AsRef<OsStr>>(args: &[S], vmem_kb: Option<u64>) -> Run {
    let args: Vec<String> = args
        .iter()
        .map(|a| a.as_ref().to_string_lossy().into_owned())
        .collect();
    let mut cmd = match vmem_kb {
        None => {
            let mut c = Command::new(BIN);
            c.args(&args);
            c
        }
        Some(kb) => {
            let mut c = Command::new("sh");
            c.arg("-c")
                .arg(format!("ulimit -v {kb} && exec \"$0\" \"$@\""))
                .arg(BIN)
                .args(&args);
            c
        }
    };
    let out = cmd
        .current_dir(root())
        .env("RUST_BACKTRACE", "0")
        .stdin(Stdio::null())
        .output()
        .expect("run strider");
    Run {
        line: format!("strider {}", args.join(" ")),
        code: out.status.code(),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

fn strider<S: AsRef<OsStr>>(args: &[S]) -> Run {
    run_capped(args, None)
}

/// 1 GiB of address space: far below the gigabytes the unbounded inputs used to allocate.
const CAP_KB: u64 = 1 << 20;

fn square(name: &str, x: f64, y: f64, side: f64) -> Value {
    json!({"name": name, "vertices": [[x, y, 0.0], [x + side, y, 0.0], [x + side, y + side, 0.0], [x, y + side, 0.0]]})
}

type Edit = Box<dyn Fn(&mut Value)>;

/// (case, edit of flat.json, needles: field and limit).
fn scenario_cases() -> Vec<(&'static str, Edit, Vec<&'static str>)> {
    vec![
        (
            "steps",
            Box::new(|v| v["horizon"]["steps"] = json!(100000)),
            vec!["horizon.steps", "100000", "limit of 64"],
        ),
        (
            "plans",
            Box::new(|v| v["horizon"]["plans"] = json!(1_000_000_000u64)),
            vec!["horizon.plans", "limit of 100"],
        ),
        (
            "regions",
            Box::new(|v| {
                let mut regions = vec![v["regions"][0].clone()];
                for i in 0..2000 {
                    regions.push(square(&format!("tile{i}"), 10.0 + i as f64, 5.0, 0.5));
                }
                v["regions"] = Value::Array(regions);
            }),
            vec!["regions: 2001 regions", "limit of 2000"],
        ),
        (
            "vertices",
            Box::new(|v| {
                // 1001 points on a circle: convex, counter-clockwise.
                let pts: Vec<Value> = (0..1001)
                    .map(|k| {
                        let a = 2.0 * std::f64::consts::PI * k as f64 / 1001.0;
                        json!([3.0 * a.cos(), 3.0 * a.sin(), 0.0])
                    })
                    .collect();
                v["regions"][0]["vertices"] = Value::Array(pts);
            }),
            vec!["regions[0].vertices", "1001 vertices", "limit of 1000"],
        ),
        (
            "legs",
            Box::new(|v| {
                let legs: Vec<Value> = (0..13)
                    .map(|i| json!({"name": format!("L{i}"), "hip_radius": 0.1, "hip_angle": i as f64 * 0.4}))
                    .collect();
                v["robot"] = json!({"name": "centipede", "legs": legs});
            }),
            vec!["robot.legs", "13 legs", "limit of 12"],
        ),
        (
            "friction_edges",
            Box::new(|v| v["friction_edges"] = json!(17)),
            vec!["friction_edges", "limit of 16"],
        ),
        (
            "octagon_sides",
            Box::new(|v| v["contact"] = json!({"octagon_sides": 65})),
            vec!["contact.octagon_sides", "limit of 64"],
        ),
        (
            "coordinate",
            Box::new(|v| v["goal"]["position"] = json!([2.0e4, 0.0])),
            vec!["goal.position[0]", "1e4"],
        ),
        (
            "samples",
            Box::new(|v| v["motion"] = json!({"dt": 1e-4})),
            vec!["horizon", "motion samples", "limit of 100000"],
        ),
        (
            "model size",
            Box::new(|v| {
                v["horizon"]["steps"] = json!(64);
                let mut regions = vec![v["regions"][0].clone()];
                for i in 0..400 {
                    regions.push(square(&format!("tile{i}"), 10.0 + i as f64, 5.0, 0.5));
                }
                v["regions"] = Value::Array(regions);
            }),
            vec!["horizon.steps", "binaries", "limits of 20000 binaries"],
        ),
    ]
}

#[test]
fn scenario_limits_exit_2_naming_field_and_limit() {
    let tmp = Tmp::new("scenario");
    let cases = scenario_cases();
    assert_eq!(cases.len(), 10);
    for (case, edit, needles) in cases {
        let mut v = flat();
        edit(&mut v);
        let file = tmp.write_json(&format!("{}.json", case.replace(' ', "_")), &v);
        let out = tmp.join("out");
        let r = run_capped(
            &[
                OsStr::new("plan"),
                file.as_os_str(),
                OsStr::new("--out"),
                out.as_os_str(),
            ],
            Some(CAP_KB),
        );
        r.expect(2, &needles);
        assert!(!out.join("plan.json").exists(), "{case}: wrote a plan");
    }
}

#[test]
fn command_line_overrides_are_bounded_too() {
    let flat = root().join("scenarios/flat.json");
    for (flag, value, needles) in [
        ("--steps", "100000", ["horizon.steps", "limit of 64"]),
        ("--plans", "1000000000", ["horizon.plans", "limit of 100"]),
    ] {
        strider(&[
            OsStr::new("export"),
            flat.as_os_str(),
            OsStr::new(flag),
            OsStr::new(value),
            OsStr::new("-o"),
            OsStr::new("/dev/null"),
        ])
        .expect(2, &needles);
    }
}

#[test]
fn oversized_scenario_file_is_rejected_before_reading() {
    let tmp = Tmp::new("bigfile");
    let mut text = serde_json::to_string(&flat()).expect("serialise");
    // Whitespace padding past 16 MiB keeps it valid JSON: only the size is at fault.
    text.push_str(&" ".repeat((16 << 20) + 1));
    let file = tmp.join("big.json");
    std::fs::write(&file, text).expect("write");
    run_capped(&[OsStr::new("plan"), file.as_os_str()], Some(CAP_KB))
        .expect(2, &["big.json", "more than the limit of 16777216 bytes"]);
}

/// A real plan (near_goal: one plan, ~1 s) and its scenario, for editing.
fn near_goal_plan(tmp: &Tmp) -> Value {
    let out = tmp.join("base");
    strider(&[
        OsStr::new("plan"),
        data("near_goal.json").as_os_str(),
        OsStr::new("--out"),
        out.as_os_str(),
    ])
    .expect(0, &["goal reached: yes"]);
    let text = std::fs::read_to_string(out.join("plan.json")).expect("plan.json written");
    serde_json::from_str(&text).expect("plan.json is JSON")
}

#[test]
fn plan_file_limits_exit_2_naming_field_and_limit() {
    let tmp = Tmp::new("planfile");
    let base = near_goal_plan(&tmp);
    let scenario = data("near_goal.json");
    let cases: Vec<(&str, Edit, Vec<&str>)> = vec![
        (
            "huge coordinate",
            Box::new(|p| p["footsteps"][5]["position"][0] = json!(9.2e18)),
            vec!["footsteps[5].position[0]", "1e4"],
        ),
        (
            "vertex",
            Box::new(|p| p["regions"][0]["vertices"][1][1] = json!(-3.0e5)),
            vec!["regions[0].vertices[1][1]", "1e4"],
        ),
        (
            "com",
            Box::new(|p| p["motion"]["samples"][3]["com"][2] = json!(1.0e5)),
            vec!["motion.samples[3].com[2]", "1e4"],
        ),
        (
            "footsteps",
            Box::new(|p| {
                let f = p["footsteps"][0].clone();
                p["footsteps"] = Value::Array(vec![f; 6413]);
            }),
            vec!["footsteps: 6413 footsteps", "limit of 6412"],
        ),
        (
            "contact_solves",
            Box::new(|p| {
                let s = p["contact_solves"][0].clone();
                p["contact_solves"] = Value::Array(vec![s; 101]);
            }),
            vec!["contact_solves", "limit of 100"],
        ),
    ];
    for (case, edit, needles) in cases {
        let mut p = base.clone();
        edit(&mut p);
        let file = tmp.write_json(&format!("{}.json", case.replace(' ', "_")), &p);
        run_capped(
            &[OsStr::new("check"), scenario.as_os_str(), file.as_os_str()],
            Some(CAP_KB),
        )
        .expect(2, &needles);
    }
    // Inside the coordinate limit but 9 km away: the swing would take hours, so the schedule is
    // bounded before its samples are allocated, and the plan is reported invalid (exit 1).
    let mut p = base.clone();
    let n = 4;
    p["footsteps"][n]["position"][0] = json!(9000.0);
    let file = tmp.write_json("far_step.json", &p);
    run_capped(
        &[OsStr::new("check"), scenario.as_os_str(), file.as_os_str()],
        Some(CAP_KB),
    )
    .expect(1, &["motion samples", "limit of 100000"]);
}

#[test]
fn reported_inputs_finish_with_exit_2_under_a_memory_cap() {
    let tmp = Tmp::new("reported");
    let base = near_goal_plan(&tmp);
    let mut p = base;
    p["footsteps"][4]["position"][1] = json!(9.2e18);
    let plan = tmp.write_json("plan.json", &p);
    run_capped(
        &[
            OsStr::new("check"),
            data("near_goal.json").as_os_str(),
            plan.as_os_str(),
        ],
        Some(CAP_KB),
    )
    .expect(2, &["footsteps[4].position[1]"]);
    for (field, value) in [("steps", json!(100000)), ("plans", json!(1_000_000_000u64))] {
        let mut v = flat();
        v["horizon"][field] = value;
        let file = tmp.write_json(&format!("{field}.json"), &v);
        let out = tmp.join("out");
        run_capped(
            &[
                OsStr::new("plan"),
                file.as_os_str(),
                OsStr::new("--out"),
                out.as_os_str(),
            ],
            Some(CAP_KB),
        )
        .expect(2, &[&format!("horizon.{field}")]);
    }
}

/// Parses "… trunk reached (x, y), D m from the goal …" from a message.
fn distance_left(text: &str) -> f64 {
    let end = text
        .find(" m from the goal")
        .expect("distance in the message");
    let start = text[..end].rfind(' ').expect("number before it") + 1;
    text[start..end].parse().expect("a number")
}

#[test]
fn stall_at_a_gap_exits_1_naming_plan_position_distance_and_region() {
    let tmp = Tmp::new("gap");
    let out = tmp.join("out");
    let r = strider(&[
        OsStr::new("plan"),
        data("gap.json").as_os_str(),
        OsStr::new("--out"),
        out.as_os_str(),
    ]);
    r.expect(
        1,
        &[
            "goal not reached",
            "no progress toward the goal in plan",
            "trunk reached (",
            "regions near the way that no foot reached: far (0.400 m from the nearest foot",
        ],
    );
    // The robot marks time at the edge of `near` (x ≤ 0.3): 0.9–1.0 m left to the goal at 1.2.
    let d = distance_left(&r.stderr);
    assert!((0.9..=1.0).contains(&d), "distance left {d}");
    assert!(
        !out.join("plan.json").exists(),
        "a stalled run wrote plan.json"
    );
}

#[test]
fn stall_at_a_narrow_beam_exits_1() {
    let tmp = Tmp::new("beam");
    let out = tmp.join("out");
    let r = strider(&[
        OsStr::new("plan"),
        data("beam.json").as_os_str(),
        OsStr::new("--out"),
        out.as_os_str(),
    ]);
    r.expect(
        1,
        &[
            "goal not reached",
            "no progress toward the goal in plan",
            "far (",
        ],
    );
    let d = distance_left(&r.stderr);
    assert!((0.9..=1.2).contains(&d), "distance left {d}");
}

#[test]
fn allow_partial_writes_a_flagged_plan_that_check_accepts() {
    let tmp = Tmp::new("partial");
    let out = tmp.join("out");
    let r = strider(&[
        OsStr::new("plan"),
        data("gap.json").as_os_str(),
        OsStr::new("--out"),
        out.as_os_str(),
        OsStr::new("--allow-partial"),
    ]);
    r.expect(0, &["goal reached: no (stalled)"]);
    let file = out.join("plan.json");
    let p: Value =
        serde_json::from_str(&std::fs::read_to_string(&file).expect("plan.json")).expect("JSON");
    assert_eq!(p["goal_reached"], json!(false));
    let sf = &p["shortfall"];
    assert_eq!(sf["reason"], json!("stalled"));
    let solves = p["contact_solves"].as_array().expect("solves").len();
    assert!(solves < 4, "replanning did not stop: {solves} plans");
    assert_eq!(sf["plan"].as_u64(), Some(solves as u64 - 1));
    assert_eq!(sf["regions"][0]["name"], json!("far"));
    // The reported position and distance are those of the last stance.
    let feet = p["footsteps"].as_array().expect("footsteps");
    let last = &feet[feet.len() - 4..];
    let cx = last
        .iter()
        .map(|f| f["position"][0].as_f64().unwrap())
        .sum::<f64>()
        / 4.0;
    let cy = last
        .iter()
        .map(|f| f["position"][1].as_f64().unwrap())
        .sum::<f64>()
        / 4.0;
    assert!((sf["position"][0].as_f64().unwrap() - cx).abs() < 1e-9);
    let d = (cx - 1.2).hypot(cy);
    assert!((sf["distance"].as_f64().unwrap() - d).abs() < 1e-9);
    assert!(sf["progress"].as_f64().unwrap() < 0.01);
    strider(&[
        OsStr::new("check"),
        data("gap.json").as_os_str(),
        file.as_os_str(),
    ])
    .expect(0, &["valid", "goal reached: no (stalled)"]);
    // A tampered shortfall (distance) or flag is caught by check.
    let mut bad = p.clone();
    bad["shortfall"]["distance"] = json!(0.1);
    let file = tmp.write_json("bad_distance.json", &bad);
    strider(&[
        OsStr::new("check"),
        data("gap.json").as_os_str(),
        file.as_os_str(),
    ])
    .expect(1, &["shortfall: position", "m from the goal"]);
    let mut bad = p.clone();
    bad["goal_reached"] = json!(true);
    let file = tmp.write_json("bad_flag.json", &bad);
    strider(&[
        OsStr::new("check"),
        data("gap.json").as_os_str(),
        file.as_os_str(),
    ])
    .expect(1, &["shortfall: present although goal_reached is true"]);
}

#[test]
fn replanning_stops_when_the_goal_is_reached() {
    let tmp = Tmp::new("goal");
    let p = near_goal_plan(&tmp);
    assert_eq!(p["goal_reached"], json!(true));
    assert!(p.get("shortfall").is_none());
    assert_eq!(
        p["contact_solves"].as_array().map(Vec::len),
        Some(1),
        "5 plans allowed, the first reaches the goal"
    );
    let feet = p["footsteps"].as_array().expect("footsteps");
    let last = &feet[feet.len() - 4..];
    let cx = last
        .iter()
        .map(|f| f["position"][0].as_f64().unwrap())
        .sum::<f64>()
        / 4.0;
    let cy = last
        .iter()
        .map(|f| f["position"][1].as_f64().unwrap())
        .sum::<f64>()
        / 4.0;
    assert!((cx - 0.2).hypot(cy) <= 0.01, "trunk at ({cx}, {cy})");
    // A plan file written before `goal_reached` existed still loads (default true).
    let mut old = p.clone();
    old.as_object_mut().expect("object").remove("goal_reached");
    let file = tmp.write_json("old.json", &old);
    strider(&[
        OsStr::new("check"),
        data("near_goal.json").as_os_str(),
        file.as_os_str(),
    ])
    .expect(0, &["valid"]);
    // `goal_reached: false` at the goal is caught.
    let mut bad = p.clone();
    bad["goal_reached"] = json!(false);
    let file = tmp.write_json("bad_flag.json", &bad);
    strider(&[
        OsStr::new("check"),
        data("near_goal.json").as_os_str(),
        file.as_os_str(),
    ])
    .expect(1, &["goal_reached: false, but the last stance's trunk is"]);
}
