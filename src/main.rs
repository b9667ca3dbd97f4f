//! The `strider` command line: `plan`, `check`, `export`, `solve`, `scenarios`, `bench`, `generate`.
//!
//! Exit codes: 0 success; 2 bad input (malformed JSON, a validation error — the message names the
//! field); 1 no plan (infeasible, a limit without incumbent) or a plan that fails `check`.

mod cli;
mod plots;

use std::process::ExitCode;

fn main() -> ExitCode {
    match cli::run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", e.message);
            ExitCode::from(e.code)
        }
    }
}
