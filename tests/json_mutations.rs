//! Mutated JSON: the scenario loader and the plan loader + checker on systematically broken
//! inputs. Starting from the library scenarios and the seed plan.json
//! (`fuzz/seeds/plan_checker/flat_check.json`, the plan of `fuzz/check_scenario.json`: flat
//! ground, 4 movable steps, 15 motion samples), every
//! node of the JSON tree (for the plan, the nodes under the first element of every array and the
//! last of arrays of up to 8) gets
//! each mutation below, one at a time:
//!
//! - huge numbers (`1e308`, `-1e308`, `9.2e18`, `18446744073709551616`), tiny ones (`5e-324`),
//!   negative ones (`-1`, `-0.5`), zero;
//! - literals that are not JSON (`NaN`, `Infinity`, `-Infinity`, `1e999`): a JSON error;
//! - wrong types: a string for a number, an object for an array, an array for an object,
//!   `null`, `true`;
//! - a missing field (the key removed) or a removed array element; a duplicated key;
//! - a giant array (the node's first element repeated 20 000 times; 1 000 in the plan).
//!
//! Each input must give `Ok` or an error with a message — never a panic — and the categories
//! that must be errors are checked as such: non-JSON literals (a JSON error), duplicated keys,
//! a missing required field (the error names it), a string where a number belongs, an object
//! where an array belongs. The plan's huge foothold coordinates must be reported as violations.
//! A few of the largest inputs also run through the built `strider check` / `strider plan` under
//! `ulimit -v` (1 GiB of address space beyond the binary's own) to show bounded memory.
//!
//! The mutation enumeration is hand-written: it is deterministic (no RNG) and exhaustive over
//! the tree, which a random mutator would not guarantee.

use planner::scenario::Scenario;
use planner::{Plan, PlannerError};
use serde_json::{Map, Value};
use std::path::{Path, PathBuf};
use std::process::Command;

/// One step of a path into a JSON tree.
#[derive(Clone, Debug, PartialEq)]
enum Step {
    Key(String),
    Index(usize),
}

/// What to do at the node a path points to.
#[derive(Clone, Debug)]
enum Mutation {
    /// Replace the node by this JSON text (which need not be valid JSON).
    Raw(&'static str),
    /// Remove the node (a missing field, or one array element fewer).
    Remove,
    /// Write the node's key twice (objects members only).
    Duplicate,
    /// Replace an array by its first element repeated this many times.
    Giant(usize),
}

const RAW: &[&str] = &[
    "1e308",
    "-1e308",
    "9.2e18",
    "18446744073709551616",
    "5e-324",
    "-1",
    "-0.5",
    "0",
    "NaN",
    "Infinity",
    "-Infinity",
    "1e999",
    "\"1.0\"",
    "{}",
    "[]",
    "null",
    "true",
];

/// Literals that are not valid JSON (or overflow f64): always a JSON error.
const NOT_JSON: &[&str] = &["NaN", "Infinity", "-Infinity", "1e999"];

/// Length of a giant array in a scenario; in a plan (where every motion sample costs a margin
/// recomputation) [`GIANT_PLAN`].
const GIANT: usize = 20_000;
const GIANT_PLAN: usize = 1_000;

/// Every path of `v` (pre-order); `keep` filters which array indices are descended into.
fn paths(v: &Value, prefix: &mut Vec<Step>, keep: &dyn Fn(usize, usize) -> bool) -> Vec<Vec<Step>> {
    let mut out = vec![prefix.clone()];
    match v {
        Value::Object(m) => {
            for (k, c) in m {
                prefix.push(Step::Key(k.clone()));
                out.extend(paths(c, prefix, keep));
                prefix.pop();
            }
        }
        Value::Array(a) => {
            for (i, c) in a.iter().enumerate() {
                if keep(i, a.len()) {
                    prefix.push(Step::Index(i));
                    out.extend(paths(c, prefix, keep));
                    prefix.pop();
                }
            }
        }
        _ => {}
    }
    out
}

fn get<'a>(v: &'a Value, path: &[Step]) -> Option<&'a Value> {
    path.iter().try_fold(v, |v, s| match s {
        Step::Key(k) => v.get(k),
        Step::Index(i) => v.get(i),
    })
}

