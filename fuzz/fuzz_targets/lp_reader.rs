//! libFuzzer target: [`strider_fuzz::lp_reader`] on every input (`read_lp` and a write/read
//! round trip; see the harness docs).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| strider_fuzz::lp_reader(data));
