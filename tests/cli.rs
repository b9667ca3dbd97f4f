//! Integration tests of the `strider` binary (issue 6): every command run as a process, with its
//! exit code (0 ok, 2 bad input, 1 no plan / failed check), its messages and the files it writes.
//!
//! - `plan` on every scenario of `scenarios/` writes `plan.json` and the five SVGs, and `check`
//!   accepts the result; the two stage-1 backends agree on flat;
//! - `plan.json` has every field of `docs/PLAN_FORMAT.md`;
//! - malformed scenarios (fixtures in `tests/fixtures/`, and one-field edits of `flat.json`
//!   generated here) give exit code 2 and a message naming the field;
//! - `check` rejects tampered and malformed plans; `export`, `scenarios`, `--help`; an infeasible
//!   scenario names the stage and gives a hint.
//!
//! Each full planning run happens once per process (`OnceLock`) and is shared by the tests that
//! read its output. Everything is written under `std::env::temp_dir()` in directories named after
//! the test and the process id, and removed afterwards. Run with
//! `cargo test --release --test integration cli:: -- --skip _cli::` (the filter is a substring).

use serde_json::{json, Value};
use std::ffi::OsStr;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;
use std::time::Instant;

const BIN: &str = env!("CARGO_BIN_EXE_strider");

/// The five plots `strider plan` writes next to `plan.json`.
const SVGS: [&str; 5] = [
    "phases.svg",
    "footsteps.svg",
    "com.svg",
    "margin.svg",
    "momentum.svg",
];

/// The public scenarios.
const SCENARIOS: [&str; 4] = ["flat", "steps", "blocks", "tilted"];

// ---------------------------------------------------------------------------------------------
// Helpers: paths, temporary directories, running the binary
// ---------------------------------------------------------------------------------------------

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn scenario_path(name: &str) -> PathBuf {
    root().join("scenarios").join(format!("{name}.json"))
}

fn fixture(name: &str) -> PathBuf {
    root().join("tests").join("fixtures").join(name)
}

fn scenario_value(name: &str) -> Value {
    let text = std::fs::read_to_string(scenario_path(name)).expect("read scenario");
    serde_json::from_str(&text).expect("scenario is JSON")
}

/// A temporary directory `strider-cli-<test>-<pid>`, removed on drop.
struct Tmp(PathBuf);

