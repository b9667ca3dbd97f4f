//! The integration tests of `solvers`, one module per file of `tests/`, built as one test binary
//! (`autotests = false` in Cargo.toml): one binary links HiGHS once and runs all the tests with
//! the harness's threads, instead of one binary per file. Run one file's tests with
//! `cargo test --release -p solvers --test integration <file>::`.

mod problems;

mod conformance;
mod instances;
mod interrupts;
mod library;
mod mps_round_trip;
mod random_cross_check;
mod sessions;
mod start_values;
mod time_limits;
