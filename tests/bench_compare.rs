//! `strider bench --compare scip` end to end without SCIP: stand-in interpreters (shell scripts
//! passed with `--scip-python`) answer the manifest the way `scripts/scip_bench.py` does, so the
//! export, the manifest, the one-process protocol and the table are exercised by `make test`.
//!
//! - a stand-in that echoes strider's objective: every row agrees, the ratio is its seconds over
//!   strider's, the two backends share one file per formulation, and `strider solve` on an
//!   exported file finds strider's optimum again (the file is the model strider solved);
//! - a stand-in that disagrees on one model and fails on the other: `NO` and the error;
//! - a missing interpreter, and one without pyscipopt: exit 2 naming `make scip-env`, before
//!   any timing.
//!
//! Unix only (the stand-ins are `/bin/sh` scripts). Run with
//! `cargo test --release --test integration bench_compare::`.
#![cfg(unix)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_strider");

/// The version line every stand-in prints first.
const VERSION: &str = r#"echo '{"scip": "0.0.0", "pyscipopt": "stand-in"}'"#;

/// A temporary directory, removed on drop.
struct TempDir(PathBuf);
impl TempDir {
    fn new(test: &str) -> Self {
        let p = std::env::temp_dir().join(format!("strider-bench-{test}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&p);
        std::fs::create_dir_all(&p).expect("create temp dir");
        TempDir(p)
    }
}
impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// Writes an executable `/bin/sh` stand-in for Python: `$1` is the script, `$2` `--probe` or the
/// manifest, whose model lines `{"file":…,"gap":…,"id":…,"strider_objective":…}` are one per
/// line; `body` answers each line (`$id`, `$j` set).
fn stand_in(dir: &Path, name: &str, body: &str) -> PathBuf {
    use std::os::unix::fs::PermissionsExt;
    let text = format!(
        "#!/bin/sh\n{VERSION}\n[ \"$2\" = --probe ] && exit 0\n\
         test -f \"$1\" || {{ echo 'no script' >&2; exit 9; }}\n\
         grep '\"id\"' \"$2\" | while IFS= read -r line; do\n\
         id=$(printf '%s' \"$line\" | sed 's/.*\"id\": *\"\\([^\"]*\\)\".*/\\1/')\n\
         j=$(printf '%s' \"$line\" | sed 's/.*\"strider_objective\": *\\([-0-9.eE+]*\\).*/\\1/')\n\
         {body}\ndone\n"
    );
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write stand-in");
    std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o755)).expect("chmod");
    path
}

/// `strider bench --quick --runs 1 --only "flat N_f=8" --compare scip` with `python`.
fn bench(python: &Path, scip_dir: &Path) -> Output {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    Command::new(BIN)
        .args(["bench", "--quick", "--runs", "1", "--only", "flat N_f=8"])
        .arg("--dir")
        .arg(root.join("scenarios"))
        .args(["--compare", "scip", "--scip-python"])
        .arg(python)
        .arg("--scip-dir")
        .arg(scip_dir)
        .output()
        .expect("run strider")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// The comparison table's data lines (after its header), split into columns.
fn comparison_rows(stdout: &str) -> Vec<Vec<String>> {
    let lines: Vec<&str> = stdout.lines().collect();
    let start = lines
        .iter()
        .position(|l| l.starts_with("stage 1 next to SCIP 0.0.0 (pyscipopt stand-in)"))
        .unwrap_or_else(|| panic!("no comparison table in\n{stdout}"));
    lines[start + 2..]
        .iter()
        .take_while(|l| !l.is_empty())
        .map(|l| l.split_whitespace().map(str::to_string).collect())
        .collect()
}

#[test]
fn every_row_shows_both_times_the_ratio_and_agreement() {
    let tmp = TempDir::new("agree");
    let python = stand_in(
        &tmp.0,
        "python",
        r#"echo "{\"id\": \"$id\", \"status\": \"optimal\", \"objective\": $j, \"bound\": $j, \"nodes\": 1, \"seconds\": 0.5}""#,
    );
    let scip_dir = tmp.0.join("models");
    let out = bench(&python, &scip_dir);
    let stdout = text(&out.stdout);
    assert!(out.status.success(), "{stdout}\n{}", text(&out.stderr));
    let rows = comparison_rows(&stdout);
    // flat N_f=8: outer approximation and branch-and-bound on Clarabel and on LP relaxations,
    // patterns and matrix, one plan each.
    assert_eq!(rows.len(), 6, "{stdout}");
    for r in &rows {
        // flat N_f=8 <backend> <formulation> plan strider-s SCIP-s ratio J J agree status
        let n = r.len();
        let (ours, theirs): (f64, f64) = (r[n - 7].parse().unwrap(), r[n - 6].parse().unwrap());
        assert_eq!(theirs, 0.5);
        let ratio: f64 = r[n - 5].trim_end_matches('x').parse().unwrap();
        // strider's seconds are printed to 3 decimals, the ratio to 2.
        let (lo, hi) = (0.5 / (ours + 5e-4), 0.5 / (ours - 5e-4).max(1e-9));
        assert!(lo - 0.005 <= ratio && ratio <= hi + 0.005, "{r:?}");
        assert_eq!(r[n - 4], r[n - 3], "SCIP's J is strider's: {r:?}");
        assert_eq!(&r[n - 2..], ["yes", "optimal"]);
    }
    // Both backends solve the same plan-0 model per formulation: two files, not four.
    let manifest: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(scip_dir.join("manifest.json")).expect("manifest"),
    )
    .expect("manifest is JSON");
    assert_eq!(manifest["time_limit"], 30.0);
    assert_eq!(
        (manifest["threads"].clone(), manifest["repeats"].clone()),
        (1.into(), 1.into())
    );
    let models = manifest["models"].as_array().expect("models");
    assert_eq!(models.len(), 2);
    assert!(std::fs::read_to_string(scip_dir.join("scip.jsonl"))
        .expect("scip.jsonl")
        .contains("\"id\":\"m1\""));
    // The exported file is the model strider solved: solving it again finds the same optimum.
    for m in models {
        assert_eq!(m["gap"], 1e-4, "flat.json's contact.mip_gap default");
        let file = scip_dir.join(m["file"].as_str().expect("file"));
        let solved = Command::new(BIN)
            .arg("solve")
            .arg(&file)
            .args(["--backend", "outer-approximation"])
            .output()
            .expect("strider solve");
        let s = text(&solved.stdout);
        let j: f64 = s
            .lines()
            .find_map(|l| l.strip_prefix("objective"))
            .and_then(|v| v.trim().parse().ok())
            .unwrap_or_else(|| panic!("no objective in\n{s}"));
        let ours = m["strider_objective"].as_f64().expect("objective");
        assert!(
            (j - ours).abs() <= 1e-4 * ours.abs(),
            "{file:?}: {j} vs {ours}"
        );
    }
}