impl Tmp {
    fn new(test: &str) -> Tmp {
        let dir = std::env::temp_dir().join(format!("strider-cli-{test}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("create temp dir");
        Tmp(dir)
    }

    fn join(&self, name: &str) -> PathBuf {
        self.0.join(name)
    }

    /// Writes `text` to `name` inside the directory and returns its path.
    fn write(&self, name: &str, text: &str) -> PathBuf {
        let p = self.join(name);
        std::fs::write(&p, text).expect("write temp file");
        p
    }

    fn write_json(&self, name: &str, v: &Value) -> PathBuf {
        self.write(name, &serde_json::to_string_pretty(v).expect("serialise"))
    }
}

impl Drop for Tmp {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// One finished `strider` process.
struct Run {
    args: Vec<String>,
    code: Option<i32>,
    stdout: String,
    stderr: String,
    seconds: f64,
}

impl Run {
    /// The command line and everything it printed, for assertion messages.
    fn describe(&self) -> String {
        format!(
            "`strider {}`\nexit code: {:?} ({:.2} s)\n--- stdout ---\n{}\n--- stderr ---\n{}",
            self.args.join(" "),
            self.code,
            self.seconds,
            tail(&self.stdout, 3000),
            tail(&self.stderr, 3000)
        )
    }

    /// stdout and stderr together.
    fn output(&self) -> String {
        format!("{}\n{}", self.stdout, self.stderr)
    }

    fn panicked(&self) -> bool {
        self.code == Some(101) || self.stderr.contains("panicked")
    }

    /// Asserts the exit code (and that nothing panicked).
    fn expect_code(&self, code: i32) -> &Run {
        assert!(!self.panicked(), "the CLI panicked:\n{}", self.describe());
        assert_eq!(
            self.code,
            Some(code),
            "expected exit code {code}:\n{}",
            self.describe()
        );
        self
    }

    /// Asserts that stderr contains every needle.
    fn stderr_has(&self, needles: &[&str]) -> &Run {
        for n in needles {
            assert!(
                self.stderr.contains(n),
                "stderr should contain {n:?}:\n{}",
                self.describe()
            );
        }
        self
    }

    /// Asserts that stdout or stderr contains every needle.
    fn output_has(&self, needles: &[&str]) -> &Run {
        let all = self.output();
        for n in needles {
            assert!(
                all.contains(n),
                "the output should contain {n:?}:\n{}",
                self.describe()
            );
        }
        self
    }
}

fn tail(s: &str, max: usize) -> &str {
    if s.len() <= max {
        return s;
    }
    let mut start = s.len() - max;
    while !s.is_char_boundary(start) {
        start += 1;
    }
    &s[start..]
}

/// Runs `strider ARGS` in the workspace root.
fn strider<I, S>(args: I) -> Run
where
    I: IntoIterator<Item = S>,
    S: AsRef<OsStr>,
{
    let args: Vec<std::ffi::OsString> = args.into_iter().map(|a| a.as_ref().to_owned()).collect();
    let t0 = Instant::now();
    let out = Command::new(BIN)
        .args(&args)
        .current_dir(root())
        .env("RUST_BACKTRACE", "0")
        .stdin(Stdio::null())
        .output()
        .expect("run strider");
    Run {
        args: args
            .iter()
            .map(|a| a.to_string_lossy().into_owned())
            .collect(),
        code: out.status.code(),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        seconds: t0.elapsed().as_secs_f64(),
    }
}

// ---------------------------------------------------------------------------------------------
// Shared planning runs
// ---------------------------------------------------------------------------------------------

/// A `strider plan` run, what it wrote, and `strider check` on the result.
struct Planned {
    plan: Run,
    /// `plan.json` as written, if it was.
    plan_json: Option<String>,
    /// For each of [`SVGS`]: its size, or what is wrong with it.
    svgs: Vec<(&'static str, Result<usize, String>)>,
    /// `strider check SCENARIO plan.json`, if plan.json was written.
    check: Option<Run>,
}

impl Planned {
    fn plan_value(&self) -> Value {
        let text = self
            .plan_json
            .as_deref()
            .unwrap_or_else(|| panic!("plan.json was not written:\n{}", self.plan.describe()));
        serde_json::from_str(text).expect("plan.json is JSON")
    }
}

fn svg_status(path: &Path) -> Result<usize, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let t = text.trim();
    if !t.starts_with("<svg") && !t.starts_with("<?xml") {
        return Err(format!("{}: does not start with <svg", path.display()));
    }
    if !t.contains("<svg") || !t.ends_with("</svg>") {
        return Err(format!("{}: not a complete SVG document", path.display()));
    }
    // Something is drawn: at least a few shapes besides the frame.
    let shapes = [
        "<path",
        "<polyline",
        "<line",
        "<rect",
        "<circle",
        "<polygon",
    ]
    .iter()
    .map(|s| t.matches(s).count())
    .sum::<usize>();
    if shapes < 5 {
        return Err(format!("{}: only {shapes} shapes", path.display()));
    }
    Ok(text.len())
}

/// Plans `scenario` with `extra` arguments into a fresh temporary directory, checks the plan,
/// keeps the outputs in memory and removes the directory.
fn plan_and_check(label: &str, scenario: &Path, extra: &[&str]) -> Planned {
    let tmp = Tmp::new(label);
    let out = tmp.join("out");
    let mut args: Vec<&OsStr> = vec![
        OsStr::new("plan"),
        scenario.as_os_str(),
        OsStr::new("--out"),
        out.as_os_str(),
    ];
    args.extend(extra.iter().map(OsStr::new));
    let plan = strider(&args);
    eprintln!(
        "[{label}] strider plan {}: exit {:?} in {:.2} s",
        extra.join(" "),
        plan.code,
        plan.seconds
    );
    let plan_file = out.join("plan.json");
    let plan_json = std::fs::read_to_string(&plan_file).ok();
    let svgs = SVGS
        .iter()
        .map(|name| (*name, svg_status(&out.join(name))))
        .collect();
    let check = plan_json.as_ref().map(|_| {
        let c = strider([
            OsStr::new("check"),
            scenario.as_os_str(),
            plan_file.as_os_str(),
        ]);
        eprintln!(
            "[{label}] strider check: exit {:?} in {:.2} s",
            c.code, c.seconds
        );
        c
    });
    Planned {
        plan,
        plan_json,
        svgs,
        check,
    }
}

/// The full default run of a public scenario, shared by every test that reads it.
fn planned(name: &str) -> &'static Planned {
    static FLAT: OnceLock<Planned> = OnceLock::new();
    static STEPS: OnceLock<Planned> = OnceLock::new();
    static BLOCKS: OnceLock<Planned> = OnceLock::new();
    static TILTED: OnceLock<Planned> = OnceLock::new();
    let cell = match name {
        "flat" => &FLAT,
        "steps" => &STEPS,
        "blocks" => &BLOCKS,
        "tilted" => &TILTED,
        other => panic!("no shared run for {other}"),
    };
    cell.get_or_init(|| plan_and_check(&format!("plan-{name}"), &scenario_path(name), &[]))
}

// ---------------------------------------------------------------------------------------------
// 1. `strider plan` on every scenario; `strider check` accepts the result
// ---------------------------------------------------------------------------------------------

fn assert_plan_succeeds(name: &str) {
    let p = planned(name);
    p.plan.expect_code(0);
    assert!(
        p.plan_json.is_some(),
        "plan.json missing:\n{}",
        p.plan.describe()
    );
    for (svg, status) in &p.svgs {
        if let Err(e) = status {
            panic!("{name}: {svg}: {e}\n{}", p.plan.describe());
        }
    }
    // The summary names every file it wrote.
    p.plan.output_has(&["plan.json", "plan.html"]);
    for svg in SVGS {
        p.plan.output_has(&[svg]);
    }
    // Progress on stderr names the stage-1 plans.
    p.plan.stderr_has(&["contact plan 1/"]);
    // As many footsteps and contact solves as the horizon asks for.
    let s = scenario_value(name);
    let steps = s["horizon"]["steps"].as_u64().unwrap() as usize;
    let plans = s["horizon"]["plans"].as_u64().unwrap_or(1) as usize;
    let v = p.plan_value();
    let legs = v["robot"]["legs"].as_array().map_or(0, Vec::len);
    assert_eq!(
        v["footsteps"].as_array().map(Vec::len),
        Some(legs + steps * plans),
        "{name}: footsteps = initial stance + steps × plans"
    );
    assert_eq!(
        v["contact_solves"].as_array().map(Vec::len),
        Some(plans),
        "{name}: one contact solve per receding plan"
    );
}

fn assert_check_accepts(name: &str) {
    let p = planned(name);
    p.plan.expect_code(0);
    let c = p.check.as_ref().expect("check ran");
    c.expect_code(0).output_has(&["valid"]);
}

/// The tests below cover every file of `scenarios/`: a new scenario needs its own test here.
#[test]
fn every_library_scenario_is_covered() {
    let mut found: Vec<String> = std::fs::read_dir(root().join("scenarios"))
        .expect("scenarios/")
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    found.sort();
    let mut known: Vec<String> = SCENARIOS.iter().map(|s| s.to_string()).collect();
    known.sort();
    assert_eq!(
        found, known,
        "scenarios/ changed: update SCENARIOS and the per-scenario tests"
    );
}

#[test]
fn plan_flat_writes_plan_and_svgs() {
    assert_plan_succeeds("flat");
}

#[test]
fn plan_steps_writes_plan_and_svgs() {
    assert_plan_succeeds("steps");
}

#[test]
fn plan_blocks_writes_plan_and_svgs() {
    assert_plan_succeeds("blocks");
}

#[test]
fn plan_tilted_writes_plan_and_svgs() {
    assert_plan_succeeds("tilted");
}

#[test]
fn check_accepts_plan_of_flat() {
    assert_check_accepts("flat");
}

#[test]
fn check_accepts_plan_of_steps() {
    assert_check_accepts("steps");
}

#[test]
fn check_accepts_plan_of_blocks() {
    assert_check_accepts("blocks");
}

#[test]
fn check_accepts_plan_of_tilted() {
    assert_check_accepts("tilted");
}

/// The default stage-1 backend (`auto`: LP/NLP branch-and-bound on a model without region
/// binaries) and branch-and-bound on Clarabel reach the same optimum on flat with 8 steps.
#[test]
fn backends_agree_on_flat_8_steps() {
    let flat = scenario_path("flat");
    let default = plan_and_check("backends-default", &flat, &["--steps", "8"]);
    let bnb = plan_and_check(
        "backends-bnb",
        &flat,
        &["--steps", "8", "--backend", "branch-and-bound"],
    );
    for p in [&default, &bnb] {
        p.plan.expect_code(0);
        p.check.as_ref().expect("check ran").expect_code(0);
    }
    let (a, b) = (default.plan_value(), bnb.plan_value());
    assert_eq!(a["contact_solves"][0]["backend"], "lp-branch-and-bound");
    assert_eq!(b["contact_solves"][0]["backend"], "branch-and-bound");
    let sa = a["contact_solves"].as_array().unwrap();
    let sb = b["contact_solves"].as_array().unwrap();
    assert_eq!(sa.len(), 1);
    assert_eq!(sb.len(), 1);
    for (x, y) in sa.iter().zip(sb) {
        let (ox, oy) = (
            x["objective"].as_f64().unwrap(),
            y["objective"].as_f64().unwrap(),
        );
        assert!(
            (ox - oy).abs() <= 1e-4 * ox.abs().max(oy.abs()).max(1.0),
            "stage-1 objectives differ: auto (lp-branch-and-bound) {ox}, branch-and-bound {oy}"
        );
        assert_eq!(x["status"], "optimal");
        assert_eq!(y["status"], "optimal");
    }
    // Both trot on flat ground (FORMULATION.md §10): 4 phases of diagonal pairs.
    for v in [&a, &b] {
        let phases: Vec<Vec<&str>> = v["phases"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| {
                p["swing"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|l| l.as_str().unwrap())
                    .collect()
            })
            .collect();
        assert_eq!(phases.len(), 4, "{phases:?}");
        assert!(phases.iter().all(|p| p.len() == 2), "{phases:?}");
    }
}

// ---------------------------------------------------------------------------------------------
// 2. plan.json has every field of PLAN_FORMAT.md
// ---------------------------------------------------------------------------------------------

/// Walks a JSON value by path and collects every deviation from the plan format.
struct Walker {
    errors: Vec<String>,
}

impl Walker {
    fn err(&mut self, path: &str, msg: impl std::fmt::Display) {
        if self.errors.len() < 50 {
            self.errors.push(format!("{path}: {msg}"));
        }
    }

    fn get<'a>(&mut self, v: &'a Value, path: &str, key: &str) -> Option<&'a Value> {
        match v.get(key) {
            Some(x) => Some(x),
            None => {
                self.err(&format!("{path}.{key}"), "missing");
                None
            }
        }
    }

    fn number(&mut self, v: &Value, path: &str, key: &str) -> Option<f64> {
        let x = self.get(v, path, key)?;
        match x.as_f64() {
            Some(f) if f.is_finite() => Some(f),
            _ => {
                self.err(
                    &format!("{path}.{key}"),
                    format!("not a finite number: {x}"),
                );
                None
            }
        }
    }

    fn uint(&mut self, v: &Value, path: &str, key: &str) -> Option<u64> {
        let x = self.get(v, path, key)?;
        let r = x.as_u64();
        if r.is_none() {
            self.err(
                &format!("{path}.{key}"),
                format!("not a non-negative integer: {x}"),
            );
        }
        r
    }

