//! The integration tests of `modeling`, one module per file of `tests/`, built as one test binary
//! (`autotests = false` in Cargo.toml): one binary links HiGHS once and runs all the tests with
//! the harness's threads, instead of one binary per file. Run one file's tests with
//! `cargo test --release -p modeling --test integration <file>::`.

mod check;
mod errors;
mod formats;
mod layers;
mod lowering;
mod properties;
#[path = "reformulations/main.rs"]
mod reformulations;
mod snapshots;
