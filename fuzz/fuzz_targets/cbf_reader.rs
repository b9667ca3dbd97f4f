//! libFuzzer target (not yet in Cargo.toml's `[[bin]]` list): `modeling::format::cbf::read_cbf`
//! on every input: `Ok` or an error with a message, never a panic or an unbounded allocation
//! (CBF headers declare sizes up front: a reader must not trust them before the data).
//! Enable it once `read_cbf` is merged (add the `[[bin]]` entry, a seed corpus in
//! `seeds/cbf_reader/` and a replay test).
#![no_main]

use libfuzzer_sys::fuzz_target;
use modeling::format::cbf::read_cbf;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Err(e) = read_cbf(text) {
        assert!(!e.to_string().is_empty(), "empty error message");
    }
});
