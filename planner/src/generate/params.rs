//! Generator parameters: each family declares a table of [`ParamSpec`]s (name, meaning, default,
//! range); `--param k=v` pairs are parsed into [`Params`] and resolved against that table into
//! [`Resolved`] values, with every default filled in. Out-of-range values, unknown keys and
//! malformed numbers are [`PlannerError::InvalidField`] errors at `params.KEY` that name the
//! parameter, its range and (for unknown keys) the valid keys.

use indexmap::IndexMap;
use serde_json::{json, Map, Value};

use crate::error::PlannerError;

/// What values a parameter takes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ParamKind {
    /// A real number in `[min, max]`.
    Number {
        /// Default value.
        default: f64,
        /// Smallest accepted value.
        min: f64,
        /// Largest accepted value.
        max: f64,
    },
    /// An integer in `[min, max]`.
    Integer {
        /// Default value.
        default: i64,
        /// Smallest accepted value.
        min: i64,
        /// Largest accepted value.
        max: i64,
    },
    /// One of a fixed list of words; the first is the default.
    Choice(&'static [&'static str]),
}

/// One documented parameter of a generator family.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParamSpec {
    /// The key of `--param KEY=VALUE`.
    pub name: &'static str,
    /// What it controls, with its unit.
    pub doc: &'static str,
    /// Its type, default and range.
    pub kind: ParamKind,
}

impl ParamSpec {
    /// A real-valued parameter.
    pub const fn number(
        name: &'static str,
        doc: &'static str,
        default: f64,
        min: f64,
        max: f64,
    ) -> Self {
        ParamSpec {
            name,
            doc,
            kind: ParamKind::Number { default, min, max },
        }
    }

    /// An integer parameter.
    pub const fn integer(
        name: &'static str,
        doc: &'static str,
        default: i64,
        min: i64,
        max: i64,
    ) -> Self {
        ParamSpec {
            name,
            doc,
            kind: ParamKind::Integer { default, min, max },
        }
    }

    /// A parameter taking one of `choices` (the first is the default).
    pub const fn choice(
        name: &'static str,
        doc: &'static str,
        choices: &'static [&'static str],
    ) -> Self {
        ParamSpec {
            name,
            doc,
            kind: ParamKind::Choice(choices),
        }
    }

    /// The range as text: `[0, 0.05]`, `integer in [1, 10]`, `one of up, down`.
    pub fn range_text(&self) -> String {
        match self.kind {
            ParamKind::Number { min, max, .. } => format!("[{min}, {max}]"),
            ParamKind::Integer { min, max, .. } => format!("integer in [{min}, {max}]"),
            ParamKind::Choice(c) => format!("one of {}", c.join(", ")),
        }
    }

    /// The default as text.
    pub fn default_text(&self) -> String {
        match self.kind {
            ParamKind::Number { default, .. } => format!("{default}"),
            ParamKind::Integer { default, .. } => format!("{default}"),
            ParamKind::Choice(c) => c.first().copied().unwrap_or("").to_owned(),
        }
    }
}

/// A parameter value as given by the user (before validation).
#[derive(Debug, Clone, PartialEq)]
pub enum ParamValue {
    /// A number (`rise=0.03`).
    Number(f64),
    /// A word (`direction=down`).
    Text(String),
}

/// User-given parameter values, in the order given (later values of a key replace earlier ones).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Params(IndexMap<String, ParamValue>);

impl Params {
    /// No parameters: every default.
    pub fn new() -> Self {
        Params::default()
    }

    /// Sets a numeric parameter (builder style).
    pub fn with(mut self, key: &str, value: f64) -> Self {
        self.0.insert(key.to_owned(), ParamValue::Number(value));
        self
    }

    /// Sets a word-valued parameter (builder style).
    pub fn with_text(mut self, key: &str, value: &str) -> Self {
        self.0
            .insert(key.to_owned(), ParamValue::Text(value.to_owned()));
        self
    }

    /// Parses `KEY=VALUE` pairs (a value that parses as a number is a number, else a word).
    pub fn parse_pairs<S: AsRef<str>>(pairs: &[S]) -> Result<Params, PlannerError> {
        let mut out = Params::new();
        for p in pairs {
            let p = p.as_ref();
            let (k, v) = p
                .split_once('=')
                .ok_or_else(|| PlannerError::InvalidField {
                    field: "--param".into(),
                    message: format!("`{p}` is not of the form KEY=VALUE"),
                })?;
            let (k, v) = (k.trim(), v.trim());
            if k.is_empty() || v.is_empty() {
                return Err(PlannerError::InvalidField {
                    field: "--param".into(),
                    message: format!("`{p}`: the key and the value must not be empty"),
                });
            }
            let value = match v.parse::<f64>() {
                Ok(x) => ParamValue::Number(x),
                Err(_) => ParamValue::Text(v.to_owned()),
            };
            out.0.insert(k.to_owned(), value);
        }
        Ok(out)
    }

    /// The values in the order given.
    pub fn iter(&self) -> impl Iterator<Item = (&str, &ParamValue)> {
        self.0.iter().map(|(k, v)| (k.as_str(), v))
    }
}

