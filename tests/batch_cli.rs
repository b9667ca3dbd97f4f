//! `strider batch` and `--zmp` end to end (issue 9, part 4): a directory with a plannable
//! scenario, a stalling one and a malformed one gives one summary row each with the right status,
//! both ZMP baselines scored, every planned plan accepted by `strider check`; `--zmp
//! support-polygon` writes a plan whose ZMP lies in the shrunk support polygon at every sample,
//! re-evaluated here from the trajectory. Run with `cargo test --release --test integration batch_cli::`.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_strider");

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A temporary directory removed on drop.
struct TempDir(PathBuf);
impl TempDir {
    fn new(name: &str) -> TempDir {
        let p = std::env::temp_dir().join(format!("strider-batch-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&p);
        std::fs::create_dir_all(&p).expect("temp dir");
        TempDir(p)
    }
}
impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(BIN).args(args).output().expect("run strider");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).to_string(),
        String::from_utf8_lossy(&out.stderr).to_string(),
    )
}

/// flat.json cut to one plan of 8 steps (fast), written into `dir`.
fn small_flat(dir: &Path) -> PathBuf {
    let text = std::fs::read_to_string(root().join("scenarios/flat.json")).expect("flat.json");
    let mut v: Value = serde_json::from_str(&text).expect("json");
    v["horizon"]["steps"] = 8.into();
    v["horizon"]["plans"] = 1.into();
    v["generator"] = serde_json::json!({"family": "flat", "seed": 7});
    let p = dir.join("a_flat.json");
    std::fs::write(&p, serde_json::to_string(&v).expect("json")).expect("write");
    p
}

#[test]
fn batch_summarises_planned_stalled_and_malformed_scenarios() {
    let tmp = TempDir::new("mixed");
    let inputs = tmp.0.join("in");
    std::fs::create_dir_all(&inputs).expect("dir");
    small_flat(&inputs);
    std::fs::copy(
        root().join("tests/data/gap.json"),
        inputs.join("b_gap.json"),
    )
    .expect("gap");
    std::fs::write(inputs.join("c_broken.json"), "{\"name\": \"broken\", ").expect("write");
    std::fs::write(inputs.join("notes.txt"), "not a scenario").expect("write");
    let out = tmp.0.join("out");
    let (code, stdout, stderr) = run(&[
        "batch",
        inputs.to_str().expect("utf-8"),
        "--jobs",
        "2",
        "-o",
        out.to_str().expect("utf-8"),
    ]);
    assert_eq!(code, 0, "stdout: {stdout}\nstderr: {stderr}");
    let rows: Vec<Value> = serde_json::from_str(
        &std::fs::read_to_string(out.join("summary.json")).expect("summary.json"),
    )
    .expect("summary is JSON");
    assert_eq!(rows.len(), 3, "the .txt file is not a scenario: {rows:#?}");
    let by_file = |stem: &str| -> &Value {
        rows.iter()
            .find(|r| r["file"].as_str().is_some_and(|f| f.ends_with(stem)))
            .unwrap_or_else(|| panic!("no row for {stem}: {rows:#?}"))
    };
    let flat = by_file("a_flat.json");
    assert_eq!(flat["status"], "planned", "{flat:#}");
    assert_eq!(flat["family"], "flat");
    assert_eq!(flat["seed"], 7);
    assert_eq!(flat["robot"], "littledog");
    assert_eq!(flat["check"], "ok");
    assert!(flat["min_robust_margin"]
        .as_f64()
        .is_some_and(|m| m >= -1e-6));
    assert!(flat["min_zmp_tracking_margin"].as_f64().is_some());
    assert!(flat["min_zmp_support_margin"].as_f64().is_some());
    assert!(flat["stage1_seconds"].as_f64().is_some_and(|s| s > 0.0));
    // The default `auto` backend's engine (flat ground has no region binaries).
    assert_eq!(flat["backends"], "lp-branch-and-bound");
    let gap = by_file("b_gap.json");
    assert_eq!(gap["status"], "stalled", "{gap:#}");
    assert_eq!(gap["goal_reached"], false);
    assert_eq!(gap["check"], "ok");
    let broken = by_file("c_broken.json");
    assert_eq!(broken["status"], "bad-input");
    assert!(broken["error"].as_str().is_some_and(|e| !e.is_empty()));
    // CSV: header + 3 rows with the same columns.
    let csv = std::fs::read_to_string(out.join("summary.csv")).expect("summary.csv");
    let header = csv.lines().next().expect("header");
    assert!(header.starts_with("scenario,file,family,seed,robot,status,stage1_seconds"));
    assert!(header.ends_with(",error,backends"), "{header}");
    assert_eq!(csv.lines().count(), 4);
    // Every planned plan passes `strider check` as a separate process.
    for (stem, row) in [("a_flat", flat), ("b_gap", gap)] {
        let plan = out.join("plans").join(stem).join("plan.json");
        let scenario = row["file"].as_str().expect("file");
        let (code, stdout, stderr) = run(&["check", scenario, plan.to_str().expect("utf-8")]);
        assert_eq!(code, 0, "{stem}: {stdout} {stderr}");
    }
    assert!(stdout.contains("| flat | 1 | 1/1 |"), "{stdout}");
}

