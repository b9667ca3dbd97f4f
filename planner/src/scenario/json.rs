//! Strict JSON reading helpers shared by the scenario and robot loaders.
//!
//! The loaders parse text into a [`serde_json::Value`] (rejecting duplicate object keys, with
//! serde's line/column in the message), then walk the value by hand so that every error names the
//! offending field as a JSON path (`regions[2].vertices[1][0]`). Nothing here panics on any input.

use serde::de::{self, Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};
use serde_json::{Map, Value};
use std::fmt;

use crate::error::PlannerError;

/// Largest accepted magnitude of a coordinate, in metres ([`crate::limits::MAX_COORDINATE`]).
pub(crate) const MAX_COORDINATE: f64 = crate::limits::MAX_COORDINATE;

/// Parses JSON text strictly: syntax errors, numbers out of range and duplicate keys become
/// [`PlannerError::Json`] with serde's line and column.
pub(crate) fn parse_strict(text: &str) -> Result<Value, PlannerError> {
    let mut de = serde_json::Deserializer::from_str(text);
    let value = StrictValue::deserialize(&mut de).map_err(|e| PlannerError::Json(e.to_string()))?;
    de.end().map_err(|e| PlannerError::Json(e.to_string()))?;
    Ok(value.0)
}

/// A [`Value`] whose deserialisation rejects duplicate object keys.
struct StrictValue(Value);

impl<'de> Deserialize<'de> for StrictValue {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_any(StrictVisitor).map(StrictValue)
    }
}

struct StrictVisitor;

impl<'de> Visitor<'de> for StrictVisitor {
    type Value = Value;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("any JSON value")
    }
    fn visit_bool<E: de::Error>(self, v: bool) -> Result<Value, E> {
        Ok(Value::Bool(v))
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Value, E> {
        Ok(Value::from(v))
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Value, E> {
        Ok(Value::from(v))
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Value, E> {
        serde_json::Number::from_f64(v)
            .map(Value::Number)
            .ok_or_else(|| E::custom("non-finite number"))
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<Value, E> {
        Ok(Value::String(v.to_owned()))
    }
    fn visit_string<E: de::Error>(self, v: String) -> Result<Value, E> {
        Ok(Value::String(v))
    }
    fn visit_unit<E: de::Error>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }
    fn visit_none<E: de::Error>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
        let mut out = Vec::new();
        while let Some(StrictValue(v)) = seq.next_element()? {
            out.push(v);
        }
        Ok(Value::Array(out))
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Value, A::Error> {
        let mut out = Map::new();
        while let Some(key) = map.next_key::<String>()? {
            if out.contains_key(&key) {
                return Err(de::Error::custom(format!("duplicate key `{key}`")));
            }
            let StrictValue(v) = map.next_value()?;
            out.insert(key, v);
        }
        Ok(Value::Object(out))
    }
}

/// An [`PlannerError::InvalidField`] for `field`.
pub(crate) fn invalid(field: &str, message: impl Into<String>) -> PlannerError {
    PlannerError::InvalidField {
        field: if field.is_empty() {
            "(root)".to_owned()
        } else {
            field.to_owned()
        },
        message: message.into(),
    }
}

/// `path.key` (or `key` at the root).
pub(crate) fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_owned()
    } else {
        format!("{path}.{key}")
    }
}

/// `path[i]`.
pub(crate) fn index(path: &str, i: usize) -> String {
    format!("{path}[{i}]")
}

/// A short description of what a value is, for "expected X, found Y" messages.
pub(crate) fn describe(v: &Value) -> String {
    match v {
        Value::Null => "null".to_owned(),
        Value::Bool(b) => format!("boolean {b}"),
        Value::Number(n) => format!("number {n}"),
        Value::String(s) => {
            let short: String = s.chars().take(40).collect();
            format!("string {short:?}")
        }
        Value::Array(a) => format!("an array of {} elements", a.len()),
        Value::Object(_) => "an object".to_owned(),
    }
}

/// An object view that knows its JSON path and which keys it accepts.
pub(crate) struct Obj<'a> {
    path: String,
    map: &'a Map<String, Value>,
}

impl<'a> Obj<'a> {
    /// Views `v` as an object at `path`, rejecting keys outside `allowed`.
    pub(crate) fn new(v: &'a Value, path: &str, allowed: &[&str]) -> Result<Self, PlannerError> {
        let map = v
            .as_object()
            .ok_or_else(|| invalid(path, format!("expected an object, found {}", describe(v))))?;
        for key in map.keys() {
            if !allowed.contains(&key.as_str()) {
                return Err(invalid(
                    &join(path, key),
                    format!("unknown field (expected one of: {})", allowed.join(", ")),
                ));
            }
        }
        Ok(Obj {
            path: path.to_owned(),
            map,
        })
    }

    /// The path of `key` inside this object.
    pub(crate) fn path_of(&self, key: &str) -> String {
        join(&self.path, key)
    }

