//! The integration tests of `planner`, one module per file of `tests/`, built as one test binary
//! (`autotests = false` in Cargo.toml): one binary links HiGHS once and runs all the tests with
//! the harness's threads, instead of one binary per file. Run one file's tests with
//! `cargo test --release -p planner --test integration <file>::`.

mod terrain_maps;

mod contact_model;
mod contact_parts;
mod contact_plans;
mod cwc_stances;
mod degenerate;
mod engine_choice;
mod first_swing;
mod generate;
mod hexapod;
mod motion_parts;
mod motion_plans;
mod region_pruning;
mod replan;
mod swing_paths;
mod terrain;
mod terrain_plans;
mod zmp_models;