    fn string<'a>(&mut self, v: &'a Value, path: &str, key: &str) -> Option<&'a str> {
        let x = self.get(v, path, key)?;
        let r = x.as_str();
        if r.is_none() {
            self.err(&format!("{path}.{key}"), format!("not a string: {x}"));
        }
        r
    }

    fn array<'a>(&mut self, v: &'a Value, path: &str, key: &str) -> &'a [Value] {
        match self.get(v, path, key) {
            Some(Value::Array(a)) => a,
            Some(x) => {
                self.err(&format!("{path}.{key}"), format!("not an array: {x}"));
                &[]
            }
            None => &[],
        }
    }

    /// `[x, y, z]` of finite numbers.
    fn vec3_value(&mut self, x: &Value, path: &str) -> Option<[f64; 3]> {
        let ok = x.as_array().filter(|a| a.len() == 3).and_then(|a| {
            let v: Vec<f64> = a
                .iter()
                .filter_map(Value::as_f64)
                .filter(|f| f.is_finite())
                .collect();
            (v.len() == 3).then(|| [v[0], v[1], v[2]])
        });
        if ok.is_none() {
            self.err(path, format!("not 3 finite numbers: {x}"));
        }
        ok
    }

    fn vec3(&mut self, v: &Value, path: &str, key: &str) -> Option<[f64; 3]> {
        let x = self.get(v, path, key)?;
        self.vec3_value(x, &format!("{path}.{key}"))
    }

    fn samples(&mut self, mp: &Value, path: &str, legs: &[String]) {
        let samples = self.array(mp, path, "samples");
        if samples.is_empty() {
            self.err(&format!("{path}.samples"), "empty");
        }
        let mut last_t = f64::NEG_INFINITY;
        for (k, s) in samples.iter().enumerate() {
            let sp = format!("{path}.samples[{k}]");
            if let Some(t) = self.number(s, &sp, "t") {
                if t <= last_t {
                    self.err(&format!("{sp}.t"), format!("{t} does not increase"));
                }
                last_t = t;
            }
            for key in [
                "com",
                "com_velocity",
                "com_acceleration",
                "angular_momentum",
                "angular_momentum_rate",
            ] {
                self.vec3(s, &sp, key);
            }
            let contacts = self.array(s, &sp, "contacts");
            if contacts.is_empty() {
                self.err(&format!("{sp}.contacts"), "no stance feet");
            }
            for (c, contact) in contacts.iter().enumerate() {
                let cp = format!("{sp}.contacts[{c}]");
                if let Some(leg) = self.string(contact, &cp, "leg") {
                    if !legs.iter().any(|l| l == leg) {
                        self.err(&format!("{cp}.leg"), format!("unknown leg {leg:?}"));
                    }
                }
                self.vec3(contact, &cp, "position");
                if let Some(n) = self.vec3(contact, &cp, "normal") {
                    let norm = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
                    if (norm - 1.0).abs() > 1e-6 || n[2] <= 0.0 {
                        self.err(
                            &format!("{cp}.normal"),
                            format!("{n:?} is not an upward unit"),
                        );
                    }
                }
            }
            self.number(s, &sp, "cwc_margin");
        }
    }
}

/// Every deviation of `plan` from PLAN_FORMAT.md, given the scenario it was planned from.
fn plan_format_errors(plan: &Value, scenario: &Value) -> Vec<String> {
    let mut w = Walker { errors: Vec::new() };
    let p = "plan";
    if plan.get("format") != Some(&json!("strider-plan/1")) {
        w.err("plan.format", format!("{:?}", plan.get("format")));
    }
    if plan.get("scenario") != scenario.get("name") {
        w.err(
            "plan.scenario",
            format!("{:?} vs {:?}", plan.get("scenario"), scenario.get("name")),
        );
    }
    // robot
    let mut legs: Vec<String> = Vec::new();
    if let Some(robot) = w.get(plan, p, "robot") {
        w.string(robot, "plan.robot", "name");
        for (i, l) in w.array(robot, "plan.robot", "legs").iter().enumerate() {
            match l.as_str() {
                Some(s) => legs.push(s.to_owned()),
                None => w.err(&format!("plan.robot.legs[{i}]"), "not a string"),
            }
        }
        if legs.is_empty() {
            w.err("plan.robot.legs", "empty");
        }
        if let Some(m) = w.number(robot, "plan.robot", "mass") {
            if m <= 0.0 {
                w.err("plan.robot.mass", m);
            }
        }
    }
    if let Some(mu) = w.number(plan, p, "friction") {
        if Some(mu) != scenario["friction"].as_f64() {
            w.err("plan.friction", format!("{mu} vs the scenario's"));
        }
    }
    if let Some(e) = w.uint(plan, p, "friction_edges") {
        let expected = scenario["friction_edges"].as_u64().unwrap_or(4);
        if e != expected {
            w.err("plan.friction_edges", format!("{e}, expected {expected}"));
        }
    }
    // regions
    let scenario_regions = scenario["regions"].as_array().cloned().unwrap_or_default();
    let regions = w.array(plan, p, "regions");
    if regions.len() != scenario_regions.len() {
        w.err(
            "plan.regions",
            format!(
                "{} regions, scenario has {}",
                regions.len(),
                scenario_regions.len()
            ),
        );
    }
    let mut region_names: Vec<String> = Vec::new();
    for (i, r) in regions.iter().enumerate() {
        let rp = format!("plan.regions[{i}]");
        if let Some(n) = w.string(r, &rp, "name") {
            region_names.push(n.to_owned());
            if scenario_regions.get(i).and_then(|s| s["name"].as_str()) != Some(n) {
                w.err(&format!("{rp}.name"), format!("{n:?} not the scenario's"));
            }
        }
        let vertices = w.array(r, &rp, "vertices");
        if vertices.len() < 3 {
            w.err(&format!("{rp}.vertices"), "fewer than 3");
        }
        for (k, v) in vertices.iter().enumerate() {
            w.vec3_value(v, &format!("{rp}.vertices[{k}]"));
        }
        if let Some(n) = w.vec3(r, &rp, "normal") {
            let norm = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            if (norm - 1.0).abs() > 1e-6 || n[2] <= 0.0 {
                w.err(
                    &format!("{rp}.normal"),
                    format!("{n:?} is not an upward unit"),
                );
            }
        }
    }
    // phases
    let phases = w.array(plan, p, "phases");
    if phases.is_empty() {
        w.err("plan.phases", "empty");
    }
    for (k, ph) in phases.iter().enumerate() {
        let pp = format!("plan.phases[{k}]");
        if let Some(i) = w.uint(ph, &pp, "index") {
            if i != k as u64 + 1 {
                w.err(&format!("{pp}.index"), format!("{i}, expected {}", k + 1));
            }
        }
        let swing = w.array(ph, &pp, "swing");
        if swing.is_empty() {
            w.err(&format!("{pp}.swing"), "no legs");
        }
        for (j, l) in swing.iter().enumerate() {
            if !l.as_str().is_some_and(|s| legs.iter().any(|x| x == s)) {
                w.err(&format!("{pp}.swing[{j}]"), format!("unknown leg {l}"));
            }
        }
    }
    // footsteps: initial stance first (phase 0), then planned steps (phase >= 1)
    let footsteps = w.array(plan, p, "footsteps");
    let n = legs.len().max(1);
    if footsteps.len() < n {
        w.err("plan.footsteps", format!("{} entries", footsteps.len()));
    }
    for (k, f) in footsteps.iter().enumerate() {
        let fp = format!("plan.footsteps[{k}]");
        if let Some(i) = w.uint(f, &fp, "index") {
            if i != k as u64 {
                w.err(&format!("{fp}.index"), format!("{i}, expected {k}"));
            }
        }
        if let Some(leg) = w.string(f, &fp, "leg") {
            if legs.get(k % n).map(String::as_str) != Some(leg) {
                w.err(
                    &format!("{fp}.leg"),
                    format!("{leg:?} out of the leg order"),
                );
            }
        }
        w.vec3(f, &fp, "position");
        w.number(f, &fp, "yaw");
        if let Some(r) = w.string(f, &fp, "region") {
            if !region_names.iter().any(|x| x == r) {
                w.err(&format!("{fp}.region"), format!("unknown region {r:?}"));
            }
        }
        if let Some(ph) = w.uint(f, &fp, "phase") {
            if k < n && ph != 0 {
                w.err(
                    &format!("{fp}.phase"),
                    format!("{ph}: initial stance must be 0"),
                );
            }
            if k >= n && (ph == 0 || ph > phases.len() as u64) {
                w.err(
                    &format!("{fp}.phase"),
                    format!("{ph} not in 1..={}", phases.len()),
                );
            }
        }
    }
    // contact_solves
    let solves = w.array(plan, p, "contact_solves");
    if solves.is_empty() {
        w.err("plan.contact_solves", "empty");
    }
    for (k, s) in solves.iter().enumerate() {
        let sp = format!("plan.contact_solves[{k}]");
        if let Some(i) = w.uint(s, &sp, "plan") {
            if i != k as u64 {
                w.err(&format!("{sp}.plan"), format!("{i}, expected {k}"));
            }
        }
        w.string(s, &sp, "backend");
        w.string(s, &sp, "status");
        let obj = w.number(s, &sp, "objective");
        let bound = w.number(s, &sp, "best_bound");
        if let (Some(o), Some(b)) = (obj, bound) {
            if b > o + 1e-6 * o.abs().max(1.0) {
                w.err(
                    &format!("{sp}.best_bound"),
                    format!("{b} above the objective {o}"),
                );
            }
        }
        if let Some(g) = w.number(s, &sp, "gap") {
            if g < 0.0 {
                w.err(&format!("{sp}.gap"), g);
            }
        }
        if let Some(t) = w.number(s, &sp, "seconds") {
            if t < 0.0 {
                w.err(&format!("{sp}.seconds"), t);
            }
        }
        w.uint(s, &sp, "nodes");
    }
    // motion and zmp_baseline
    if let Some(m) = w.get(plan, p, "motion") {
        w.number(m, "plan.motion", "seconds");
        w.string(m, "plan.motion", "status");
        w.samples(m, "plan.motion", &legs);
    }
    if let Some(z) = w.get(plan, p, "zmp_baseline") {
        w.number(z, "plan.zmp_baseline", "seconds");
        w.samples(z, "plan.zmp_baseline", &legs);
    }
    w.errors
}