#[test]
fn batch_rejects_inputs_that_name_nothing() {
    let (code, _, stderr) = run(&["batch", "/nonexistent/dir/*.json", "-o", "/tmp/x"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("/nonexistent/dir/*.json"), "{stderr}");
}

/// The ZMP of a sample, `r_xy − (h_c / g₀) r̈_xy`, `h_c` the CoM height above the mean stance.
fn zmp_of(s: &Value, g0: f64) -> [f64; 2] {
    let f = |v: &Value, i: usize| v[i].as_f64().expect("number");
    let contacts = s["contacts"].as_array().expect("contacts");
    let zs: f64 =
        contacts.iter().map(|c| f(&c["position"], 2)).sum::<f64>() / contacts.len() as f64;
    let hc = f(&s["com"], 2) - zs;
    [0, 1].map(|a| f(&s["com"], a) - hc / g0 * f(&s["com_acceleration"], a))
}

#[test]
fn support_polygon_zmp_stays_in_the_support_polygon() {
    let tmp = TempDir::new("zmp");
    let scenario = small_flat(&tmp.0);
    let out = tmp.0.join("out");
    let (code, stdout, stderr) = run(&[
        "plan",
        scenario.to_str().expect("utf-8"),
        "--zmp",
        "support-polygon",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert_eq!(code, 0, "{stdout} {stderr}");
    assert!(
        stdout.contains("ZMP baseline (support polygon)"),
        "{stdout}"
    );
    let plan: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("plan.json")).expect("plan.json"))
            .expect("json");
    assert_eq!(plan["zmp_kind"], "support-polygon");
    let samples = plan["zmp_baseline"]["samples"].as_array().expect("samples");
    // The scenario's own nominal CoM height would give h_c; the plan's CoM z is within 5 mm of it,
    // so allow that much slack in the ZMP (h_c / g₀ · |r̈| ≤ 0.005 / 9.81 · |r̈|) plus solver accuracy.
    let mut two_foot = 0;
    for (k, s) in samples.iter().enumerate() {
        let z = zmp_of(s, 9.81);
        let acc = (0..2)
            .map(|a| s["com_acceleration"][a].as_f64().unwrap_or(0.0).abs())
            .fold(0.0, f64::max);
        let tol = 1e-5 + 0.005 / 9.81 * acc;
        let feet: Vec<[f64; 2]> = s["contacts"]
            .as_array()
            .expect("contacts")
            .iter()
            .map(|c| {
                [
                    c["position"][0].as_f64().unwrap_or(0.0),
                    c["position"][1].as_f64().unwrap_or(0.0),
                ]
            })
            .collect();
        if feet.len() == 2 {
            two_foot += 1;
            let (a, b) = (feet[0], feet[1]);
            let d = [b[0] - a[0], b[1] - a[1]];
            let len = d[0].hypot(d[1]);
            let off = ((z[0] - a[0]) * d[1] - (z[1] - a[1]) * d[0]).abs() / len;
            assert!(
                off <= tol,
                "sample {k}: ZMP {off:.2e} m off the support line"
            );
        } else {
            // Inside the convex hull: on the inner side of every hull edge of the feet.
            let inside = feet.iter().enumerate().all(|(i, &p)| {
                feet.iter().enumerate().all(|(j, &q)| {
                    if i == j {
                        return true;
                    }
                    let c =
                        |r: [f64; 2]| (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
                    let side: Vec<f64> = feet.iter().map(|&r| c(r)).collect();
                    let is_edge =
                        side.iter().all(|&x| x >= -1e-12) || side.iter().all(|&x| x <= 1e-12);
                    if !is_edge {
                        return true;
                    }
                    let sign = if side.iter().all(|&x| x >= -1e-12) {
                        1.0
                    } else {
                        -1.0
                    };
                    let len = (q[0] - p[0]).hypot(q[1] - p[1]);
                    sign * c(z) / len >= -tol
                })
            });
            assert!(
                inside,
                "sample {k}: ZMP {z:?} outside the support polygon {feet:?}"
            );
        }
    }
    assert!(two_foot > 0, "a trot has two-foot samples");
    let (code, stdout, stderr) = run(&[
        "check",
        scenario.to_str().expect("utf-8"),
        out.join("plan.json").to_str().expect("utf-8"),
    ]);
    assert_eq!(code, 0, "{stdout} {stderr}");
}
