//! libFuzzer target: [`strider_fuzz::plan_checker`] on every input (see that function for the oracle).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| strider_fuzz::plan_checker(data));