fn assert_plan_format(name: &str) {
    let p = planned(name);
    p.plan.expect_code(0);
    let errors = plan_format_errors(&p.plan_value(), &scenario_value(name));
    assert!(
        errors.is_empty(),
        "{name}: plan.json deviates from PLAN_FORMAT.md:\n{}",
        errors.join("\n")
    );
}

#[test]
fn plan_json_fields_flat() {
    assert_plan_format("flat");
}

#[test]
fn plan_json_fields_steps() {
    assert_plan_format("steps");
}

#[test]
fn plan_json_fields_blocks() {
    assert_plan_format("blocks");
}

#[test]
fn plan_json_fields_tilted() {
    assert_plan_format("tilted");
}

/// The walker itself catches what it should (so a green run means something).
#[test]
fn plan_format_walker_catches_deviations() {
    let scenario = scenario_value("flat");
    let mut plan = planned("flat").plan_value();
    assert!(plan_format_errors(&plan, &scenario).is_empty());
    plan["footsteps"][0]["phase"] = json!(1);
    plan["motion"]["samples"][3]["com"] = json!([0.0, 1.0]);
    plan["contact_solves"][0]
        .as_object_mut()
        .unwrap()
        .remove("nodes");
    plan["zmp_baseline"]["samples"][2]["contacts"][0]["normal"] = json!([0.0, 0.0, "x"]);
    let errors = plan_format_errors(&plan, &scenario).join("\n");
    for needle in [
        "plan.footsteps[0].phase",
        "plan.motion.samples[3].com",
        "plan.contact_solves[0].nodes",
        "plan.zmp_baseline.samples[2].contacts[0].normal",
    ] {
        assert!(errors.contains(needle), "{needle} not reported:\n{errors}");
    }
}

// ---------------------------------------------------------------------------------------------
// 3. Malformed scenarios: exit 2 and a message naming the field
// ---------------------------------------------------------------------------------------------

type Edit = fn(&mut Value);

/// One-field edits of `scenarios/flat.json`: (case, edit, what stderr must contain).
fn malformed_cases() -> Vec<(&'static str, Edit, &'static [&'static str])> {
    fn vertices(v: &mut Value) -> &mut Value {
        &mut v["regions"][0]["vertices"]
    }
    fn remove(v: &mut Value, key: &str) {
        v.as_object_mut().unwrap().remove(key);
    }
    fn case(
        name: &'static str,
        edit: Edit,
        needles: &'static [&'static str],
    ) -> (&'static str, Edit, &'static [&'static str]) {
        (name, edit, needles)
    }
    vec![
        // missing fields
        case(
            "missing_friction",
            |v| remove(v, "friction"),
            &["friction", "missing"],
        ),
        case(
            "missing_start",
            |v| remove(v, "start"),
            &["start", "missing"],
        ),
        case(
            "missing_region_vertices",
            |v| remove(&mut v["regions"][0], "vertices"),
            &["regions[0].vertices", "missing"],
        ),
        case(
            "missing_horizon_steps",
            |v| remove(&mut v["horizon"], "steps"),
            &["horizon.steps", "missing"],
        ),
        // unknown fields
        case(
            "unknown_top_field",
            |v| v["frictoin"] = json!(1.0),
            &["frictoin", "unknown"],
        ),
        case(
            "unknown_region_field",
            |v| v["regions"][0]["colour"] = json!("red"),
            &["regions[0].colour", "unknown"],
        ),
        case(
            "unknown_motion_field",
            |v| v["motion"] = json!({ "dtt": 0.05 }),
            &["motion.dtt"],
        ),
        // wrong types, non-finite numbers
        case(
            "nan_as_string",
            |v| v["friction"] = json!("NaN"),
            &["friction", "NaN"],
        ),
        case(
            "nan_string_in_vertex",
            |v| vertices(v)[1][0] = json!("NaN"),
            &["regions[0].vertices[1][0]"],
        ),
        case(
            "infinity_string_yaw",
            |v| v["start"]["yaw"] = json!("inf"),
            &["start.yaw"],
        ),
        case(
            "null_coordinate",
            |v| v["start"]["position"][0] = Value::Null,
            &["start.position[0]"],
        ),
        case(
            "huge_coordinate",
            |v| vertices(v)[1][0] = json!(1e300),
            &["regions[0].vertices[1][0]"],
        ),
        case(
            "goal_position_length",
            |v| v["goal"]["position"] = json!([3.0]),
            &["goal.position"],
        ),
        case(
            "regions_not_array",
            |v| v["regions"] = json!({}),
            &["regions"],
        ),
        case("empty_name", |v| v["name"] = json!(""), &["name"]),
        case(
            "unknown_robot",
            |v| v["robot"] = json!("spot"),
            &["robot", "spot"],
        ),
        // polygons
        case(
            "non_convex_polygon",
            |v| {
                *vertices(v) = json!([
                    [-2.0, -1.0, 0.0],
                    [8.0, -1.0, 0.0],
                    [0.0, 0.0, 0.0],
                    [8.0, 1.0, 0.0],
                    [-2.0, 1.0, 0.0]
                ])
            },
            &["regions[0].vertices", "convex"],
        ),
        case(
            "clockwise_polygon",
            |v| vertices(v).as_array_mut().unwrap().reverse(),
            &["regions[0].vertices", "clockwise"],
        ),
        case(
            "non_planar_polygon",
            |v| vertices(v)[2][2] = json!(0.1),
            &["regions[0].vertices", "planar"],
        ),
        case(
            "degenerate_polygon",
            |v| *vertices(v) = json!([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]]),
            &["regions[0].vertices"],
        ),
        case(
            "two_vertices",
            |v| vertices(v).as_array_mut().unwrap().truncate(2),
            &["regions[0].vertices"],
        ),
        case(
            "duplicate_region_names",
            |v| {
                let r = v["regions"][0].clone();
                v["regions"].as_array_mut().unwrap().push(r);
            },
            &["regions[1].name", "duplicate"],
        ),
        case("empty_regions", |v| v["regions"] = json!([]), &["regions"]),
        // friction
        case(
            "friction_zero",
            |v| v["friction"] = json!(0.0),
            &["friction", "> 0"],
        ),
        case(
            "friction_negative",
            |v| v["friction"] = json!(-0.5),
            &["friction"],
        ),
        case(
            "region_friction_zero",
            |v| v["regions"][0]["friction"] = json!(0.0),
            &["regions[0].friction"],
        ),
        case(
            "friction_edges_2",
            |v| v["friction_edges"] = json!(2),
            &["friction_edges"],
        ),
        case(
            "friction_edges_fraction",
            |v| v["friction_edges"] = json!(3.5),
            &["friction_edges"],
        ),
        // horizon
        case(
            "steps_not_multiple_of_4",
            |v| v["horizon"]["steps"] = json!(6),
            &["horizon.steps", "multiple"],
        ),
        case(
            "steps_zero",
            |v| v["horizon"]["steps"] = json!(0),
            &["horizon.steps"],
        ),
        case(
            "steps_fraction",
            |v| v["horizon"]["steps"] = json!(4.5),
            &["horizon.steps"],
        ),
        case(
            "plans_zero",
            |v| v["horizon"]["plans"] = json!(0),
            &["horizon.plans"],
        ),
        // start
        case(
            "start_outside_regions",
            |v| v["start"]["position"] = json!([20.0, 0.0]),
            &["start.position", "region"],
        ),
        case(
            "start_foot_outside_regions",
            |v| {
                v["start"]["feet"] = json!({
                    "FL": [20.0, 0.1, 0.0], "FR": [0.1, -0.1, 0.0],
                    "BL": [-0.1, 0.1, 0.0], "BR": [-0.1, -0.1, 0.0]
                })
            },
            &["start.feet.FL", "region"],
        ),
        case(
            "start_foot_off_plane",
            |v| {
                v["start"]["feet"] = json!({
                    "FL": [0.1, 0.1, 0.3], "FR": [0.1, -0.1, 0.0],
                    "BL": [-0.1, 0.1, 0.0], "BR": [-0.1, -0.1, 0.0]
                })
            },
            &["start.feet.FL"],
        ),
        case(
            "unknown_leg_name",
            |v| {
                v["start"]["feet"] = json!({
                    "FL": [0.1, 0.1, 0.0], "FR": [0.1, -0.1, 0.0],
                    "BL": [-0.1, 0.1, 0.0], "XX": [-0.1, -0.1, 0.0]
                })
            },
            &["start.feet.XX", "leg"],
        ),
        case(
            "start_feet_missing_leg",
            |v| {
                v["start"]["feet"] = json!({
                    "FL": [0.1, 0.1, 0.0], "FR": [0.1, -0.1, 0.0], "BL": [-0.1, 0.1, 0.0]
                })
            },
            &["start.feet.BR"],
        ),
        // stage-2 settings
        case(
            "motion_dt_zero",
            |v| v["motion"] = json!({ "dt": 0.0 }),
            &["motion.dt"],
        ),
    ]
}

