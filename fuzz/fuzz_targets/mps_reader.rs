//! libFuzzer target: [`strider_fuzz::mps_reader`] on every input (see that function for the oracle).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| strider_fuzz::mps_reader(data));
