//! libFuzzer target: [`strider_fuzz::scenario_loader`] on every input (see that function for the oracle).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| strider_fuzz::scenario_loader(data));