/// Runs `strider plan` on `file` and asserts exit 2, a message naming `needles`, and no output.
fn expect_rejected(tmp: &Tmp, case: &str, file: &Path, needles: &[&str]) -> Option<String> {
    let out = tmp.join(&format!("out-{case}"));
    let r = strider([
        OsStr::new("plan"),
        file.as_os_str(),
        OsStr::new("--out"),
        out.as_os_str(),
    ]);
    let mut problems = String::new();
    if r.panicked() {
        let _ = write!(problems, " panicked;");
    }
    if r.code != Some(2) {
        let _ = write!(problems, " exit code {:?} (expected 2);", r.code);
    }
    if !r.stderr.starts_with("error: ") {
        let _ = write!(problems, " stderr does not start with `error: `;");
    }
    for n in needles {
        if !r.stderr.contains(n) {
            let _ = write!(problems, " stderr does not contain {n:?};");
        }
    }
    if out.join("plan.json").exists() {
        let _ = write!(problems, " plan.json was written;");
    }
    (!problems.is_empty()).then(|| {
        format!(
            "{case}:{problems}\n    stderr: {}",
            tail(r.stderr.trim(), 400)
        )
    })
}

#[test]
fn malformed_scenarios_exit_2_naming_the_field() {
    let tmp = Tmp::new("malformed-generated");
    let base = scenario_value("flat");
    let cases = malformed_cases();
    assert!(cases.len() >= 12);
    let mut failures = Vec::new();
    for (case, edit, needles) in &cases {
        let mut v = base.clone();
        edit(&mut v);
        assert_ne!(v, base, "{case}: the edit changed nothing");
        let file = tmp.write_json(&format!("{case}.json"), &v);
        failures.extend(expect_rejected(&tmp, case, &file, needles));
    }
    assert!(
        failures.is_empty(),
        "{} of {} malformed scenarios were not rejected properly:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}

/// The edited base itself is valid, so each rejection above is due to its one edit.
#[test]
fn unedited_base_scenario_loads() {
    let tmp = Tmp::new("unedited-base");
    let file = tmp.write_json("flat.json", &scenario_value("flat"));
    let r = strider([
        OsStr::new("export"),
        file.as_os_str(),
        OsStr::new("--stage"),
        OsStr::new("contact"),
        OsStr::new("--format"),
        OsStr::new("text"),
        OsStr::new("-o"),
        tmp.join("model.txt").as_os_str(),
    ]);
    r.expect_code(0);
}

#[test]
fn malformed_fixture_files_exit_2() {
    let tmp = Tmp::new("malformed-fixtures");
    let cases: &[(&str, &[&str])] = &[
        (
            "not_json.json",
            &["not_json.json", "invalid JSON", "line 1"],
        ),
        (
            "truncated.json",
            &["truncated.json", "invalid JSON", "line"],
        ),
        ("nan_literal.json", &["invalid JSON", "line 4"]),
        ("duplicate_key.json", &["duplicate key", "friction"]),
        ("trailing_garbage.json", &["invalid JSON", "trailing"]),
        ("empty.json", &["empty.json", "invalid JSON"]),
        ("top_level_array.json", &["(root)", "object"]),
    ];
    let mut failures = Vec::new();
    for (file, needles) in cases {
        failures.extend(expect_rejected(&tmp, file, &fixture(file), needles));
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn missing_files_exit_2() {
    let tmp = Tmp::new("missing-files");
    let missing = tmp.join("no-such-scenario.json");
    let flat = scenario_path("flat");
    let runs = [
        strider([
            OsStr::new("plan"),
            missing.as_os_str(),
            OsStr::new("--out"),
            tmp.join("out").as_os_str(),
        ]),
        strider([OsStr::new("check"), missing.as_os_str(), flat.as_os_str()]),
        strider([
            OsStr::new("export"),
            missing.as_os_str(),
            OsStr::new("-o"),
            tmp.join("x.mps").as_os_str(),
        ]),
    ];
    for r in &runs {
        r.expect_code(2).stderr_has(&["no-such-scenario.json"]);
    }
    // A missing plan file (the scenario exists).
    strider([
        OsStr::new("check"),
        flat.as_os_str(),
        tmp.join("no-such-plan.json").as_os_str(),
    ])
    .expect_code(2)
    .stderr_has(&["no-such-plan.json"]);
    // A missing scenario directory.
    strider([OsStr::new("scenarios"), tmp.join("no-such-dir").as_os_str()])
        .expect_code(2)
        .stderr_has(&["no-such-dir"]);
}

/// `check` and `export` use the same loader as `plan`: malformed scenarios are exit 2 there too.
#[test]
fn malformed_scenario_in_check_and_export_exits_2() {
    let tmp = Tmp::new("malformed-check-export");
    let mut v = scenario_value("flat");
    v["regions"][0]["vertices"][2][2] = json!(0.1);
    let bad = tmp.write_json("nonplanar.json", &v);
    let plan = tmp.write(
        "plan.json",
        planned("flat").plan_json.as_deref().unwrap_or("{}"),
    );
    strider([OsStr::new("check"), bad.as_os_str(), plan.as_os_str()])
        .expect_code(2)
        .stderr_has(&["regions[0].vertices"]);
    strider([
        OsStr::new("export"),
        bad.as_os_str(),
        OsStr::new("--format"),
        OsStr::new("lp"),
        OsStr::new("-o"),
        tmp.join("m.lp").as_os_str(),
    ])
    .expect_code(2)
    .stderr_has(&["regions[0].vertices"]);
    assert!(!tmp.join("m.lp").exists());
}

/// Bad command-line values are bad input too.
#[test]
fn bad_arguments_exit_2() {
    let tmp = Tmp::new("bad-arguments");
    let flat = scenario_path("flat");
    let out = tmp.join("out");
    let plan = |extra: &[&str]| {
        let mut args: Vec<&OsStr> = vec![
            OsStr::new("plan"),
            flat.as_os_str(),
            OsStr::new("--out"),
            out.as_os_str(),
        ];
        args.extend(extra.iter().map(OsStr::new));
        strider(args)
    };
    plan(&["--steps", "6"])
        .expect_code(2)
        .stderr_has(&["--steps", "horizon.steps"]);
    plan(&["--plans", "0"])
        .expect_code(2)
        .stderr_has(&["horizon.plans"]);
    plan(&["--backend", "simplex"])
        .expect_code(2)
        .stderr_has(&["--backend"]);
    plan(&["--gait-encoding", "morse"])
        .expect_code(2)
        .stderr_has(&["--gait-encoding"]);
    plan(&["--steps", "four"])
        .expect_code(2)
        .stderr_has(&["--steps"]);
    strider(["frobnicate"]).expect_code(2);
    strider(["plan"]).expect_code(2);
    assert!(!out.join("plan.json").exists());
}

#[test]
fn time_limit_infinite_does_not_panic() {
    let tmp = Tmp::new("time-limit-inf");
    let r = strider([
        OsStr::new("plan"),
        scenario_path("flat").as_os_str(),
        OsStr::new("--steps"),
        OsStr::new("8"),
        OsStr::new("--out"),
        tmp.join("out").as_os_str(),
        OsStr::new("--time-limit"),
        OsStr::new("inf"),
    ]);
    assert!(!r.panicked(), "panicked:\n{}", r.describe());
    assert!(
        r.code == Some(0) || (r.code == Some(2) && r.stderr.contains("--time-limit")),
        "{}",
        r.describe()
    );
}

#[test]
fn time_limit_nan_is_bad_input() {
    let tmp = Tmp::new("time-limit-nan");
    strider([
        OsStr::new("plan"),
        scenario_path("flat").as_os_str(),
        OsStr::new("--steps"),
        OsStr::new("8"),
        OsStr::new("--out"),
        tmp.join("out").as_os_str(),
        OsStr::new("--time-limit"),
        OsStr::new("nan"),
    ])
    .expect_code(2)
    .stderr_has(&["--time-limit"]);
}

#[test]
fn huge_start_yaw_is_bad_input() {
    let tmp = Tmp::new("huge-start-yaw");
    let mut v = scenario_value("flat");
    v["start"]["yaw"] = json!(1e17);
    v["horizon"]["steps"] = json!(8);
    let file = tmp.write_json("yaw.json", &v);
    let failure = expect_rejected(&tmp, "huge_start_yaw", &file, &["start.yaw"]);
    assert!(failure.is_none(), "{}", failure.unwrap_or_default());
}

#[test]
fn huge_goal_yaw_is_bad_input() {
    let tmp = Tmp::new("huge-goal-yaw");
    let mut v = scenario_value("flat");
    v["goal"]["yaw"] = json!(1e308);
    v["horizon"]["steps"] = json!(8);
    let file = tmp.write_json("yaw.json", &v);
    let failure = expect_rejected(&tmp, "huge_goal_yaw", &file, &["goal.yaw"]);
    assert!(failure.is_none(), "{}", failure.unwrap_or_default());
}

// ---------------------------------------------------------------------------------------------
// 4. `strider check` on tampered and malformed plans
// ---------------------------------------------------------------------------------------------

/// Writes an edited copy of the shared flat plan and runs `strider check flat.json` on it.
fn check_edited_flat_plan(test: &str, edit: impl FnOnce(&mut Value)) -> Run {
    let tmp = Tmp::new(test);
    let mut plan = planned("flat").plan_value();
    edit(&mut plan);
    let file = tmp.write_json("plan.json", &plan);
    strider([
        OsStr::new("check"),
        scenario_path("flat").as_os_str(),
        file.as_os_str(),
    ])
}

#[test]
fn check_rejects_footstep_outside_its_region() {
    let r = check_edited_flat_plan("check-footstep", |p| {
        p["footsteps"][6]["position"][1] = json!(5.0);
    });
    r.expect_code(1)
        .output_has(&["footsteps[6]", "outside region ground"])
        .stderr_has(&["violation"]);
}

#[test]
fn check_rejects_broken_integration() {
    let r = check_edited_flat_plan("check-integration", |p| {
        let x = p["motion"]["samples"][20]["com"][0].as_f64().unwrap();
        p["motion"]["samples"][20]["com"][0] = json!(x + 0.05);
    });
    r.expect_code(1)
        .output_has(&["motion.samples[20]", "integration"])
        .stderr_has(&["violation"]);
}

#[test]
fn check_rejects_a_swing_below_the_ground_or_off_the_schedule() {
    let r = check_edited_flat_plan("check-swing-depth", |p| {
        p["swing"][3]["knots"][1]["position"][2] = json!(-0.02);
    });
    r.expect_code(1)
        .output_has(&["swing[3]", "below region ground"])
        .stderr_has(&["violation"]);
    let r = check_edited_flat_plan("check-swing-time", |p| {
        let t = p["swing"][5]["knots"][0]["t"].as_f64().unwrap();
        p["swing"][5]["knots"][0]["t"] = json!(t - 0.2);
    });
    r.expect_code(1)
        .output_has(&["swing[5]: runs from", "the schedule swings"]);
}

#[test]
fn check_rejects_wrong_margin() {
    let r = check_edited_flat_plan("check-margin", |p| {
        let m = p["zmp_baseline"]["samples"][30]["cwc_margin"]
            .as_f64()
            .unwrap();
        p["zmp_baseline"]["samples"][30]["cwc_margin"] = json!(m + 1.0);
    });
    r.expect_code(1)
        .output_has(&["zmp_baseline.samples[30]", "cwc_margin"]);
}

#[test]
fn check_rejects_a_plan_of_another_scenario() {
    let p = planned("flat");
    p.plan.expect_code(0);
    let tmp = Tmp::new("check-other-scenario");
    let file = tmp.write("plan.json", p.plan_json.as_deref().unwrap());
    strider([
        OsStr::new("check"),
        scenario_path("tilted").as_os_str(),
        file.as_os_str(),
    ])
    .expect_code(1)
    .output_has(&["footsteps[0]", "unknown region `ground`"]);
}

#[test]
fn check_rejects_malformed_plan_files() {
    let flat = scenario_path("flat");
    let tmp = Tmp::new("check-malformed");
    let mut missing_motion = planned("flat").plan_value();
    missing_motion.as_object_mut().unwrap().remove("motion");
    let mut short_vector = planned("flat").plan_value();
    short_vector["footsteps"][6]["position"] = json!([1.0, 2.0]);
    let cases: Vec<(&str, PathBuf, &[&str])> = vec![
        ("not JSON", fixture("not_json.json"), &["not_json.json"]),
        (
            "not a plan",
            fixture("not_a_plan.json"),
            &["not_a_plan.json"],
        ),
        ("empty", fixture("empty.json"), &["empty.json"]),
        (
            "missing motion",
            tmp.write_json("missing_motion.json", &missing_motion),
            &["motion"],
        ),
        (
            "2-vector position",
            tmp.write_json("short_vector.json", &short_vector),
            &["short_vector.json"],
        ),
    ];
    for (what, file, needles) in cases {
        let r = strider([OsStr::new("check"), flat.as_os_str(), file.as_os_str()]);
        assert_eq!(r.code, Some(2), "{what}:\n{}", r.describe());
        r.expect_code(2).stderr_has(needles);
    }
}

#[test]
fn check_rejects_plan_without_motion() {
    let r = check_edited_flat_plan("check-no-motion", |p| {
        p["motion"]["samples"] = json!([]);
        p["zmp_baseline"]["samples"] = json!([]);
    });
    r.expect_code(1).output_has(&["motion.samples"]);
}

#[test]
fn check_rejects_wrong_footstep_index() {
    let r = check_edited_flat_plan("check-index", |p| {
        p["footsteps"][6]["index"] = json!(2);
    });
    r.expect_code(1).output_has(&["footsteps[6]"]);
}

// ---------------------------------------------------------------------------------------------
// 5. `strider export`
// ---------------------------------------------------------------------------------------------

fn export(tmp: &Tmp, scenario: &Path, args: &[&str], file: &str) -> (Run, PathBuf) {
    let out = tmp.join(file);
    let mut all: Vec<&OsStr> = vec![OsStr::new("export"), scenario.as_os_str()];
    all.extend(args.iter().map(OsStr::new));
    all.push(OsStr::new("-o"));
    all.push(out.as_os_str());
    (strider(all), out)
}

#[test]
fn export_contact_mps_and_lp() {
    let tmp = Tmp::new("export-contact");
    let flat = scenario_path("flat");
    let (r, mps) = export(
        &tmp,
        &flat,
        &["--stage", "contact", "--format", "mps"],
        "contact.mps",
    );
    r.expect_code(0).output_has(&["contact.mps"]);
    let text = std::fs::read_to_string(&mps).expect("MPS written");
    let mut last = 0;
    for section in [
        "NAME", "ROWS", "COLUMNS", "RHS", "BOUNDS", "QUADOBJ", "ENDATA",
    ] {
        let pos = text
            .lines()
            .position(|l| l.starts_with(section))
            .unwrap_or_else(|| panic!("no {section} section in the MPS file"));
        assert!(pos >= last, "{section} out of order");
        last = pos;
    }
    // Integer columns are marked.
    assert!(
        text.contains("MARKER"),
        "no integer markers in the MPS file"
    );
    let (r, lp) = export(
        &tmp,
        &flat,
        &["--stage", "contact", "--format", "lp"],
        "contact.lp",
    );
    r.expect_code(0);
    let text = std::fs::read_to_string(&lp)
        .expect("LP written")
        .to_lowercase();
    for word in ["minimize", "subject to", "end"] {
        assert!(text.contains(word), "LP file without `{word}`");
    }
}

#[test]
fn export_contact_of_a_later_plan() {
    let tmp = Tmp::new("export-later-plan");
    let (r, mps) = export(
        &tmp,
        &scenario_path("flat"),
        &[
            "--stage", "contact", "--plan", "1", "--plans", "2", "--steps", "8", "--format", "mps",
        ],
        "plan1.mps",
    );
    r.expect_code(0);
    assert!(std::fs::read_to_string(mps).unwrap().contains("COLUMNS"));
}

#[test]
fn export_motion_text_dump() {
    let tmp = Tmp::new("export-motion-text");
    let (r, file) = export(
        &tmp,
        &scenario_path("flat"),
        &["--stage", "motion", "--format", "text", "--steps", "8"],
        "motion.txt",
    );
    r.expect_code(0).output_has(&["SOCP"]);
    let text = std::fs::read_to_string(file).expect("text dump written");
    assert!(text.starts_with("model "), "{}", tail(&text, 200));
    assert!(text.len() > 1000);
}

#[test]
fn export_motion_mps_fails_because_of_cones() {
    let tmp = Tmp::new("export-motion-mps");
    for format in ["mps", "lp"] {
        let (r, file) = export(
            &tmp,
            &scenario_path("flat"),
            &["--stage", "motion", "--format", format, "--steps", "8"],
            &format!("motion.{format}"),
        );
        r.expect_code(1).stderr_has(&["cone", "--format text"]);
        assert!(!file.exists(), "{} written anyway", file.display());
    }
}

#[test]
fn export_plan_out_of_range_exits_2() {
    let tmp = Tmp::new("export-plan-range");
    let (r, file) = export(
        &tmp,
        &scenario_path("flat"),
        &["--stage", "contact", "--plan", "9", "--format", "mps"],
        "p9.mps",
    );
    r.expect_code(2).stderr_has(&["--plan 9", "1 plan"]);
    assert!(!file.exists());
    let (r, _) = export(
        &tmp,
        &scenario_path("flat"),
        &["--stage", "contact", "--format", "pdf"],
        "x.pdf",
    );
    r.expect_code(2).stderr_has(&["--format"]);
}

// ---------------------------------------------------------------------------------------------
// 6. `strider scenarios`, `--help`
// ---------------------------------------------------------------------------------------------

#[test]
fn scenarios_lists_the_library() {
    for r in [
        strider(["scenarios"]),
        strider([
            OsStr::new("scenarios"),
            root().join("scenarios").as_os_str(),
        ]),
    ] {
        r.expect_code(0);
        let names: Vec<&str> = r
            .stdout
            .lines()
            .filter_map(|l| l.split_whitespace().next())
            .collect();
        for s in SCENARIOS {
            assert!(names.contains(&s), "{s} not listed:\n{}", r.describe());
        }
        assert!(!r.stdout.contains("invalid"), "{}", r.describe());
        // With its description.
        let flat = scenario_value("flat");
        let desc = flat["description"].as_str().unwrap();
        assert!(r.stdout.contains(desc), "{}", r.describe());
    }
}

#[test]
fn help_for_every_command() {
    let r = strider(["--help"]);
    r.expect_code(0);
    for cmd in ["plan", "check", "export", "scenarios", "bench"] {
        assert!(
            r.stdout.contains(cmd),
            "{cmd} not in --help:\n{}",
            r.describe()
        );
        let h = strider([cmd, "--help"]);
        h.expect_code(0);
        assert!(h.stdout.contains("Usage"), "{}", h.describe());
    }
    let plan = strider(["plan", "--help"]).stdout;
    for flag in [
        "--out",
        "--backend",
        "--gait-encoding",
        "--steps",
        "--plans",
        "--time-limit",
    ] {
        assert!(plan.contains(flag), "plan --help lacks {flag}:\n{plan}");
    }
    let export = strider(["export", "--help"]).stdout;
    for flag in ["--stage", "--plan", "--format", "--output"] {
        assert!(
            export.contains(flag),
            "export --help lacks {flag}:\n{export}"
        );
    }
    strider(["--version"]).expect_code(0);
}

/// `--region-transitions` adds the exact region-transition rows: the plan on steps.json (one
/// plan of 12 steps, LP/NLP branch-and-bound) passes `strider check`, has the default run's
/// plan-0 optimum and more columns.
#[test]
fn region_transitions_flag_plans_the_same_optimum() {
    let steps = scenario_path("steps");
    let p = plan_and_check(
        "region-transitions",
        &steps,
        &[
            "--plans",
            "1",
            "--backend",
            "lp-branch-and-bound",
            "--region-transitions",
        ],
    );
    p.plan.expect_code(0);
    p.check.as_ref().expect("check ran").expect_code(0);
    let (with, default) = (p.plan_value(), planned("steps").plan_value());
    let (a, b) = (&with["contact_solves"][0], &default["contact_solves"][0]);
    let (oa, ob) = (
        a["objective"].as_f64().unwrap(),
        b["objective"].as_f64().unwrap(),
    );
    assert!(
        (oa - ob).abs() <= 2e-4 * ob.abs(),
        "J1 with transitions {oa}, default {ob}"
    );
    let (va, vb) = (
        a["variables"].as_u64().unwrap(),
        b["variables"].as_u64().unwrap(),
    );
    assert!(va > vb, "variables: {va} with transitions, {vb} without");
}

#[test]
fn closed_stdout_does_not_panic() {
    let (reader, writer) = std::io::pipe().expect("pipe");
    drop(reader);
    let out = Command::new(BIN)
        .arg("scenarios")
        .current_dir(root())
        .env("RUST_BACKTRACE", "0")
        .stdout(writer)
        .stderr(Stdio::piped())
        .output()
        .expect("run strider");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.code() != Some(101) && !stderr.contains("panicked"),
        "exit {:?}, stderr: {stderr}",
        out.status.code()
    );
}

// ---------------------------------------------------------------------------------------------
// 7. No plan: exit 1 naming the stage, with a hint
// ---------------------------------------------------------------------------------------------

/// Four 4 cm islands under explicitly spread start feet, 0.8 m × 0.6 m apart: no movable block can
/// have the robot's nominal shape (the 1 cm shape box, S9) with every foot on an island.
fn spread_scenario() -> Value {
    let feet = [
        ("FL", 0.4, 0.3),
        ("FR", 0.4, -0.3),
        ("BL", -0.4, 0.3),
        ("BR", -0.4, -0.3),
    ];
    let regions: Vec<Value> = feet
        .iter()
        .map(|(leg, x, y)| {
            json!({
                "name": format!("island_{leg}"),
                "vertices": [[x - 0.02, y - 0.02, 0.0], [x + 0.02, y - 0.02, 0.0],
                             [x + 0.02, y + 0.02, 0.0], [x - 0.02, y + 0.02, 0.0]]
            })
        })
        .collect();
    let start_feet: serde_json::Map<String, Value> = feet
        .iter()
        .map(|(leg, x, y)| (leg.to_string(), json!([x, y, 0.0])))
        .collect();
    json!({
        "name": "spread",
        "robot": "littledog",
        "friction": 1.0,
        "regions": regions,
        "start": { "position": [0.0, 0.0], "yaw": 0.0, "feet": start_feet },
        "goal": { "position": [0.5, 0.0], "yaw": 0.0 },
        "horizon": { "steps": 4, "plans": 1 }
    })
}

#[test]
fn infeasible_scenario_exits_1_naming_the_stage() {
    let tmp = Tmp::new("infeasible");
    let file = tmp.write_json("spread.json", &spread_scenario());
    let out = tmp.join("out");
    let r = strider([
        OsStr::new("plan"),
        file.as_os_str(),
        OsStr::new("--out"),
        out.as_os_str(),
    ]);
    r.expect_code(1)
        .stderr_has(&["contact plan 0", "no plan", "infeasible", "reach"]);
    assert!(!out.join("plan.json").exists());
    // Same with the other backends.
    for backend in ["branch-and-bound", "outer-approximation"] {
        strider([
            OsStr::new("plan"),
            file.as_os_str(),
            OsStr::new("--out"),
            out.as_os_str(),
            OsStr::new("--backend"),
            OsStr::new(backend),
        ])
        .expect_code(1)
        .stderr_has(&["contact plan 0", "no plan"]);
    }
    // `export` of stage 2 needs stage 1 first and fails the same way.
    let (r, _) = export(
        &tmp,
        &file,
        &["--stage", "motion", "--format", "text"],
        "m.txt",
    );
    r.expect_code(1).stderr_has(&["contact plan 0"]);
}

/// Two regions 1 m apart with the goal on the far one: the goal is a cost (J₁), not a constraint,
/// so this is not infeasible — the robot walks to the near edge and stops there.
#[test]
fn unreachable_goal_is_not_infeasible() {
    let tmp = Tmp::new("unreachable-goal");
    let mut v = scenario_value("flat");
    v["name"] = json!("gap");
    v["regions"] = json!([
        { "name": "near", "vertices": [[-0.5, -0.5, 0.0], [0.5, -0.5, 0.0], [0.5, 0.5, 0.0], [-0.5, 0.5, 0.0]] },
        { "name": "far", "vertices": [[1.5, -0.5, 0.0], [3.5, -0.5, 0.0], [3.5, 0.5, 0.0], [1.5, 0.5, 0.0]] }
    ]);
    v["goal"]["position"] = json!([2.5, 0.0]);
    v["horizon"] = json!({ "steps": 8, "plans": 1 });
    let file = tmp.write_json("gap.json", &v);
    let p = plan_and_check("unreachable-goal-plan", &file, &[]);
    p.plan.expect_code(0);
    p.check.as_ref().unwrap().expect_code(0);
    let plan = p.plan_value();
    for f in plan["footsteps"].as_array().unwrap() {
        assert_eq!(f["region"], "near", "{f}");
    }
}

/// `--robot NAME|FILE` replaces the scenario's robot: the hexapod's stage-1 model has six legs'
/// footholds (`f[6].x` is the first movable step), a robot file works as well, and an unknown
/// robot is a clear exit 2 naming `robot`.
#[test]
fn robot_override_by_name_and_file() {
    let tmp = Tmp::new("robot-override");
    let flat = scenario_path("flat");
    let mps = tmp.join("hexapod.mps");
    strider([
        OsStr::new("export"),
        flat.as_os_str(),
        OsStr::new("--robot"),
        OsStr::new("hexapod"),
        OsStr::new("--steps"),
        OsStr::new("6"),
        OsStr::new("-o"),
        mps.as_os_str(),
    ])
    .expect_code(0);
    let text = std::fs::read_to_string(&mps).expect("mps written");
    assert!(
        text.contains("f[6].x"),
        "six fixed legs, then movable steps"
    );
    let file = root().join("planner/robots/hexapod.json");
    let mps2 = tmp.join("hexapod_file.mps");
    strider([
        OsStr::new("export"),
        flat.as_os_str(),
        OsStr::new("--robot"),
        file.as_os_str(),
        OsStr::new("--steps"),
        OsStr::new("6"),
        OsStr::new("-o"),
        mps2.as_os_str(),
    ])
    .expect_code(0);
    assert_eq!(
        std::fs::read_to_string(&mps2).expect("mps written"),
        text,
        "the file and the built-in name give the same model"
    );
    strider([
        OsStr::new("export"),
        flat.as_os_str(),
        OsStr::new("--robot"),
        OsStr::new("spider.json"),
        OsStr::new("-o"),
        tmp.join("x.mps").as_os_str(),
    ])
    .expect_code(2)
    .stderr_has(&["robot: ", "spider.json", "not found"]);
}

/// The branch-and-bound rows of `strider bench --runs 1 --only "flat N_f=16" --threads N` (11
/// nodes, so strong branching runs): `(formulation, nodes, objective)` per row.
fn bench_bnb_rows(threads: &str) -> (String, Vec<(String, String, String)>) {
    let r = strider([
        "bench",
        "--runs",
        "1",
        "--only",
        "flat N_f=16",
        "--threads",
        threads,
    ]);
    r.expect_code(0);
    let rows = r
        .stdout
        .lines()
        .filter(|l| l.contains(" branch-and-bound "))
        .map(|l| {
            let c: Vec<&str> = l.split_whitespace().collect();
            // flat N_f=16 branch-and-bound <formulation> <plan> <s> <nodes> <integers> <J> <status>
            (c[3].to_string(), c[6].to_string(), c[8].to_string())
        })
        .collect();
    (r.stdout, rows)
}

/// `strider bench --threads 2`: the header says so, and branch-and-bound (probes on two threads)
/// reports the nodes and objectives of one thread; `--threads 0` is bad input.
#[test]
fn bench_threads_keep_branch_and_bound_answers() {
    let (one_out, one) = bench_bnb_rows("1");
    let (two_out, two) = bench_bnb_rows("2");
    assert!(one_out.contains("1 thread(s)"), "{one_out}");
    assert!(two_out.contains("2 thread(s)"), "{two_out}");
    assert_eq!(one.len(), 2, "patterns and matrix:\n{one_out}");
    assert!(
        one.iter().all(|(_, nodes, _)| nodes != "1"),
        "a tree:\n{one_out}"
    );
    assert_eq!(one, two, "\n{one_out}\n{two_out}");
    let bad = strider(["bench", "--quick", "--threads", "0"]);
    bad.expect_code(2);
    assert!(bad.stderr.contains("--threads"), "{}", bad.describe());
}
