//! HiGHS options from [`Options`]: the one place where the backend, its branch-and-bound
//! relaxations and the outer-approximation masters set up a HiGHS instance.

use super::ffi::{HighsError, HighsModel};
use modeling::Options;

/// Applies `options` to a HiGHS instance: `output_flag`, `threads`, `parallel`,
/// `random_seed`, `time_limit`, `mip_rel_gap`, `mip_abs_gap`, `mip_max_nodes`.
pub(crate) fn configure(h: &mut HighsModel, options: &Options) -> Result<(), HighsError> {
    h.set_bool_option("output_flag", options.verbose)?;
    let threads = i32::try_from(options.threads.max(1)).unwrap_or(i32::MAX);
    h.set_int_option("threads", threads)?;
    h.set_string_option("parallel", if threads == 1 { "off" } else { "choose" })?;
    let seed = i32::try_from(options.seed % (1u64 << 31)).unwrap_or(0);
    h.set_int_option("random_seed", seed)?;
    if let Some(t) = options.time_limit {
        h.set_double_option("time_limit", t.as_secs_f64())?;
    }
    h.set_double_option("mip_rel_gap", options.rel_gap)?;
    h.set_double_option("mip_abs_gap", options.abs_gap)?;
    if let Some(n) = options.node_limit {
        h.set_int_option("mip_max_nodes", i32::try_from(n).unwrap_or(i32::MAX))?;
    }
    Ok(())
}
