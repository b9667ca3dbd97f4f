//! The integration tests of `strider`, one module per file of `tests/`, built as one test binary
//! (`autotests = false` in Cargo.toml): one binary links HiGHS once and runs all the tests with
//! the harness's threads, instead of one binary per file. Run one file's tests with
//! `cargo test --release --test integration <file>::`.

mod batch_cli;
mod bench_compare;
mod campaign;
mod cli;
mod examples;
mod fuzz_corpus;
mod generate_cli;
mod import_circles;
mod json_mutations;
mod limits;
mod solve_cli;
mod terrain_cli;
mod viewer;