/// A resolved parameter value.
#[derive(Debug, Clone, PartialEq)]
pub enum Setting {
    /// A real number.
    Number(f64),
    /// An integer.
    Integer(i64),
    /// A word from the parameter's choices.
    Choice(&'static str),
}

/// Every parameter of a family with its value (the user's or the default), in table order.
#[derive(Debug, Clone, PartialEq)]
pub struct Resolved {
    values: IndexMap<&'static str, Setting>,
}

fn field(key: &str) -> String {
    format!("params.{key}")
}

impl Resolved {
    /// Resolves `params` against `specs`: unknown keys and out-of-range or mistyped values are
    /// errors naming the parameter and its range.
    pub fn new(
        family: &str,
        specs: &[ParamSpec],
        params: &Params,
    ) -> Result<Resolved, PlannerError> {
        for (k, _) in params.iter() {
            if !specs.iter().any(|s| s.name == k) {
                let keys: Vec<&str> = specs.iter().map(|s| s.name).collect();
                return Err(PlannerError::InvalidField {
                    field: field(k),
                    message: format!(
                        "unknown parameter of family {family} (valid keys: {})",
                        keys.join(", ")
                    ),
                });
            }
        }
        let mut values = IndexMap::new();
        for s in specs {
            let given = params.0.get(s.name);
            let bad = |what: String| PlannerError::InvalidField {
                field: field(s.name),
                message: format!(
                    "{what}; expected {} (default {})",
                    s.range_text(),
                    s.default_text()
                ),
            };
            let v = match (s.kind, given) {
                (ParamKind::Number { default, .. }, None) => Setting::Number(default),
                (ParamKind::Integer { default, .. }, None) => Setting::Integer(default),
                (ParamKind::Choice(c), None) => Setting::Choice(c.first().copied().unwrap_or("")),
                (ParamKind::Number { min, max, .. }, Some(ParamValue::Number(x))) => {
                    if !(x.is_finite() && *x >= min && *x <= max) {
                        return Err(bad(format!("{x} is out of range")));
                    }
                    Setting::Number(*x)
                }
                (ParamKind::Integer { min, max, .. }, Some(ParamValue::Number(x))) => {
                    if x.fract() != 0.0 || !x.is_finite() {
                        return Err(bad(format!("{x} is not an integer")));
                    }
                    if *x < min as f64 || *x > max as f64 {
                        return Err(bad(format!("{x} is out of range")));
                    }
                    Setting::Integer(*x as i64)
                }
                (ParamKind::Choice(c), Some(ParamValue::Text(t))) => {
                    match c.iter().find(|w| **w == t.as_str()) {
                        Some(w) => Setting::Choice(w),
                        None => return Err(bad(format!("`{t}` is not a choice"))),
                    }
                }
                (ParamKind::Choice(_), Some(ParamValue::Number(x))) => {
                    return Err(bad(format!("`{x}` is not a choice")))
                }
                (_, Some(ParamValue::Text(t))) => {
                    return Err(bad(format!("`{t}` is not a number")))
                }
            };
            values.insert(s.name, v);
        }
        Ok(Resolved { values })
    }

    /// A numeric parameter (an integer parameter as a number). 0 for an unknown key (a bug the
    /// tests catch: every family reads only keys of its own table).
    pub fn num(&self, key: &str) -> f64 {
        match self.values.get(key) {
            Some(Setting::Number(x)) => *x,
            Some(Setting::Integer(i)) => *i as f64,
            _ => 0.0,
        }
    }

    /// An integer parameter (0 for an unknown key).
    pub fn int(&self, key: &str) -> i64 {
        match self.values.get(key) {
            Some(Setting::Integer(i)) => *i,
            Some(Setting::Number(x)) => *x as i64,
            _ => 0,
        }
    }

    /// A word-valued parameter ("" for an unknown key).
    pub fn choice(&self, key: &str) -> &'static str {
        match self.values.get(key) {
            Some(Setting::Choice(c)) => c,
            _ => "",
        }
    }

    /// The values as a JSON object (recorded in the scenario's `generator.params`).
    pub fn to_json(&self) -> Value {
        let mut m = Map::new();
        for (k, v) in &self.values {
            let v = match v {
                Setting::Number(x) => json!(x),
                Setting::Integer(i) => json!(i),
                Setting::Choice(c) => json!(c),
            };
            m.insert((*k).to_owned(), v);
        }
        Value::Object(m)
    }

    /// `k=v` pairs of the values that differ from the defaults (for the `source` command line).
    pub fn non_default_pairs(&self, specs: &[ParamSpec]) -> Vec<String> {
        specs
            .iter()
            .filter_map(|s| {
                let v = self.values.get(s.name)?;
                let (is_default, text) = match (s.kind, v) {
                    (ParamKind::Number { default, .. }, Setting::Number(x)) => {
                        (*x == default, format!("{x}"))
                    }
                    (ParamKind::Integer { default, .. }, Setting::Integer(i)) => {
                        (*i == default, format!("{i}"))
                    }
                    (ParamKind::Choice(c), Setting::Choice(w)) => {
                        (c.first() == Some(w), (*w).to_owned())
                    }
                    _ => (true, String::new()),
                };
                (!is_default).then(|| format!("{}={text}", s.name))
            })
            .collect()
    }
}
