//! `strider generate` as a process: the file it writes loads, is byte-identical per seed and
//! plans end to end (`plan` + `check`); `--heightmap` writes the `"terrain"` scenario and a
//! decodable 16-bit PNG beside it; bad input exits 2 with a message naming the parameter, the
//! family or the option; `--list` documents every family. Run with
//! `cargo test --release --test integration generate_cli::`.

use planner::scenario::Scenario;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_strider");

struct Tmp(PathBuf);

impl Tmp {
    fn new(test: &str) -> Tmp {
        let dir = std::env::temp_dir().join(format!("strider-gen-{test}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("create temp dir");
        Tmp(dir)
    }
    fn join(&self, name: &str) -> PathBuf {
        self.0.join(name)
    }
}

impl Drop for Tmp {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// Runs the binary: exit code, stdout, stderr.
fn strider(args: &[&str]) -> (Option<i32>, String, String) {
    let out = Command::new(BIN).args(args).output().expect("run strider");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn path(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

#[test]
fn generate_writes_a_loadable_deterministic_scenario_that_plans() {
    let tmp = Tmp::new("plan");
    let (a, b) = (tmp.join("a.json"), tmp.join("b.json"));
    for out in [&a, &b] {
        let (code, _, err) = strider(&[
            "generate",
            "turn",
            "--seed",
            "3",
            "--param",
            "angle=40",
            "--param",
            "steps=8",
            "--param",
            "plans=1",
            "-o",
            path(out),
        ]);
        assert_eq!(code, Some(0), "{err}");
        assert!(err.contains("witness walk"), "{err}");
    }
    let text = std::fs::read_to_string(&a).expect("read a");
    assert_eq!(
        text,
        std::fs::read_to_string(&b).expect("read b"),
        "same seed, different bytes"
    );
    let s = Scenario::from_file(&a).expect("the generated file loads");
    assert_eq!(s.name(), "turn_3");
    assert_eq!(s.horizon().steps, 8);
    let v: Value = serde_json::from_str(&text).expect("json");
    assert_eq!(v["generator"]["family"], "turn");
    assert_eq!(v["generator"]["seed"], 3);
    assert_eq!(v["generator"]["params"]["angle"], 40.0);
    assert_eq!(
        v["source"],
        "strider generate turn --seed 3 --param angle=40 --param steps=8 --param plans=1"
    );
    let (code, _, err) = strider(&["generate", "turn", "--seed", "4", "-o", path(&b)]);
    assert_eq!(code, Some(0), "{err}");
    assert_ne!(text, std::fs::read_to_string(&b).expect("read b"));

    let out = tmp.join("out");
    let (code, _, err) = strider(&["plan", path(&a), "--out", path(&out)]);
    assert_eq!(code, Some(0), "strider plan on a generated scenario: {err}");
    let (code, stdout, err) = strider(&["check", path(&a), path(&out.join("plan.json"))]);
    assert_eq!(code, Some(0), "strider check: {stdout}{err}");
}

#[test]
fn heightmap_option_writes_terrain_and_a_png_beside_it() {
    let tmp = Tmp::new("hm");
    let out = tmp.join("steps_map.json");
    let (code, _, err) = strider(&[
        "generate",
        "stairs",
        "--seed",
        "1",
        "--heightmap",
        "--resolution",
        "0.01",
        "-o",
        path(&out),
    ]);
    assert_eq!(code, Some(0), "{err}");
    let v: Value =
        serde_json::from_str(&std::fs::read_to_string(&out).expect("read")).expect("json");
    assert!(
        v.get("regions").is_none(),
        "regions written next to terrain"
    );
    let t = &v["terrain"];
    assert_eq!(t["heightmap"], "steps_map.png");
    assert_eq!(t["resolution"], 0.01);
    assert_eq!(t["nodata"], 0);
    assert_eq!(t["origin"].as_array().map(Vec::len), Some(2));
    let img = image::open(tmp.join("steps_map.png")).expect("decode png");
    assert_eq!(img.color(), image::ColorType::L16);
    let img = img.into_luma16();
    let values: Vec<u16> = img.pixels().map(|p| p.0[0]).collect();
    assert!(values.contains(&0) && values.contains(&1) && values.contains(&65535));
    // The regions version of the same seed: same ground, the highest tread is value 65535.
    let (code, _, err) = strider(&[
        "generate",
        "stairs",
        "--seed",
        "1",
        "-o",
        path(&tmp.join("r.json")),
    ]);
    assert_eq!(code, Some(0), "{err}");
    let s = Scenario::from_file(tmp.join("r.json")).expect("load");
    let zs: Vec<f64> = s.regions().iter().map(|r| r.vertices()[0][2]).collect();
    let top = zs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let range = t["height_range"].as_array().expect("range");
    let zmax = range[1].as_f64().expect("z_max");
    assert!((zmax - top).abs() < 1e-9, "{zmax} vs {top}");
}

#[test]
fn bad_input_exits_2_and_names_the_problem() {
    let tmp = Tmp::new("bad");
    let o = tmp.join("x.json");
    let cases: [(&[&str], &str); 6] = [
        (
            &["generate", "lava", "-o", path(&o)],
            "unknown family \"lava\" (families: stairs, stones",
        ),
        (
            &["generate", "stairs", "--param", "rise=0.09", "-o", path(&o)],
            "params.rise: 0.09 is out of range; expected [0, 0.05]",
        ),
        (
            &["generate", "stairs", "--param", "height=1", "-o", path(&o)],
            "params.height: unknown parameter of family stairs (valid keys: direction, count",
        ),
        (
            &["generate", "stairs", "--param", "rise", "-o", path(&o)],
            "`rise` is not of the form KEY=VALUE",
        ),
        (&["generate", "stairs"], "--output: missing"),
        (
            &["generate", "stairs", "--robot", "spider", "-o", path(&o)],
            "--robot: unknown robot \"spider\"",
        ),
    ];
    for (args, want) in cases {
        let (code, _, err) = strider(args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
    assert!(!o.exists(), "a failed generate wrote a file");
}

#[test]
fn list_documents_every_family_and_parameter() {
    let (code, out, err) = strider(&["generate", "--list"]);
    assert_eq!(code, Some(0), "{err}");
    for f in planner::generate::families() {
        assert!(out.contains(&format!("{}: ", f.name)), "{out}");
        for p in f.all_params() {
            assert!(
                out.contains(&format!("    {:<16} {}", p.name, p.doc)),
                "{}.{}",
                f.name,
                p.name
            );
        }
    }
}