/// Writes `v` as compact JSON with `m` applied at `target` (`at` is the current path).
fn render(v: &Value, at: &mut Vec<Step>, target: &[Step], m: &Mutation, out: &mut String) {
    if at.as_slice() == target {
        match m {
            Mutation::Raw(t) => return out.push_str(t),
            Mutation::Giant(n) => {
                let first = match v {
                    Value::Array(a) => a.first().cloned().unwrap_or(Value::Null),
                    other => other.clone(),
                };
                out.push('[');
                let item = first.to_string();
                for k in 0..*n {
                    if k > 0 {
                        out.push(',');
                    }
                    out.push_str(&item);
                }
                return out.push(']');
            }
            // Handled by the parent.
            Mutation::Remove | Mutation::Duplicate => {}
        }
    }
    let is_child_target = |at: &[Step]| !at.is_empty() && at == target;
    match v {
        Value::Object(map) => {
            out.push('{');
            let mut first = true;
            for (k, c) in map {
                at.push(Step::Key(k.clone()));
                let hit = is_child_target(at);
                let copies = match (hit, m) {
                    (true, Mutation::Remove) => 0,
                    (true, Mutation::Duplicate) => 2,
                    _ => 1,
                };
                for _ in 0..copies {
                    if !first {
                        out.push(',');
                    }
                    first = false;
                    out.push_str(&Value::String(k.clone()).to_string());
                    out.push(':');
                    render(c, at, target, m, out);
                }
                at.pop();
            }
            out.push('}');
        }
        Value::Array(a) => {
            out.push('[');
            let mut first = true;
            for (i, c) in a.iter().enumerate() {
                at.push(Step::Index(i));
                let removed = is_child_target(at) && matches!(m, Mutation::Remove);
                if !removed {
                    if !first {
                        out.push(',');
                    }
                    first = false;
                    render(c, at, target, m, out);
                }
                at.pop();
            }
            out.push(']');
        }
        other => out.push_str(&other.to_string()),
    }
}

/// The mutations that apply to the node at `path` of `root`.
fn mutations_at(root: &Value, path: &[Step], giant: usize) -> Vec<Mutation> {
    let mut ms: Vec<Mutation> = RAW.iter().map(|r| Mutation::Raw(r)).collect();
    if !path.is_empty() {
        ms.push(Mutation::Remove);
    }
    if matches!(path.last(), Some(Step::Key(_))) {
        ms.push(Mutation::Duplicate);
    }
    if matches!(get(root, path), Some(Value::Array(_))) {
        ms.push(Mutation::Giant(giant));
    }
    ms
}

