//! The campaign's fast subset (issue 9, part 4): one generated scenario per family and robot
//! (LittleDog and the hexapod), planned by `strider batch` with one receding plan each (solves limited to 20 s). Every scenario must either be planned
//! and pass the plan check with its motion (`planned`, or `stalled` with the partial plan
//! checked), or end with no plan and a message naming the stage and the plan — never a panic, a
//! rejected generated file or a failed check. Each planned scenario's stage-1 engine (plan.json)
//! must be the one the default `auto` backend's rule picks from the exported model's counts (more
//! than 5 region binaries `H[j,r]` per movable step over more than 12 regions → outer
//! approximation, else LP/NLP branch-and-bound), and the subset must use both. The full campaign (208 scenarios) is
//! `make campaign` (scripts/campaign.sh). Run with `cargo test --release --test integration campaign::`.

use serde_json::Value;
use std::path::PathBuf;
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_strider");

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(BIN).args(args).output().expect("run strider");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).to_string(),
        String::from_utf8_lossy(&out.stderr).to_string(),
    )
}

/// The engine the `auto` rule picks for plan 0 of `scenario`, from its exported text dump's
/// variable lines (`  NAME KIND [lo, hi]`), counted independently of the planner's code.
fn auto_engine(scenario: &std::path::Path, dump: &std::path::Path) -> &'static str {
    let (code, _, stderr) = run(&[
        "export",
        scenario.to_str().expect("utf-8"),
        "--format",
        "text",
        "-o",
        dump.to_str().expect("utf-8"),
    ]);
    assert_eq!(code, 0, "export {}: {stderr}", scenario.display());
    let text = std::fs::read_to_string(dump).expect("dump");
    let (mut binaries, mut steps) = (0usize, 0usize);
    let mut regions = std::collections::BTreeSet::new();
    for line in text.lines().filter(|l| l.starts_with("  ")) {
        let mut it = line.split_whitespace();
        let (Some(name), Some(kind)) = (it.next(), it.next()) else {
            continue;
        };
        if kind == "B" && name.starts_with("H[") {
            binaries += 1;
            regions.insert(name.split(',').nth(1).unwrap_or("").to_string());
        } else if kind == "C" && name.starts_with("f[") && name.ends_with("].x") {
            steps += 1;
        }
    }
    if steps > 0 && binaries > 5 * steps && regions.len() > 12 {
        "outer-approximation"
    } else {
        "lp-branch-and-bound"
    }
}

/// Every family `strider generate --list` names.
fn families() -> Vec<String> {
    let (code, stdout, stderr) = run(&["generate", "--list"]);
    assert_eq!(code, 0, "{stderr}");
    stdout
        .lines()
        .filter_map(|l| {
            let (name, _) = l.split_once(':')?;
            (!name.is_empty() && name.chars().all(|c| c.is_ascii_lowercase()))
                .then(|| name.to_string())
        })
        .collect()
}

#[test]
fn every_family_and_robot_is_planned_and_checked_or_fails_cleanly() {
    let dir = std::env::temp_dir().join(format!("strider-campaign-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let scenarios = dir.join("scenarios");
    std::fs::create_dir_all(&scenarios).expect("dir");
    let fams = families();
    assert!(fams.len() >= 8, "families: {fams:?}");
    let mut expected = 0;
    for f in &fams {
        for robot in ["littledog", "hexapod"] {
            let file: PathBuf = scenarios.join(format!("{f}-{robot}-1.json"));
            let (code, _, stderr) = run(&[
                "generate",
                f,
                "--seed",
                "1",
                "--robot",
                robot,
                "-o",
                file.to_str().expect("utf-8"),
            ]);
            assert_eq!(code, 0, "generate {f} {robot}: {stderr}");
            expected += 1;
        }
    }
    let out = dir.join("out");
    // One receding plan per scenario, each solve limited to 20 s, keeps the subset within a
    // couple of minutes; the full campaign plans every scenario's whole horizon.
    let (code, stdout, stderr) = run(&[
        "batch",
        scenarios.to_str().expect("utf-8"),
        "--plans",
        "1",
        "--time-limit",
        "20",
        "--jobs",
        "2",
        "-o",
        out.to_str().expect("utf-8"),
    ]);
    let rows: Vec<Value> = serde_json::from_str(
        &std::fs::read_to_string(out.join("summary.json")).expect("summary.json"),
    )
    .expect("summary is JSON");
    assert_eq!(rows.len(), expected);
    let mut planned = 0;
    for r in &rows {
        let status = r["status"].as_str().unwrap_or("");
        match status {
            "planned" | "stalled" => {
                assert_eq!(r["check"], "ok", "{r:#}");
                assert!(r["min_robust_margin"].as_f64().is_some(), "{r:#}");
                planned += 1;
            }
            "no-plan" => {
                let e = r["error"].as_str().unwrap_or("");
                let stage = ["contact", "motion", "zmp"].iter().any(|s| e.contains(s));
                assert!(
                    stage && e.contains("plan"),
                    "no stage and plan named: {r:#}"
                );
            }
            _ => panic!("{status}: {r:#}"),
        }
    }
    assert_eq!(code, 0, "{stdout}\n{stderr}");
    // The default backend's engine per scenario, against the rule on the exported model.
    let mut engines = std::collections::BTreeSet::new();
    for entry in std::fs::read_dir(&scenarios).expect("scenarios") {
        let file = entry.expect("entry").path();
        let stem = file
            .file_stem()
            .expect("stem")
            .to_string_lossy()
            .to_string();
        let Ok(text) = std::fs::read_to_string(out.join("plans").join(&stem).join("plan.json"))
        else {
            continue; // no plan: checked above
        };
        let plan: Value = serde_json::from_str(&text).expect("plan.json");
        let used = plan["contact_solves"][0]["backend"]
            .as_str()
            .unwrap_or("")
            .to_string();
        let expected = auto_engine(&file, &dir.join(format!("{stem}.txt")));
        assert_eq!(used, expected, "{stem}");
        engines.insert(used);
    }
    assert_eq!(
        engines.len(),
        2,
        "the subset should use both engines: {engines:?}"
    );
    assert!(
        planned * 2 >= rows.len(),
        "only {planned} of {} planned:\n{stdout}",
        rows.len()
    );
    let _ = std::fs::remove_dir_all(&dir);
}
