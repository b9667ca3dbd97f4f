//! libFuzzer target: [`strider_fuzz::cbf_reader`] on every input (`read_cbf` and a write/read
//! round trip; see the harness docs).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| strider_fuzz::cbf_reader(data));