fn path_string(path: &[Step]) -> String {
    let mut s = String::new();
    for st in path {
        match st {
            Step::Key(k) if s.is_empty() => s.push_str(k),
            Step::Key(k) => {
                s.push('.');
                s.push_str(k);
            }
            Step::Index(i) => s.push_str(&format!("[{i}]")),
        }
    }
    s
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn read(rel: &str) -> String {
    std::fs::read_to_string(root().join(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

/// Scenario fields whose absence is an error (and the error names them).
const REQUIRED_SCENARIO_KEYS: &[&str] = &[
    "name", "robot", "friction", "regions", "vertices", "start", "goal", "horizon", "position",
    "yaw", "steps",
];

/// Tallies of one mutation campaign.
#[derive(Debug, Default)]
struct Tally {
    inputs: usize,
    ok: usize,
    err: usize,
}

#[test]
fn mutated_scenarios_never_panic_and_bad_ones_are_named() {
    let mut total = Tally::default();
    for name in ["flat", "steps", "blocks", "tilted"] {
        let text = read(&format!("scenarios/{name}.json"));
        let value: Value = serde_json::from_str(&text).expect("library scenario is JSON");
        let mut t = Tally::default();
        for path in paths(&value, &mut Vec::new(), &|_, _| true) {
            for m in mutations_at(&value, &path, GIANT) {
                let mut s = String::new();
                render(&value, &mut Vec::new(), &path, &m, &mut s);
                let what = format!("{name}: {} <- {m:?}", path_string(&path));
                let result = Scenario::from_json_str(&s);
                t.inputs += 1;
                match &result {
                    Ok(sc) => {
                        t.ok += 1;
                        // What is accepted is valid: it survives its own round trip.
                        let again = Scenario::from_json_value(&sc.to_json_value())
                            .unwrap_or_else(|e| panic!("{what}: accepted, round trip fails: {e}"));
                        assert_eq!(&again, sc, "{what}");
                    }
                    Err(e) => {
                        t.err += 1;
                        assert!(!e.to_string().is_empty(), "{what}: empty message");
                    }
                }
                expect_scenario_outcome(&value, &path, &m, &result, &what);
            }
        }
        eprintln!(
            "{name}: {} mutated scenarios, {} accepted, {} rejected",
            t.inputs, t.ok, t.err
        );
        total.inputs += t.inputs;
        total.ok += t.ok;
        total.err += t.err;
    }
    eprintln!(
        "all: {} mutated scenarios, {} accepted, {} rejected",
        total.inputs, total.ok, total.err
    );
    assert_eq!(total.inputs, total.ok + total.err);
    // Most mutations break a scenario; some (a huge weight, a removed optional field, a
    // description replaced by a number-looking string) are legitimately accepted.
    assert!(total.err > total.ok, "{total:?}");
}

/// The categories that must be errors, and how.
fn expect_scenario_outcome(
    root: &Value,
    path: &[Step],
    m: &Mutation,
    result: &Result<Scenario, PlannerError>,
    what: &str,
) {
    let node = get(root, path);
    match m {
        Mutation::Raw(r) if NOT_JSON.contains(r) => {
            assert!(
                matches!(result, Err(PlannerError::Json(_))),
                "{what}: expected a JSON error, got {result:?}"
            );
        }
        Mutation::Duplicate => {
            let e = result.as_ref().err().map(|e| e.to_string());
            assert!(
                e.as_deref().is_some_and(|e| e.contains("duplicate")),
                "{what}: expected a duplicate-key error, got {e:?}"
            );
        }
        Mutation::Remove => {
            if let Some(Step::Key(k)) = path.last() {
                if REQUIRED_SCENARIO_KEYS.contains(&k.as_str()) && !in_settings(path) {
                    let e = result.as_ref().err().map(|e| e.to_string());
                    assert!(
                        e.as_deref().is_some_and(|e| e.contains(k.as_str())),
                        "{what}: expected an error naming `{k}`, got {e:?}"
                    );
                }
            }
        }
        Mutation::Raw("\"1.0\"") if matches!(node, Some(Value::Number(_))) => {
            assert!(result.is_err(), "{what}: a string accepted as a number");
        }
        Mutation::Raw("{}") if matches!(node, Some(Value::Array(_))) => {
            assert!(result.is_err(), "{what}: an object accepted as an array");
        }
        _ => {}
    }
}

/// Inside `contact`/`motion` (every key there is optional) or an inline robot.
fn in_settings(path: &[Step]) -> bool {
    matches!(path.first(), Some(Step::Key(k)) if k == "contact" || k == "motion" || k == "robot")
}

/// The seed plan's tree, keeping the first element of every array and the last of short ones
/// (footsteps, phases, contacts; not the 15 motion samples, each of which costs a margin).
fn plan_paths(v: &Value) -> Vec<Vec<Step>> {
    paths(v, &mut Vec::new(), &|i, n| i == 0 || (i + 1 == n && n <= 8))
}

#[test]
fn mutated_plans_never_panic_and_are_checked() {
    let scenario =
        Scenario::from_json_str(&read("fuzz/check_scenario.json")).expect("check_scenario.json");
    let text = read("fuzz/seeds/plan_checker/flat_check.json");
    let value: Value = serde_json::from_str(&text).expect("seed plan is JSON");
    let seed: Plan = serde_json::from_value(value.clone()).expect("seed plan parses");
    assert!(
        seed.validate(&scenario).is_empty(),
        "the seed plan is valid"
    );
    let mut t = Tally::default();
    let mut violations_found = 0usize;
    for path in plan_paths(&value) {
        for m in mutations_at(&value, &path, GIANT_PLAN) {
            let mut s = String::new();
            render(&value, &mut Vec::new(), &path, &m, &mut s);
            let what = format!("plan: {} <- {m:?}", path_string(&path));
            t.inputs += 1;
            let parsed = serde_json::from_str::<Plan>(&s);
            match &parsed {
                Ok(plan) => {
                    t.ok += 1;
                    let v = plan.validate(&scenario);
                    assert!(v.iter().all(|x| !x.is_empty()), "{what}: empty violation");
                    violations_found += usize::from(!v.is_empty());
                    if is_foothold_coordinate(&path)
                        && matches!(m, Mutation::Raw("1e308" | "-1e308"))
                    {
                        assert!(
                            !v.is_empty(),
                            "{what}: a foothold at 1e308 passes the check"
                        );
                    }
                }
                Err(e) => {
                    t.err += 1;
                    assert!(!e.to_string().is_empty(), "{what}: empty message");
                }
            }
            match &m {
                Mutation::Raw(r) if NOT_JSON.contains(r) => {
                    assert!(parsed.is_err(), "{what}: not JSON, yet parsed");
                }
                // serde rejects a duplicated field of a struct.
                Mutation::Duplicate if is_struct_field(&path) => {
                    let e = parsed.as_ref().err().map(|e| e.to_string());
                    assert!(
                        e.as_deref().is_some_and(|e| e.contains("duplicate field")),
                        "{what}: expected a duplicate-field error, got {e:?}"
                    );
                }
                Mutation::Raw("\"1.0\"")
                    if matches!(get(&value, &path), Some(Value::Number(_))) =>
                {
                    assert!(parsed.is_err(), "{what}: a string accepted as a number");
                }
                Mutation::Raw("{}") if matches!(get(&value, &path), Some(Value::Array(_))) => {
                    assert!(parsed.is_err(), "{what}: an object accepted as an array");
                }
                _ => {}
            }
        }
    }
    eprintln!(
        "plan: {} mutated plans, {} parsed ({} with violations), {} rejected",
        t.inputs, t.ok, violations_found, t.err
    );
    assert_eq!(t.inputs, t.ok + t.err);
    assert!(violations_found > 0);
}

/// `footsteps[k].position[a]`.
fn is_foothold_coordinate(path: &[Step]) -> bool {
    matches!(path, [Step::Key(f), Step::Index(_), Step::Key(p), Step::Index(_)] if f == "footsteps" && p == "position")
}

/// A key of a plan struct (not of a free-form map): every object in plan.json is a struct.
fn is_struct_field(path: &[Step]) -> bool {
    matches!(path.last(), Some(Step::Key(_)))
}

/// Runs the built `strider` with `args` under `ulimit -v` (KiB); returns (exit code, stderr).
fn strider_limited(args: &[&Path], extra: &[&str], limit_kib: u64) -> (Option<i32>, String) {
    let bin = env!("CARGO_BIN_EXE_strider");
    let mut cmd = format!("ulimit -v {limit_kib}; exec \"{bin}\"");
    for a in extra {
        cmd.push(' ');
        cmd.push_str(a);
    }
    for a in args {
        cmd.push_str(&format!(" \"{}\"", a.display()));
    }
    let out = Command::new("bash")
        .arg("-c")
        .arg(&cmd)
        .output()
        .expect("bash runs");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Giant and huge inputs through the real binary with a memory ceiling: the process must exit
/// with a code (0, 1 or 2), not be killed by a signal or abort on a failed allocation.
#[test]
fn giant_inputs_under_a_memory_limit() {
    let dir = std::env::temp_dir().join(format!("strider-json-mutations-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let flat = read("scenarios/flat.json");
    let flat_value: Value = serde_json::from_str(&flat).expect("flat.json");
    let plan_value: Value =
        serde_json::from_str(&read("fuzz/seeds/plan_checker/flat_check.json")).expect("seed plan");
    let scenario_path = root().join("fuzz/check_scenario.json");
    // Address-space ceiling: the binary maps ~100 MB itself; 1 GiB more must suffice.
    let limit = 1024 * 1024 + 256 * 1024;

    let mut plans: Vec<(&str, String)> = Vec::new();
    let key = |k: &str| Step::Key(k.into());
    let giant = |path: Vec<Step>, n: usize| {
        let mut s = String::new();
        render(
            &plan_value,
            &mut Vec::new(),
            &path,
            &Mutation::Giant(n),
            &mut s,
        );
        s
    };
    plans.push(("200k footsteps", giant(vec![key("footsteps")], 200_000)));
    plans.push(("200k phases", giant(vec![key("phases")], 200_000)));
    plans.push((
        "2000 motion samples",
        giant(vec![key("motion"), key("samples")], 2_000),
    ));
    let far = {
        let mut s = String::new();
        let path = vec![
            key("footsteps"),
            Step::Index(4),
            key("position"),
            Step::Index(0),
        ];
        render(
            &plan_value,
            &mut Vec::new(),
            &path,
            &Mutation::Raw("1e308"),
            &mut s,
        );
        s
    };
    plans.push(("a foothold at x = 1e308", far));
    for (label, text) in &plans {
        let p = dir.join("plan.json");
        std::fs::write(&p, text).expect("write");
        let (code, stderr) = strider_limited(&[&scenario_path, &p], &["check"], limit);
        eprintln!(
            "strider check, {label}: exit {code:?}; {}",
            first_line(&stderr)
        );
        // Either a checked plan with violations (exit 1) or a size past a limit of
        // `planner::limits`, rejected before it is loaded (exit 2, naming the field).
        match code {
            Some(1) => assert!(stderr.contains("violation"), "{label}: {stderr}"),
            Some(2) => assert!(stderr.contains("exceeds the limit"), "{label}: {stderr}"),
            _ => panic!("{label}: exit {code:?}: {stderr}"),
        }
    }

    // Scenarios too large to plan (10k regions, past `limits::MAX_REGIONS`; a polygon of 200k
    // repeated vertices, a degenerate polygon past `MAX_VERTICES`) are refused by `strider check`
    // with exit 2, within the memory ceiling.
    let check_value: Value =
        serde_json::from_str(&read("fuzz/check_scenario.json")).expect("check_scenario.json");
    let mut big: Vec<(&str, Value, i32)> = Vec::new();
    let mut many = check_value.clone();
    if let Some(Value::Array(rs)) = many.get_mut("regions") {
        let r0 = rs[0].clone();
        for k in 0..10_000 {
            let mut r = r0.clone();
            r["name"] = Value::String(format!("r{k}"));
            rs.push(r);
        }
    }
    big.push(("10k regions", many, 2));
    let mut verts = check_value.clone();
    if let Some(Value::Array(vs)) = verts.pointer_mut("/regions/0/vertices") {
        let v0 = vs[0].clone();
        vs.extend(std::iter::repeat_n(v0, 200_000));
    }
    big.push(("200k vertices", verts, 2));
    let plan_path = root().join("fuzz/seeds/plan_checker/flat_check.json");
    for (label, v, expected) in &big {
        let p = dir.join("scenario.json");
        std::fs::write(&p, v.to_string()).expect("write");
        let (code, stderr) = strider_limited(&[&p, &plan_path], &["check"], limit);
        eprintln!(
            "strider check, {label}: exit {code:?}; {}",
            first_line(&stderr)
        );
        assert_eq!(code, Some(*expected), "{label}: {stderr}");
    }

    // Settings that made the models or the schedule huge: refused with the field named, before
    // or after the stage-1 solve (`strider plan --steps 4`).
    let mut settings: Vec<(&str, Value, &str)> = Vec::new();
    for (label, field, key, v, named) in [
        (
            "dt = 1e-300",
            "motion",
            "dt",
            serde_json::json!(1e-300),
            "samples",
        ),
        (
            "first_hold = 1e300",
            "motion",
            "first_hold",
            serde_json::json!(1e300),
            "motion",
        ),
        (
            "octagon_sides = 1e9",
            "contact",
            "octagon_sides",
            serde_json::json!(1_000_000_000u64),
            "contact.octagon_sides",
        ),
    ] {
        let mut s = flat_value.clone();
        let mut o = Map::new();
        o.insert(key.into(), v);
        s[field] = Value::Object(o);
        settings.push((label, s, named));
    }
    let mut edges = flat_value.clone();
    edges["friction_edges"] = serde_json::json!(1_000_000_000u64);
    settings.push(("friction_edges = 1e9", edges, "friction_edges"));
    for (label, v, named) in &settings {
        let p = dir.join("scenario.json");
        std::fs::write(&p, v.to_string()).expect("write");
        let out = dir.join("out");
        let out_arg = out.display().to_string();
        let (code, stderr) = strider_limited(
            &[&p],
            &[
                "plan",
                "--steps",
                "4",
                "--time-limit",
                "30",
                "--out",
                &out_arg,
            ],
            limit,
        );
        eprintln!(
            "strider plan --steps 4, {label}: exit {code:?}; {}",
            error_line(&stderr)
        );
        assert_eq!(code, Some(2), "{label}: {stderr}");
        assert!(error_line(&stderr).contains(named), "{label}: {stderr}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

fn error_line(s: &str) -> &str {
    s.lines().find(|l| l.starts_with("error")).unwrap_or("")
}

fn first_line(s: &str) -> &str {
    s.lines().find(|l| !l.trim().is_empty()).unwrap_or("")
}
