//! `strider terrain` and `strider plan` / `check` on a height-map scenario (issue 9), run as
//! processes: a stairs map written as CSV next to its scenario, the extracted `regions.json` and
//! `terrain.svg`, a short plan whose `plan.json` lists the extracted regions and passes `check`,
//! and the exit code 2 with a message naming the field for bad terrain input.

use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_strider");

fn temp_dir(test: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("strider-terrain-cli-{test}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

fn run(args: &[&str]) -> Output {
    Command::new(BIN).args(args).output().expect("run strider")
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

/// Three treads 4 cm apart along x over [-0.3, 0.9] x [-0.3, 0.3], 1 cm cells, as CSV rows
/// (first row = smallest y).
fn write_stairs_csv(path: &Path) {
    let mut s = String::new();
    for _j in 0..60 {
        let row: Vec<String> = (0..120)
            .map(|i| {
                let x = -0.3 + (i as f64 + 0.5) * 0.01;
                let z = if x < 0.2 {
                    0.0
                } else if x < 0.45 {
                    0.04
                } else {
                    0.08
                };
                format!("{z}")
            })
            .collect();
        s.push_str(&row.join(","));
        s.push('\n');
    }
    std::fs::write(path, s).expect("write csv");
}

fn stairs_scenario(dir: &Path, terrain: Value) -> PathBuf {
    let v = json!({
        "name": "csv-stairs",
        "robot": "littledog",
        "friction": 0.8,
        "terrain": terrain,
        "start": {"position": [0.0, 0.0], "yaw": 0.0},
        "goal": {"position": [0.2, 0.0], "yaw": 0.0},
        "horizon": {"steps": 8, "plans": 1}
    });
    let path = dir.join("stairs.json");
    std::fs::write(&path, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    path
}

#[test]
fn terrain_writes_regions_and_svg_and_plan_uses_them() {
    let dir = temp_dir("ok");
    write_stairs_csv(&dir.join("stairs.csv"));
    let scenario = stairs_scenario(
        &dir,
        json!({"heightmap": "stairs.csv", "resolution": 0.01, "origin": [-0.3, -0.3]}),
    );
    let out = dir.join("terrain");
    let o = run(&[
        "terrain",
        scenario.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("3 region(s)"), "{}", text(&o));
    let regions: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("regions.json")).unwrap()).unwrap();
    let list = regions["regions"].as_array().expect("regions array");
    assert_eq!(list.len(), 3);
    // The regions load as typed regions of a scenario, with the treads' heights.
    let typed = json!({
        "name": "typed", "robot": "littledog", "friction": 0.8, "regions": list,
        "start": {"position": [0.0, 0.0], "yaw": 0.0}, "goal": {"position": [0.2, 0.0], "yaw": 0.0},
        "horizon": {"steps": 8}
    });
    let s = strider::planner::scenario::Scenario::from_json_value(&typed).expect("valid regions");
    let mut heights: Vec<f64> = s.regions().iter().map(|r| r.origin()[2]).collect();
    heights.sort_by(f64::total_cmp);
    for (h, want) in heights.iter().zip([0.0, 0.04, 0.08]) {
        assert!((h - want).abs() < 1e-6, "{heights:?}");
    }
    let svg = std::fs::read_to_string(out.join("terrain.svg")).unwrap();
    assert!(
        svg.starts_with("<svg") && svg.contains("terrain-2-0"),
        "svg"
    );

    let plan_dir = dir.join("plan");
    let o = run(&[
        "plan",
        scenario.to_str().unwrap(),
        "--out",
        plan_dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let plan_file = plan_dir.join("plan.json");
    let plan: Value = serde_json::from_str(&std::fs::read_to_string(&plan_file).unwrap()).unwrap();
    let names: Vec<&str> = plan["regions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["terrain-0-0", "terrain-1-0", "terrain-2-0"]);
    let o = run(&[
        "check",
        scenario.to_str().unwrap(),
        plan_file.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("valid"), "{}", text(&o));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_terrain_input_exits_2_naming_the_field() {
    let dir = temp_dir("bad");
    write_stairs_csv(&dir.join("stairs.csv"));
    let out = dir.join("out");
    let cases = [
        (
            json!({"heightmap": "nope.csv", "resolution": 0.01, "origin": [-0.3, -0.3]}),
            "nope.csv",
        ),
        (
            json!({"heightmap": "stairs.csv", "resolution": -1, "origin": [-0.3, -0.3]}),
            "terrain.resolution: must be > 0",
        ),
        (
            json!({"heightmap": "stairs.csv", "resolution": 0.01, "origin": [-0.3, -0.3], "window": 2}),
            "terrain.window",
        ),
    ];
    for (t, want) in cases {
        let scenario = stairs_scenario(&dir, t.clone());
        let o = run(&[
            "terrain",
            scenario.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(2), "{t}: {}", text(&o));
        assert!(text(&o).contains(want), "{t}: {}", text(&o));
    }
    // A scenario without a terrain: nothing to extract.
    let flat = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/flat.json");
    let o = run(&[
        "terrain",
        flat.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("no \"terrain\" field"), "{}", text(&o));
    let _ = std::fs::remove_dir_all(&dir);
}