#[test]
fn disagreement_and_scip_errors_are_shown_per_row() {
    let tmp = TempDir::new("disagree");
    let python = stand_in(
        &tmp.0,
        "python",
        r#"if [ "$id" = m0 ]; then echo "{\"id\": \"m0\", \"status\": \"gaplimit\", \"objective\": -1.0, \"nodes\": 7, \"seconds\": 2.0}"; else echo "{\"id\": \"$id\", \"error\": \"OSError: unreadable\"}"; fi"#,
    );
    let out = bench(&python, &tmp.0.join("models"));
    let stdout = text(&out.stdout);
    assert!(out.status.success(), "{stdout}\n{}", text(&out.stderr));
    let rows = comparison_rows(&stdout);
    assert_eq!(rows.len(), 6, "{stdout}");
    // m0 is the patterns model (first solved), m1 the matrix one; the three backends share them.
    for r in &rows {
        let n = r.len();
        if r[3] == "patterns" {
            assert_eq!(r[n - 6], "2.000", "{r:?}");
            assert_eq!(&r[n - 3..], ["-1.0000", "NO", "gaplimit"], "{r:?}");
        } else {
            assert_eq!(r[3], "matrix");
            assert_eq!(
                &r[n - 5..],
                ["-", "-", "error:", "OSError:", "unreadable"],
                "{r:?}"
            );
        }
    }
}

#[test]
fn a_missing_interpreter_names_make_scip_env_before_timing() {
    let tmp = TempDir::new("missing");
    let out = bench(&tmp.0.join("no-such-python"), &tmp.0.join("models"));
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("make scip-env"), "{stderr}");
    assert!(stderr.contains("no-such-python"), "{stderr}");
    assert!(
        !text(&out.stdout).contains("stage 1"),
        "no bench ran: {}",
        text(&out.stdout)
    );
}

#[test]
fn an_interpreter_without_pyscipopt_names_make_scip_env() {
    use std::os::unix::fs::PermissionsExt;
    let tmp = TempDir::new("nopyscipopt");
    // What scripts/scip_bench.py prints and returns when `import pyscipopt` fails.
    let python = tmp.0.join("python");
    std::fs::write(
        &python,
        "#!/bin/sh\necho '{\"error\": \"pyscipopt cannot be imported by /x/python: No module named pyscipopt\"}'\nexit 3\n",
    )
    .expect("write");
    std::fs::set_permissions(&python, std::fs::Permissions::from_mode(0o755)).expect("chmod");
    let out = bench(&python, &tmp.0.join("models"));
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("make scip-env"), "{stderr}");
    assert!(stderr.contains("No module named pyscipopt"), "{stderr}");
    assert!(!text(&out.stdout).contains("stage 1"));
}