    /// A required field.
    pub(crate) fn req(&self, key: &str) -> Result<&'a Value, PlannerError> {
        match self.map.get(key) {
            Some(v) => Ok(v),
            None => Err(invalid(&self.path_of(key), "missing field")),
        }
    }

    /// An optional field; `null` counts as absent.
    pub(crate) fn opt(&self, key: &str) -> Option<&'a Value> {
        self.map.get(key).filter(|v| !v.is_null())
    }
}

/// A finite number.
pub(crate) fn number(v: &Value, path: &str) -> Result<f64, PlannerError> {
    match v.as_f64() {
        Some(x) if x.is_finite() => Ok(x),
        Some(x) => Err(invalid(
            path,
            format!("expected a finite number, found {x}"),
        )),
        None => Err(invalid(
            path,
            format!("expected a finite number, found {}", describe(v)),
        )),
    }
}

/// A finite number > 0.
pub(crate) fn positive(v: &Value, path: &str) -> Result<f64, PlannerError> {
    let x = number(v, path)?;
    check_positive(x, path)
}

/// `x` if finite and > 0, else an error naming `path`.
pub(crate) fn check_positive(x: f64, path: &str) -> Result<f64, PlannerError> {
    if !x.is_finite() {
        Err(invalid(
            path,
            format!("expected a finite number, found {x}"),
        ))
    } else if x <= 0.0 {
        Err(invalid(path, format!("must be > 0, found {x}")))
    } else {
        Ok(x)
    }
}

/// `x` if finite, else an error naming `path`.
pub(crate) fn check_finite(x: f64, path: &str) -> Result<f64, PlannerError> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(invalid(
            path,
            format!("expected a finite number, found {x}"),
        ))
    }
}

/// A coordinate: finite with magnitude at most [`MAX_COORDINATE`].
pub(crate) fn coordinate(v: &Value, path: &str) -> Result<f64, PlannerError> {
    let x = number(v, path)?;
    check_coordinate(x, path)
}

/// `x` if it is a valid coordinate, else an error naming `path`.
pub(crate) fn check_coordinate(x: f64, path: &str) -> Result<f64, PlannerError> {
    check_finite(x, path)?;
    if x.abs() > MAX_COORDINATE {
        Err(invalid(
            path,
            format!("coordinate {x} is out of range (|x| <= {MAX_COORDINATE:e} m)"),
        ))
    } else {
        Ok(x)
    }
}

/// A non-negative integer.
pub(crate) fn integer(v: &Value, path: &str) -> Result<u64, PlannerError> {
    v.as_u64().ok_or_else(|| {
        invalid(
            path,
            format!("expected a non-negative integer, found {}", describe(v)),
        )
    })
}

/// A string.
pub(crate) fn string<'a>(v: &'a Value, path: &str) -> Result<&'a str, PlannerError> {
    v.as_str()
        .ok_or_else(|| invalid(path, format!("expected a string, found {}", describe(v))))
}

/// A non-empty string.
pub(crate) fn name(v: &Value, path: &str) -> Result<String, PlannerError> {
    let s = string(v, path)?;
    if s.trim().is_empty() {
        Err(invalid(path, "must not be empty"))
    } else {
        Ok(s.to_owned())
    }
}

/// An array.
pub(crate) fn array<'a>(v: &'a Value, path: &str) -> Result<&'a [Value], PlannerError> {
    v.as_array()
        .map(Vec::as_slice)
        .ok_or_else(|| invalid(path, format!("expected an array, found {}", describe(v))))
}

/// An array of exactly `N` coordinates.
pub(crate) fn point<const N: usize>(v: &Value, path: &str) -> Result<[f64; N], PlannerError> {
    let items = array(v, path)?;
    if items.len() != N {
        return Err(invalid(
            path,
            format!("expected {N} numbers, found {} elements", items.len()),
        ));
    }
    let mut out = [0.0; N];
    for (i, (slot, item)) in out.iter_mut().zip(items).enumerate() {
        *slot = coordinate(item, &index(path, i))?;
    }
    Ok(out)
}

/// An array of exactly `N` finite positive numbers.
pub(crate) fn positive_array<const N: usize>(
    v: &Value,
    path: &str,
) -> Result<[f64; N], PlannerError> {
    let items = array(v, path)?;
    if items.len() != N {
        return Err(invalid(
            path,
            format!("expected {N} numbers, found {} elements", items.len()),
        ));
    }
    let mut out = [0.0; N];
    for (i, (slot, item)) in out.iter_mut().zip(items).enumerate() {
        *slot = positive(item, &index(path, i))?;
    }
    Ok(out)
}

/// Serialises `x` as a JSON number (non-finite values, which validated data never holds, as null).
pub(crate) fn num(x: f64) -> Value {
    serde_json::Number::from_f64(x)
        .map(Value::Number)
        .unwrap_or(Value::Null)
}

/// Serialises a slice of numbers as a JSON array.
pub(crate) fn nums(xs: &[f64]) -> Value {
    Value::Array(xs.iter().copied().map(num).collect())
}
