//! libFuzzer target (not yet in Cargo.toml's `[[bin]]` list): `modeling::format::lp::read_lp`
//! on every input, with the contract of `strider_fuzz::mps_reader`: `Ok` or an error with a
//! message, never a panic; an accepted form written back with `write_lp` reads again with the
//! same shape. Enable it once `read_lp` is merged (add the `[[bin]]` entry, a seed corpus in
//! `seeds/lp_reader/`, e.g. `strider export ... --format lp`, and a replay test).
#![no_main]

use libfuzzer_sys::fuzz_target;
use modeling::format::lp::{read_lp, write_lp};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match read_lp(text) {
        Ok(form) => {
            let again = read_lp(&write_lp(&form))
                .unwrap_or_else(|e| panic!("written LP does not read back: {e}"));
            assert_eq!(
                (again.num_rows(), again.num_cols()),
                (form.num_rows(), form.num_cols()),
                "LP round trip changed the shape"
            );
        }
        Err(e) => assert!(!e.to_string().is_empty(), "empty error message"),
    }
});
