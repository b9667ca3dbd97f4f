//! Corpus replay: every committed fuzz input (`fuzz/seeds/<target>/`, the minimised
//! `fuzz/corpus/<target>/` and the fixed crash inputs
//! in `fuzz/regressions/<target>/`) is run through the same harness function as its cargo-fuzz
//! target, without libFuzzer, so `make test` catches a regression of any crash found and fixed.
//! A panic in the harness (the reader panicked, or one of its contract checks failed) fails the
//! test and names the file.

#[path = "../fuzz/src/lib.rs"]
#[allow(dead_code)]
mod harness;

use std::path::{Path, PathBuf};

/// The files of `fuzz/<kind>/<target>/`, sorted (an absent directory has none).
fn inputs(kind: &str, target: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz")
        .join(kind)
        .join(target);
    let Ok(entries) = std::fs::read_dir(&dir) else {
        return Vec::new();
    };
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file())
        .collect();
    files.sort();
    files
}

/// Replays seeds, corpus and regressions of `target`; returns (seed and corpus files,
/// regression files).
fn replay(target: &str, run: fn(&[u8])) -> (usize, usize) {
    let mut counts = (0, 0);
    for kind in ["seeds", "corpus", "regressions"] {
        let count = if kind == "regressions" {
            &mut counts.1
        } else {
            &mut counts.0
        };
        for path in inputs(kind, target) {
            let data = std::fs::read(&path)
                .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
            eprintln!("{target}: {}", path.display());
            run(&data);
            *count += 1;
        }
    }
    eprintln!(
        "{target}: {} seed/corpus and {} regression inputs replayed",
        counts.0, counts.1
    );
    counts
}

#[test]
fn scenario_loader_corpus() {
    let (corpus, _) = replay("scenario_loader", harness::scenario_loader);
    // The corpus is seeded with the four library scenarios at least.
    assert!(corpus >= 4, "scenario_loader corpus has {corpus} files");
}

#[test]
fn plan_checker_corpus() {
    let (corpus, _) = replay("plan_checker", harness::plan_checker);
    assert!(corpus >= 1, "plan_checker corpus has {corpus} files");
}

#[test]
fn mps_reader_corpus() {
    let (corpus, _) = replay("mps_reader", harness::mps_reader);
    assert!(corpus >= 1, "mps_reader corpus has {corpus} files");
}

/// The seeds themselves are real, valid inputs: the library scenarios load, the seeded plan
/// validates against fuzz/check_scenario.json with no violation, and the exported MPS model reads back with
/// its size (51 columns, 95 rows in the file; `strider export scenarios/flat.json --steps 4`
/// reports 81 declared constraints, some of them lowered to several rows).
#[test]
fn lp_reader_corpus() {
    let (corpus, _) = replay("lp_reader", harness::lp_reader);
    assert!(corpus >= 1, "no lp_reader seeds");
}

#[test]
fn cbf_reader_corpus() {
    let (corpus, _) = replay("cbf_reader", harness::cbf_reader);
    assert!(corpus >= 1, "no cbf_reader seeds");
}

#[test]
fn seeds_are_valid_inputs() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for name in ["flat", "steps", "blocks", "tilted"] {
        let text = std::fs::read_to_string(root.join(format!("scenarios/{name}.json")))
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        planner::scenario::Scenario::from_json_str(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
    let scenario = planner::scenario::Scenario::from_json_str(harness::CHECK_SCENARIO)
        .unwrap_or_else(|e| panic!("check_scenario.json: {e}"));
    let plan_text = std::fs::read(root.join("fuzz/seeds/plan_checker/flat_check.json"))
        .unwrap_or_else(|e| panic!("seed plan: {e}"));
    let plan: planner::Plan =
        serde_json::from_slice(&plan_text).unwrap_or_else(|e| panic!("seed plan: {e}"));
    assert_eq!(plan.validate(&scenario), Vec::<String>::new());
    assert_eq!(plan.footsteps.len(), 8);
    let mps = std::fs::read_to_string(root.join("fuzz/seeds/mps_reader/flat4.mps"))
        .unwrap_or_else(|e| panic!("seed mps: {e}"));
    let form = modeling::format::mps::read_mps(&mps).unwrap_or_else(|e| panic!("seed mps: {e}"));
    assert_eq!((form.num_cols(), form.num_rows()), (51, 95));
}
