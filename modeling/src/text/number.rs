//! The canonical number formats, written once for the dumps and every file writer.
//!
//! - [`num`], the dumps' format: rounded to 12 significant digits (so round-off noise such as
//!   `0.30000000000000004` prints as `0.3` and snapshots stay stable), integers without a
//!   fraction, `inf` / `-inf` / `NaN`, plain decimal in `[1e-4, 1e15)` and scientific outside.
//! - [`exact_num`], the files' format: the shortest decimal that reads back to the same `f64`
//!   (Rust's `Display`, which round-trips), same plain/scientific switch, `inf` / `-inf`.
//! - [`exact_num_or_infinite`]: [`exact_num`] with the format's own spelling of ±∞ (`+inf` in LP
//!   files, `1e30` in MPS files).

/// Magnitudes written in plain decimal; anything else is written in scientific notation.
const PLAIN: std::ops::Range<f64> = 1e-4..1e15;

/// A finite non-zero `v` in plain decimal inside [`PLAIN`], scientific outside.
fn plain_or_scientific(v: f64) -> String {
    if PLAIN.contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// A number in the dumps' fixed format: rounded to 12 significant digits, integers without a
/// fraction, `inf`/`-inf`, shortest decimal otherwise, scientific outside `[1e-4, 1e15)`.
/// (LP/MPS writers use the exact value, [`exact_num`].)
pub fn num(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    if v == f64::INFINITY {
        return "inf".into();
    }
    if v == f64::NEG_INFINITY {
        return "-inf".into();
    }
    if v.is_nan() {
        return "NaN".into();
    }
    // 12 significant digits: hides round-off noise (0.30000000000000004 → 0.3) and stays stable.
    let v: f64 = format!("{v:.11e}").parse().unwrap_or(v);
    plain_or_scientific(v)
}

/// A number written exactly (shortest decimal that round-trips), for LP/MPS/CBF files.
pub fn exact_num(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.is_infinite() {
        if v > 0.0 {
            "inf".into()
        } else {
            "-inf".into()
        }
    } else {
        plain_or_scientific(v)
    }
}

/// [`exact_num`], with `+∞` written as `plus_infinity` and `−∞` as `minus_infinity`.
pub fn exact_num_or_infinite(v: f64, plus_infinity: &str, minus_infinity: &str) -> String {
    if v == f64::INFINITY {
        plus_infinity.into()
    } else if v == f64::NEG_INFINITY {
        minus_infinity.into()
    } else {
        exact_num(v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dump_format_rounds_and_files_round_trip() {
        assert_eq!(num(0.1 + 0.2), "0.3");
        assert_eq!(exact_num(0.1 + 0.2), "0.30000000000000004");
        assert_eq!(num(2.0), "2");
        assert_eq!(num(1e-5), "1e-5");
        assert_eq!(num(f64::NEG_INFINITY), "-inf");
        assert_eq!(exact_num(-3e20), "-3e20");
        assert_eq!(exact_num_or_infinite(f64::INFINITY, "+inf", "-inf"), "+inf");
        assert_eq!(
            exact_num_or_infinite(f64::NEG_INFINITY, "1e30", "-1e30"),
            "-1e30"
        );
        assert_eq!(exact_num_or_infinite(0.5, "1e30", "-1e30"), "0.5");
    }
}
