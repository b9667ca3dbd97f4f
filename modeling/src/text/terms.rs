//! Expressions and ranges as the dumps write them: `2 x - y + 1`, `x + y <= 3`,
//! `1 <= x <= 2`. Terms come as `(name, coefficient)` pairs in the caller's (canonical) order;
//! zero coefficients are skipped, a coefficient of 1 is not written, numbers use
//! [`num`](super::number::num).

use super::number::num;
use std::fmt::Write;

/// `a₁ n₁ ± a₂ n₂ ± … ± c`: the non-zero terms, then the constant (alone when there are no
/// terms, e.g. `0`).
pub fn terms(pairs: &[(String, f64)], constant: f64) -> String {
    let pairs: Vec<&(String, f64)> = pairs.iter().filter(|(_, a)| *a != 0.0).collect();
    let mut s = String::new();
    for (k, (name, a)) in pairs.iter().enumerate() {
        let (sign, mag) = if *a < 0.0 { ("-", -a) } else { ("+", *a) };
        if k == 0 {
            if sign == "-" {
                s.push('-');
            }
        } else {
            let _ = write!(s, " {sign} ");
        }
        if mag == 1.0 {
            s.push_str(name);
        } else {
            let _ = write!(s, "{} {}", num(mag), name);
        }
    }
    if constant != 0.0 || pairs.is_empty() {
        if pairs.is_empty() {
            s.push_str(&num(constant));
        } else if constant < 0.0 {
            let _ = write!(s, " - {}", num(-constant));
        } else {
            let _ = write!(s, " + {}", num(constant));
        }
    }
    s
}

/// `body = v`, `body <= hi`, `body >= lo` or `lo <= body <= hi`.
pub fn range(lo: f64, hi: f64, body: &str) -> String {
    if lo == hi {
        format!("{body} = {}", num(hi))
    } else if lo == f64::NEG_INFINITY {
        format!("{body} <= {}", num(hi))
    } else if hi == f64::INFINITY {
        format!("{body} >= {}", num(lo))
    } else {
        format!("{} <= {body} <= {}", num(lo), num(hi))
    }
}
