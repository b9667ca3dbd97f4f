//! [`HighsModel`]: a small safe wrapper over the HiGHS C API of `highs-sys` — the **only** place
//! in this crate that contains `unsafe` code.
//!
//! A `HighsModel` owns one `Highs` instance (`Highs_create`, freed by `Highs_destroy` on drop)
//! holding a model of the form
//!
//! ```text
//! minimise   cᵀx + ½ xᵀQx + offset          (Q symmetric, passed as its lower triangle)
//! subject to row_lo ≤ A x ≤ row_hi,   col_lo ≤ x ≤ col_hi,   x_j ∈ ℤ for integer columns
//! ```
//!
//! which is exactly [`modeling::MilpForm`]; [`HighsModel::pass_form`] loads one (CSC matrix,
//! bounds with ±∞ translated to HiGHS's infinity, integrality, Hessian, real row and column
//! names). The model can then be modified in place and re-solved with a warm start
//! ([`add_rows`](HighsModel::add_rows), [`add_cols`](HighsModel::add_cols),
//! [`change_col_bounds`](HighsModel::change_col_bounds), …), which is what an outer-approximation
//! master or a branch-and-bound relaxation needs: HiGHS keeps the last basis, so dual simplex
//! restarts from it.
//!
//! Memory safety: every slice passed to HiGHS is checked for its length first (a malformed form
//! is an [`HighsError`], never an out-of-bounds read), strings go through `CString`, and solution
//! buffers are sized to the largest dimensions the instance ever held, so HiGHS never writes past
//! them. Every C status code is checked; `kHighsStatusError` becomes an `HighsError`.
//!
//! Threads: HiGHS keeps one task scheduler per OS thread, created by the first `run` on that
//! thread with the `threads` option of that run, and refuses a later run asking for another
//! count. [`HighsModel::run`] therefore resets the calling thread's scheduler when the requested
//! count differs from the one it was created with. New instances default to one thread,
//! `parallel = off`, `random_seed = 0` and no output (deterministic and silent).
//!
//! Deadlines: [`HighsModel::set_deadline`] installs a user callback (`Highs_setCallback`) on the
//! simplex, IPM, QP and MIP interrupt hooks (`kHighsCallbackMipInterrupt`, …) that sets
//! `user_interrupt` once the wall clock passes the deadline; the run then ends with
//! `kHighsModelStatusInterrupt` ([`ModelStatus::Interrupt`]) and keeps its incumbent. Unlike
//! HiGHS's `time_limit` option this is measured on our clock, so a caller's limit holds across
//! re-solves and set-up work. [`HighsModel::set_interrupt`] hands the same callback an
//! interrupt flag (`modeling::Interrupt`): a raised flag interrupts the run the same way. Both
//! live in a heap cell owned by the instance (its address is what HiGHS holds), so moving a
//! `HighsModel` keeps the pointer valid.

use super::status::ModelStatus;
use highs_sys as sys;
use modeling::{Interrupt, MilpForm};
use std::cell::{Cell, RefCell};
use std::ffi::{c_void, CString};
use std::path::Path;
use std::ptr::{self, NonNull};
use std::time::Instant;

/// An error reported by (or detected before calling) the HiGHS C API.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("HiGHS {call}: {message}")]
pub struct HighsError {
    /// The C function (or wrapper method) that failed.
    pub call: &'static str,
    /// What went wrong.
    pub message: String,
}

impl HighsError {
    fn new(call: &'static str, message: impl Into<String>) -> Self {
        HighsError {
            call,
            message: message.into(),
        }
    }
}

impl From<HighsError> for modeling::SolveError {
    fn from(e: HighsError) -> Self {
        modeling::SolveError::Backend {
            backend: "highs".into(),
            message: e.to_string(),
        }
    }
}

/// A row for [`HighsModel::add_rows`]: `(lo, hi, &[(column, coefficient)])`, i.e.
/// `lo ≤ Σ a_j x_j ≤ hi` (either side may be infinite).
pub type NewRow<'a> = (f64, f64, &'a [(usize, f64)]);

/// A column for [`HighsModel::add_cols`]: `(cost, lo, hi, &[(row, coefficient)])`.
pub type NewCol<'a> = (f64, f64, f64, &'a [(usize, f64)]);

/// The status a HiGHS call returned when it did not fail.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CallStatus {
    /// `kHighsStatusOk`.
    Ok,
    /// `kHighsStatusWarning` (the call did its work but HiGHS logged a warning).
    Warning,
}

thread_local! {
    /// The `threads` value the calling thread's HiGHS scheduler was created with (0 = HiGHS's
    /// default, all cores), `None` before the first run on this thread.
    static SCHEDULER_THREADS: Cell<Option<i32>> = const { Cell::new(None) };
}

/// Converts a count or index to HiGHS's integer type.
fn hint(what: &'static str, v: usize) -> Result<sys::HighsInt, HighsError> {
    sys::HighsInt::try_from(v)
        .map_err(|_| HighsError::new(what, format!("{v} does not fit HiGHS's 32-bit integers")))
}

fn hints(what: &'static str, v: &[usize]) -> Result<Vec<sys::HighsInt>, HighsError> {
    v.iter().map(|&x| hint(what, x)).collect()
}

fn cstring(what: &'static str, s: &str) -> Result<CString, HighsError> {
    CString::new(s).map_err(|_| HighsError::new(what, format!("`{s}` contains a NUL byte")))
}

fn path_cstring(what: &'static str, path: &Path) -> Result<CString, HighsError> {
    let s = path.to_str().ok_or_else(|| {
        HighsError::new(what, format!("path {} is not valid UTF-8", path.display()))
    })?;
    if s.is_empty() {
        return Err(HighsError::new(what, "empty path"));
    }
    cstring(what, s)
}

fn check_len(call: &'static str, what: &str, len: usize, want: usize) -> Result<(), HighsError> {
    if len != want {
        return Err(HighsError::new(
            call,
            format!("{what} has length {len}, expected {want}"),
        ));
    }
    Ok(())
}

/// Pointer of a slice, or null for an empty one (HiGHS accepts null for absent data).
fn ptr_or_null<T>(v: &[T]) -> *const T {
    if v.is_empty() {
        ptr::null()
    } else {
        v.as_ptr()
    }
}

/// The arrays `Highs_passModel` reads for one [`MilpForm`] (see `HighsModel::model_arrays`).
struct PassModelArrays {
    /// `OBJECTIVE_SENSE_MINIMIZE`, or `MAXIMIZE` for a negated form loaded in native sense.
    sense: sys::HighsInt,
    /// +1, or −1 when the stored (negated) objective is flipped back.
    sign: f64,
    cost: Vec<f64>,
    col_lo: Vec<f64>,
    col_hi: Vec<f64>,
    row_lo: Vec<f64>,
    row_hi: Vec<f64>,
    a_start: Vec<sys::HighsInt>,
    a_index: Vec<sys::HighsInt>,
    q_start: Vec<sys::HighsInt>,
    q_index: Vec<sys::HighsInt>,
    q_value: Vec<f64>,
    integrality: Vec<sys::HighsInt>,
}

/// Checks every length and index HiGHS will read from `form`: bound and integrality vectors
/// against the dimensions, the CSC matrix (shape, monotone column pointers ending at nnz, row
/// indices `< m`) and the Hessian (upper-triangle entries inside `n × n`).
fn validate_form(call: &'static str, form: &MilpForm) -> Result<(), HighsError> {
    let n = form.num_cols();
    let m = form.num_rows();
    check_len(call, "col_lo", form.col_lo.len(), n)?;
    check_len(call, "col_hi", form.col_hi.len(), n)?;
    check_len(call, "integrality", form.integrality.len(), n)?;
    check_len(call, "row_hi", form.row_hi.len(), m)?;
    let a = &form.a;
    if a.ncols != n || a.nrows != m {
        return Err(HighsError::new(
            call,
            format!("matrix is {}×{}, expected {m}×{n}", a.nrows, a.ncols),
        ));
    }
    check_len(call, "matrix col_ptr", a.col_ptr.len(), n + 1)?;
    check_len(call, "matrix values", a.values.len(), a.row_idx.len())?;
    if a.col_ptr.first() != Some(&0)
        || a.col_ptr.windows(2).any(|w| w[0] > w[1])
        || a.col_ptr[n] != a.row_idx.len()
    {
        return Err(HighsError::new(
            call,
            "matrix column pointers are malformed",
        ));
    }
    if let Some(&i) = a.row_idx.iter().find(|&&i| i >= m) {
        return Err(HighsError::new(call, format!("matrix row index {i} ≥ {m}")));
    }
    if let Some(&(i, j, _)) = form.q.iter().find(|&&(i, j, _)| i > j || j >= n) {
        return Err(HighsError::new(
            call,
            format!("Hessian entry ({i}, {j}) is not in the upper triangle of {n}×{n}"),
        ));
    }
    Ok(())
}

/// Sparse rows or columns in compressed form, checked and converted for HiGHS.
struct Compressed {
    starts: Vec<sys::HighsInt>,
    index: Vec<sys::HighsInt>,
    values: Vec<f64>,
}

impl Compressed {
    /// From a list of sparse vectors whose indices must be `< bound`.
    fn from_vectors(
        call: &'static str,
        vectors: &[&[(usize, f64)]],
        bound: usize,
    ) -> Result<Self, HighsError> {
        let mut starts = Vec::with_capacity(vectors.len());
        let mut index = Vec::new();
        let mut values = Vec::new();
        for v in vectors {
            starts.push(hint(call, index.len())?);
            for &(j, a) in v.iter() {
                if j >= bound {
                    return Err(HighsError::new(
                        call,
                        format!("index {j} out of range (only {bound})"),
                    ));
                }
                if !a.is_finite() {
                    return Err(HighsError::new(
                        call,
                        format!("coefficient {a} on index {j}"),
                    ));
                }
                index.push(hint(call, j)?);
                values.push(a);
            }
        }
        Ok(Compressed {
            starts,
            index,
            values,
        })
    }
}

/// One HiGHS instance and the model it holds. See the module docs of `highs/ffi.rs` for the conventions.
///
/// ```
/// use solvers::highs::{HighsModel, ModelStatus};
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// let mut m = modeling::Model::new("demo");
/// let x = m.continuous("x", 0.0, 4.0)?;
/// let y = m.continuous("y", 0.0, 4.0)?;
/// m.add_constraint("cap", (x + y).leq(5.0))?;
/// m.maximize(2.0 * x + y)?; // stored negated: minimise −2x − y
/// let form = modeling::MilpForm::from_model(&m)?;
/// let mut h = HighsModel::new()?;
/// h.pass_form(&form, true)?;
/// assert_eq!(h.run()?, ModelStatus::Optimal);
/// assert!((h.objective_value() + 9.0).abs() < 1e-9);
/// // Warm-started re-solve after adding the cut x ≤ 3 (as a row).
/// h.add_rows(&[(f64::NEG_INFINITY, 3.0, &[(0, 1.0)][..])])?;
/// assert_eq!(h.run()?, ModelStatus::Optimal);
/// assert!((h.objective_value() + 8.0).abs() < 1e-9);
/// # Ok(()) }
/// ```
pub struct HighsModel {
    ptr: NonNull<c_void>,
    inf: f64,
    /// The deadline and flag read by the interrupt callback (boxed: HiGHS holds its address).
    stop: Box<StopData>,
    /// The `objective_bound` option last set by [`HighsModel::set_objective_bound`].
    objective_bound: f64,
    /// True once the callback is installed.
    callback_set: bool,
    threads: i32,
    max_cols: usize,
    max_rows: usize,
}

/// What the interrupt callback reads: the deadline and the interrupt flag.
#[derive(Default)]
struct StopData {
    deadline: Cell<Option<Instant>>,
    interrupt: RefCell<Option<Interrupt>>,
}

/// The interrupt callback of [`HighsModel::set_deadline`] and [`HighsModel::set_interrupt`]:
/// sets `user_interrupt` once the deadline in `data` has passed or its flag is raised.
unsafe extern "C" fn deadline_callback(
    _callback_type: std::os::raw::c_int,
    _message: *const std::os::raw::c_char,
    _data_out: *const sys::HighsCallbackDataOut,
    data_in: *mut sys::HighsCallbackDataIn,
    data: *mut c_void,
) {
    if data.is_null() || data_in.is_null() {
        return;
    }
    // SAFETY: `data` is the `StopData` registered by `install_callback`, alive for the
    // instance's lifetime; it is only read here (runs are synchronous: no borrow is held).
    let stop = unsafe { &*(data as *const StopData) };
    let raised = stop
        .interrupt
        .try_borrow()
        .is_ok_and(|i| i.as_ref().is_some_and(Interrupt::is_interrupted));
    if raised || stop.deadline.get().is_some_and(|d| Instant::now() >= d) {
        // SAFETY: HiGHS passes a valid, writable `HighsCallbackDataIn` to interrupt callbacks.
        unsafe { (*data_in).user_interrupt = 1 };
    }
}

impl std::fmt::Debug for HighsModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("HighsModel")
            .field("cols", &self.num_cols())
            .field("rows", &self.num_rows())
            .field("threads", &self.threads)
            .finish()
    }
}

impl Drop for HighsModel {
    fn drop(&mut self) {
        // SAFETY: `ptr` came from `Highs_create`, is non-null, and is destroyed exactly once.
        unsafe { sys::Highs_destroy(self.ptr.as_ptr()) }
    }
}

// SAFETY: a `Highs` instance holds no thread-affine state (the task scheduler is looked up from
// the calling thread at every run), and `&mut self` on every mutating method rules out concurrent
// use, so moving an instance to another thread is sound. It is not `Sync`.
unsafe impl Send for HighsModel {}

impl HighsModel {
    /// A fresh instance with an empty model: silent, one thread, `parallel = off`, seed 0.
    pub fn new() -> Result<Self, HighsError> {
        // SAFETY: plain constructor without arguments.
        let raw = unsafe { sys::Highs_create() };
        let ptr = NonNull::new(raw)
            .ok_or_else(|| HighsError::new("Highs_create", "returned a null instance"))?;
        // SAFETY: valid instance.
        let inf = unsafe { sys::Highs_getInfinity(ptr.as_ptr()) };
        let mut h = HighsModel {
            ptr,
            inf,
            stop: Box::default(),
            objective_bound: f64::INFINITY,
            callback_set: false,
            threads: 0,
            max_cols: 0,
            max_rows: 0,
        };
        h.set_bool_option("output_flag", false)?;
        h.set_int_option("threads", 1)?;
        h.set_string_option("parallel", "off")?;
        h.set_int_option("random_seed", 0)?;
        Ok(h)
    }

    fn raw(&self) -> *mut c_void {
        self.ptr.as_ptr()
    }

    fn check(&self, call: &'static str, status: sys::HighsInt) -> Result<CallStatus, HighsError> {
        match status {
            sys::STATUS_OK => Ok(CallStatus::Ok),
            sys::STATUS_WARNING => Ok(CallStatus::Warning),
            sys::STATUS_ERROR => Err(HighsError::new(call, "returned kHighsStatusError")),
            other => Err(HighsError::new(
                call,
                format!("returned unknown status {other}"),
            )),
        }
    }

    /// Records the current dimensions so solution buffers are always large enough.
    fn note_dims(&mut self) {
        self.max_cols = self.max_cols.max(self.num_cols());
        self.max_rows = self.max_rows.max(self.num_rows());
    }

    /// HiGHS's infinity (bounds at or beyond it are infinite).
    pub fn infinity(&self) -> f64 {
        self.inf
    }

    fn bound(&self, call: &'static str, v: f64) -> Result<f64, HighsError> {
        if v.is_nan() {
            return Err(HighsError::new(call, "NaN bound"));
        }
        Ok(v.clamp(-self.inf, self.inf))
    }

    fn bounds(&self, call: &'static str, v: &[f64]) -> Result<Vec<f64>, HighsError> {
        v.iter().map(|&x| self.bound(call, x)).collect()
    }

    // ------------------------------------------------------------------ options

    /// Sets a boolean option (e.g. `output_flag`, `mip_detect_symmetry`).
    pub fn set_bool_option(&mut self, name: &str, value: bool) -> Result<(), HighsError> {
        let n = cstring("Highs_setBoolOptionValue", name)?;
        // SAFETY: valid instance and NUL-terminated name.
        let s = unsafe { sys::Highs_setBoolOptionValue(self.raw(), n.as_ptr(), value.into()) };
        self.check("Highs_setBoolOptionValue", s)
            .map_err(|e| HighsError::new(e.call, format!("option `{name}` = {value} rejected")))?;
        Ok(())
    }

    /// Sets an integer option (e.g. `threads`, `random_seed`, `mip_max_nodes`).
    pub fn set_int_option(&mut self, name: &str, value: i32) -> Result<(), HighsError> {
        let n = cstring("Highs_setIntOptionValue", name)?;
        // SAFETY: valid instance and NUL-terminated name.
        let s = unsafe { sys::Highs_setIntOptionValue(self.raw(), n.as_ptr(), value) };
        self.check("Highs_setIntOptionValue", s)
            .map_err(|e| HighsError::new(e.call, format!("option `{name}` = {value} rejected")))?;
        if name == "threads" {
            self.threads = value;
        }
        Ok(())
    }

    /// Sets a floating-point option (e.g. `time_limit`, `mip_rel_gap`, `mip_abs_gap`).
    pub fn set_double_option(&mut self, name: &str, value: f64) -> Result<(), HighsError> {
        let n = cstring("Highs_setDoubleOptionValue", name)?;
        // SAFETY: valid instance and NUL-terminated name.
        let s = unsafe { sys::Highs_setDoubleOptionValue(self.raw(), n.as_ptr(), value) };
        self.check("Highs_setDoubleOptionValue", s)
            .map_err(|e| HighsError::new(e.call, format!("option `{name}` = {value} rejected")))?;
        Ok(())
    }

    /// Sets a string option (e.g. `presolve` = `on`/`off`/`choose`, `parallel`, `solver`).
    pub fn set_string_option(&mut self, name: &str, value: &str) -> Result<(), HighsError> {
        let n = cstring("Highs_setStringOptionValue", name)?;
        let v = cstring("Highs_setStringOptionValue", value)?;
        // SAFETY: valid instance and NUL-terminated strings.
        let s = unsafe { sys::Highs_setStringOptionValue(self.raw(), n.as_ptr(), v.as_ptr()) };
        self.check("Highs_setStringOptionValue", s).map_err(|e| {
            HighsError::new(e.call, format!("option `{name}` = `{value}` rejected"))
        })?;
        Ok(())
    }

    // ------------------------------------------------------------------ loading

    /// Loads `form` (replacing any model held): minimisation of `form.c`, `form.q`,
    /// `form.offset` exactly as stored (a maximised model arrives negated, see
    /// [`MilpForm::negated`]); integrality only if `keep_integrality`; real row and column names.
    pub fn pass_form(&mut self, form: &MilpForm, keep_integrality: bool) -> Result<(), HighsError> {
        self.pass_form_with_sense(form, keep_integrality, false)
    }

    /// As [`pass_form`](Self::pass_form); with `native_sense` a negated (maximised) form is
    /// loaded as a maximisation of the original objective, so a written file reads naturally.
    pub(crate) fn pass_form_with_sense(
        &mut self,
        form: &MilpForm,
        keep_integrality: bool,
        native_sense: bool,
    ) -> Result<(), HighsError> {
        const CALL: &str = "Highs_passModel";
        validate_form(CALL, form)?;
        let arrays = self.model_arrays(CALL, form, keep_integrality, native_sense)?;
        let (n, m) = (form.num_cols(), form.num_rows());
        let (num_col, num_row) = (hint(CALL, n)?, hint(CALL, m)?);
        let num_nz = hint(CALL, arrays.a_index.len())?;
        let q_nz = hint(CALL, arrays.q_index.len())?;
        let quadratic = !arrays.q_value.is_empty();
        let any_int = arrays.integrality.contains(&sys::VAR_TYPE_INTEGER);
        let if_quadratic = |v: &[sys::HighsInt]| if quadratic { v.as_ptr() } else { ptr::null() };
        // SAFETY: every array has the length HiGHS reads for these dimensions (checked in
        // `validate_form`: n costs/bounds/starts/integrality, m row bounds, num_nz index/values,
        // q_nz Hessian entries); null is passed only for absent (empty) data.
        let s = unsafe {
            sys::Highs_passModel(
                self.raw(),
                num_col,
                num_row,
                num_nz,
                q_nz,
                sys::MATRIX_FORMAT_COLUMN_WISE,
                sys::kHighsHessianFormatTriangular,
                arrays.sense,
                arrays.sign * form.offset,
                ptr_or_null(&arrays.cost),
                ptr_or_null(&arrays.col_lo),
                ptr_or_null(&arrays.col_hi),
                ptr_or_null(&arrays.row_lo),
                ptr_or_null(&arrays.row_hi),
                ptr_or_null(&arrays.a_start),
                ptr_or_null(&arrays.a_index),
                ptr_or_null(&form.a.values),
                if_quadratic(&arrays.q_start),
                if_quadratic(&arrays.q_index),
                if quadratic {
                    arrays.q_value.as_ptr()
                } else {
                    ptr::null()
                },
                if any_int {
                    arrays.integrality.as_ptr()
                } else {
                    ptr::null()
                },
            )
        };
        self.check(CALL, s)?;
        self.note_dims();
        self.pass_names(form)
    }

    /// Converts `form` into the arrays `Highs_passModel` reads: objective signed for the
    /// requested sense, bounds clamped to HiGHS's infinity, indices as `HighsInt`, the Hessian
    /// as its lower triangle, integrality kept only if `keep_integrality`.
    fn model_arrays(
        &self,
        call: &'static str,
        form: &MilpForm,
        keep_integrality: bool,
        native_sense: bool,
    ) -> Result<PassModelArrays, HighsError> {
        let flip = native_sense && form.negated;
        let sign = if flip { -1.0 } else { 1.0 };
        let sense = if flip {
            sys::OBJECTIVE_SENSE_MAXIMIZE
        } else {
            sys::OBJECTIVE_SENSE_MINIMIZE
        };
        let cost: Vec<f64> = form.c.iter().map(|c| sign * c).collect();
        let col_lo = self.bounds(call, &form.col_lo)?;
        let col_hi = self.bounds(call, &form.col_hi)?;
        let row_lo = self.bounds(call, &form.row_lo)?;
        let row_hi = self.bounds(call, &form.row_hi)?;
        let a_start = hints(call, &form.a.col_ptr)?;
        let a_index = hints(call, &form.a.row_idx)?;
        let hess = form.hessian_lower_csc();
        let q_start = hints(call, &hess.col_ptr)?;
        let q_index = hints(call, &hess.row_idx)?;
        let q_value: Vec<f64> = hess.values.iter().map(|v| sign * v).collect();
        let integrality = form
            .integrality
            .iter()
            .map(|&b| {
                if b && keep_integrality {
                    sys::VAR_TYPE_INTEGER
                } else {
                    sys::VAR_TYPE_CONTINUOUS
                }
            })
            .collect();
        Ok(PassModelArrays {
            sense,
            sign,
            cost,
            col_lo,
            col_hi,
            row_lo,
            row_hi,
            a_start,
            a_index,
            q_start,
            q_index,
            q_value,
            integrality,
        })
    }

    /// Passes the column and row names of `form` when it has one for every column (row).
    fn pass_names(&mut self, form: &MilpForm) -> Result<(), HighsError> {
        self.set_model_name(&form.name)?;
        if form.col_names.len() == form.num_cols() {
            for (j, name) in form.col_names.iter().enumerate() {
                self.set_col_name(j, name)?;
            }
        }
        if form.row_names.len() == form.num_rows() {
            for (i, name) in form.row_names.iter().enumerate() {
                self.set_row_name(i, name)?;
            }
        }
        Ok(())
    }

    /// Names the model (shown in written files).
    pub fn set_model_name(&mut self, name: &str) -> Result<(), HighsError> {
        let c = cstring("Highs_passModelName", name)?;
        // SAFETY: valid instance and NUL-terminated name.
        let s = unsafe { sys::Highs_passModelName(self.raw(), c.as_ptr()) };
        self.check("Highs_passModelName", s)?;
        Ok(())
    }

    /// Names column `col`.
    pub fn set_col_name(&mut self, col: usize, name: &str) -> Result<(), HighsError> {
        const CALL: &str = "Highs_passColName";
        if col >= self.num_cols() {
            return Err(HighsError::new(CALL, format!("column {col} out of range")));
        }
        let c = cstring(CALL, name)?;
        // SAFETY: valid instance, index in range, NUL-terminated name.
        let s = unsafe { sys::Highs_passColName(self.raw(), hint(CALL, col)?, c.as_ptr()) };
        self.check(CALL, s)
            .map_err(|e| HighsError::new(CALL, format!("{}: column name `{name}`", e.message)))?;
        Ok(())
    }

    /// Names row `row`.
    pub fn set_row_name(&mut self, row: usize, name: &str) -> Result<(), HighsError> {
        const CALL: &str = "Highs_passRowName";
        if row >= self.num_rows() {
            return Err(HighsError::new(CALL, format!("row {row} out of range")));
        }
        let c = cstring(CALL, name)?;
        // SAFETY: valid instance, index in range, NUL-terminated name.
        let s = unsafe { sys::Highs_passRowName(self.raw(), hint(CALL, row)?, c.as_ptr()) };
        self.check(CALL, s)
            .map_err(|e| HighsError::new(CALL, format!("{}: row name `{name}`", e.message)))?;
        Ok(())
    }

    /// Reads a model file (`.mps`, `.lp`, optionally `.gz`) into this instance.
    pub fn read_model(&mut self, path: &Path) -> Result<(), HighsError> {
        const CALL: &str = "Highs_readModel";
        let p = path_cstring(CALL, path)?;
        // SAFETY: valid instance and NUL-terminated path.
        let s = unsafe { sys::Highs_readModel(self.raw(), p.as_ptr()) };
        self.check(CALL, s).map_err(|_| {
            HighsError::new(CALL, format!("cannot read model file {}", path.display()))
        })?;
        self.note_dims();
        Ok(())
    }

    /// Writes the held model; HiGHS picks the format from the extension (`.mps` or `.lp`).
    pub fn write_model(&self, path: &Path) -> Result<(), HighsError> {
        const CALL: &str = "Highs_writeModel";
        let p = path_cstring(CALL, path)?;
        // SAFETY: valid instance and NUL-terminated path.
        let s = unsafe { sys::Highs_writeModel(self.raw(), p.as_ptr()) };
        self.check(CALL, s).map_err(|_| {
            HighsError::new(CALL, format!("cannot write model file {}", path.display()))
        })?;
        Ok(())
    }

    // ------------------------------------------------------------------ modifying

    /// Number of columns of the held model.
    pub fn num_cols(&self) -> usize {
        // SAFETY: valid instance.
        let n = unsafe { sys::Highs_getNumCol(self.raw()) };
        usize::try_from(n).unwrap_or(0)
    }

    /// Number of rows of the held model.
    pub fn num_rows(&self) -> usize {
        // SAFETY: valid instance.
        let n = unsafe { sys::Highs_getNumRow(self.raw()) };
        usize::try_from(n).unwrap_or(0)
    }

    /// Appends rows `lo ≤ Σ a_j x_j ≤ hi`, each given as `(lo, hi, &[(column, a_j)])`
    /// (±∞ allowed on the sides). The basis is kept, so the next [`run`](Self::run) warm-starts.
    /// Returns the index of the first new row.
    pub fn add_rows(&mut self, rows: &[NewRow<'_>]) -> Result<usize, HighsError> {
        const CALL: &str = "Highs_addRows";
        let first = self.num_rows();
        if rows.is_empty() {
            return Ok(first);
        }
        let lo = self.bounds(CALL, &rows.iter().map(|r| r.0).collect::<Vec<_>>())?;
        let hi = self.bounds(CALL, &rows.iter().map(|r| r.1).collect::<Vec<_>>())?;
        let vectors: Vec<&[(usize, f64)]> = rows.iter().map(|r| r.2).collect();
        let c = Compressed::from_vectors(CALL, &vectors, self.num_cols())?;
        // SAFETY: `lo`, `hi`, `starts` have one entry per new row; `index`/`values` hold
        // `num_new_nz` entries with column indices checked against the current column count.
        let s = unsafe {
            sys::Highs_addRows(
                self.raw(),
                hint(CALL, rows.len())?,
                lo.as_ptr(),
                hi.as_ptr(),
                hint(CALL, c.index.len())?,
                c.starts.as_ptr(),
                ptr_or_null(&c.index),
                ptr_or_null(&c.values),
            )
        };
        self.check(CALL, s)?;
        self.note_dims();
        Ok(first)
    }

    /// Appends columns, each `(cost, lo, hi, &[(row, a_ij)])`, continuous. Returns the index of
    /// the first new column. (Use [`set_integrality`](Self::set_integrality) to make one integer.)
    pub fn add_cols(&mut self, cols: &[NewCol<'_>]) -> Result<usize, HighsError> {
        const CALL: &str = "Highs_addCols";
        let first = self.num_cols();
        if cols.is_empty() {
            return Ok(first);
        }
        let cost: Vec<f64> = cols.iter().map(|c| c.0).collect();
        if let Some(c) = cost.iter().find(|c| !c.is_finite()) {
            return Err(HighsError::new(CALL, format!("cost {c}")));
        }
        let lo = self.bounds(CALL, &cols.iter().map(|c| c.1).collect::<Vec<_>>())?;
        let hi = self.bounds(CALL, &cols.iter().map(|c| c.2).collect::<Vec<_>>())?;
        let vectors: Vec<&[(usize, f64)]> = cols.iter().map(|c| c.3).collect();
        let c = Compressed::from_vectors(CALL, &vectors, self.num_rows())?;
        // SAFETY: `cost`, `lo`, `hi`, `starts` have one entry per new column; `index`/`values`
        // hold `num_new_nz` entries with row indices checked against the current row count.
        let s = unsafe {
            sys::Highs_addCols(
                self.raw(),
                hint(CALL, cols.len())?,
                cost.as_ptr(),
                lo.as_ptr(),
                hi.as_ptr(),
                hint(CALL, c.index.len())?,
                c.starts.as_ptr(),
                ptr_or_null(&c.index),
                ptr_or_null(&c.values),
            )
        };
        self.check(CALL, s)?;
        self.note_dims();
        Ok(first)
    }

    /// Deletes the rows in `rows` (any order, duplicates ignored); later rows shift down.
    pub fn delete_rows(&mut self, rows: &[usize]) -> Result<(), HighsError> {
        const CALL: &str = "Highs_deleteRowsBySet";
        let m = self.num_rows();
        let mut set: Vec<usize> = rows.to_vec();
        set.sort_unstable();
        set.dedup();
        if set.is_empty() {
            return Ok(());
        }
        if let Some(&r) = set.iter().find(|&&r| r >= m) {
            return Err(HighsError::new(
                CALL,
                format!("row {r} out of range ({m} rows)"),
            ));
        }
        let set = hints(CALL, &set)?;
        // SAFETY: `set` holds `len` increasing, in-range row indices.
        let s =
            unsafe { sys::Highs_deleteRowsBySet(self.raw(), hint(CALL, set.len())?, set.as_ptr()) };
        self.check(CALL, s)?;
        Ok(())
    }

    /// Sets the bounds of the columns in `cols` to `lo[k]`, `hi[k]` (±∞ allowed).
    pub fn change_col_bounds(
        &mut self,
        cols: &[usize],
        lo: &[f64],
        hi: &[f64],
    ) -> Result<(), HighsError> {
        const CALL: &str = "Highs_changeColsBoundsBySet";
        check_len(CALL, "lo", lo.len(), cols.len())?;
        check_len(CALL, "hi", hi.len(), cols.len())?;
        if cols.is_empty() {
            return Ok(());
        }
        let n = self.num_cols();
        // HiGHS wants an increasing set: sort, keeping each column's bounds with it.
        let mut order: Vec<usize> = (0..cols.len()).collect();
        order.sort_by_key(|&k| cols[k]);
        let mut set = Vec::with_capacity(cols.len());
        let mut l = Vec::with_capacity(cols.len());
        let mut h = Vec::with_capacity(cols.len());
        for &k in &order {
            let j = cols[k];
            if j >= n {
                return Err(HighsError::new(
                    CALL,
                    format!("column {j} out of range ({n} columns)"),
                ));
            }
            if set.last() == Some(&hint(CALL, j)?) {
                return Err(HighsError::new(CALL, format!("column {j} given twice")));
            }
            set.push(hint(CALL, j)?);
            l.push(self.bound(CALL, lo[k])?);
            h.push(self.bound(CALL, hi[k])?);
        }
        // SAFETY: three arrays of `len` entries; indices increasing and in range.
        let s = unsafe {
            sys::Highs_changeColsBoundsBySet(
                self.raw(),
                hint(CALL, set.len())?,
                set.as_ptr(),
                l.as_ptr(),
                h.as_ptr(),
            )
        };
        self.check(CALL, s)?;
        Ok(())
    }

    /// Sets the bounds of **all** columns (`lo`, `hi` one entry per column) — the natural call
    /// for a branch-and-bound node.
    pub fn set_all_col_bounds(&mut self, lo: &[f64], hi: &[f64]) -> Result<(), HighsError> {
        const CALL: &str = "Highs_changeColsBoundsByRange";
        let n = self.num_cols();
        check_len(CALL, "lo", lo.len(), n)?;
        check_len(CALL, "hi", hi.len(), n)?;
        if n == 0 {
            return Ok(());
        }
        let l = self.bounds(CALL, lo)?;
        let h = self.bounds(CALL, hi)?;
        // SAFETY: `l`, `h` hold one entry per column of the inclusive range 0..=n-1.
        let s = unsafe {
            sys::Highs_changeColsBoundsByRange(
                self.raw(),
                0,
                hint(CALL, n - 1)?,
                l.as_ptr(),
                h.as_ptr(),
            )
        };
        self.check(CALL, s)?;
        Ok(())
    }

    /// Changes the bounds of one row.
    pub fn change_row_bounds(&mut self, row: usize, lo: f64, hi: f64) -> Result<(), HighsError> {
        const CALL: &str = "Highs_changeRowBounds";
        if row >= self.num_rows() {
            return Err(HighsError::new(CALL, format!("row {row} out of range")));
        }
        let (l, h) = (self.bound(CALL, lo)?, self.bound(CALL, hi)?);
        // SAFETY: valid instance, index in range.
        let s = unsafe { sys::Highs_changeRowBounds(self.raw(), hint(CALL, row)?, l, h) };
        self.check(CALL, s)?;
        Ok(())
    }

    /// Changes the objective coefficient of one column.
    pub fn change_col_cost(&mut self, col: usize, cost: f64) -> Result<(), HighsError> {
        const CALL: &str = "Highs_changeColCost";
        if col >= self.num_cols() || !cost.is_finite() {
            return Err(HighsError::new(CALL, format!("column {col}, cost {cost}")));
        }
        // SAFETY: valid instance, index in range.
        let s = unsafe { sys::Highs_changeColCost(self.raw(), hint(CALL, col)?, cost) };
        self.check(CALL, s)?;
        Ok(())
    }

    /// Makes column `col` integer (`true`) or continuous (`false`).
    pub fn set_integrality(&mut self, col: usize, integer: bool) -> Result<(), HighsError> {
        const CALL: &str = "Highs_changeColIntegrality";
        if col >= self.num_cols() {
            return Err(HighsError::new(CALL, format!("column {col} out of range")));
        }
        let t = if integer {
            sys::VAR_TYPE_INTEGER
        } else {
            sys::VAR_TYPE_CONTINUOUS
        };
        // SAFETY: valid instance, index in range.
        let s = unsafe { sys::Highs_changeColIntegrality(self.raw(), hint(CALL, col)?, t) };
        self.check(CALL, s)?;
        Ok(())
    }

    /// True if column `col` is integer in the held model.
    pub fn is_integer(&self, col: usize) -> Result<bool, HighsError> {
        const CALL: &str = "Highs_getColIntegrality";
        if col >= self.num_cols() {
            return Err(HighsError::new(CALL, format!("column {col} out of range")));
        }
        let mut t: sys::HighsInt = 0;
        // SAFETY: valid instance, index in range, `t` is a valid out-pointer.
        let s = unsafe { sys::Highs_getColIntegrality(self.raw(), hint(CALL, col)?, &mut t) };
        // A model without integrality data answers with an error: continuous.
        if s == sys::STATUS_ERROR {
            return Ok(false);
        }
        Ok(t == sys::VAR_TYPE_INTEGER)
    }

    /// The index of the column called `name`, if any.
    pub fn col_index(&self, name: &str) -> Option<usize> {
        let c = cstring("Highs_getColByName", name).ok()?;
        let mut col: sys::HighsInt = -1;
        // SAFETY: valid instance, NUL-terminated name, valid out-pointer.
        let s = unsafe { sys::Highs_getColByName(self.raw(), c.as_ptr(), &mut col) };
        if s == sys::STATUS_ERROR {
            return None;
        }
        usize::try_from(col).ok().filter(|&j| j < self.num_cols())
    }

    /// The index of the row called `name`, if any.
    pub fn row_index(&self, name: &str) -> Option<usize> {
        let c = cstring("Highs_getRowByName", name).ok()?;
        let mut row: sys::HighsInt = -1;
        // SAFETY: valid instance, NUL-terminated name, valid out-pointer.
        let s = unsafe { sys::Highs_getRowByName(self.raw(), c.as_ptr(), &mut row) };
        if s == sys::STATUS_ERROR {
            return None;
        }
        usize::try_from(row).ok().filter(|&i| i < self.num_rows())
    }

    /// Offers a primal point (one value per column) as a starting solution / MIP incumbent.
    pub fn set_solution(&mut self, x: &[f64]) -> Result<(), HighsError> {
        const CALL: &str = "Highs_setSolution";
        check_len(CALL, "point", x.len(), self.num_cols())?;
        if x.is_empty() {
            return Ok(());
        }
        // SAFETY: `x` has one value per column; the other arrays are absent (null).
        let s = unsafe {
            sys::Highs_setSolution(
                self.raw(),
                x.as_ptr(),
                ptr::null(),
                ptr::null(),
                ptr::null(),
            )
        };
        self.check(CALL, s)?;
        Ok(())
    }

    /// Forgets the solver state (basis, solution) but keeps the model: the next run is cold.
    pub fn clear_solver(&mut self) -> Result<(), HighsError> {
        // SAFETY: valid instance.
        let s = unsafe { sys::Highs_clearSolver(self.raw()) };
        self.check("Highs_clearSolver", s)?;
        Ok(())
    }

    // ------------------------------------------------------------------ solving

    /// Sets HiGHS's `objective_bound` (dual simplex stops once its exact dual objective passes
    /// it, model status [`ModelStatus::ObjectiveBound`]; `+∞`: never), only when it changes.
    pub fn set_objective_bound(&mut self, bound: f64) -> Result<(), HighsError> {
        if bound != self.objective_bound {
            self.set_double_option("objective_bound", bound)?;
            self.objective_bound = bound;
        }
        Ok(())
    }

    /// Every later run is interrupted once the wall clock passes `deadline` (`None`: no
    /// deadline); an interrupted run ends with [`ModelStatus::Interrupt`]. See the module docs.
    pub fn set_deadline(&mut self, deadline: Option<Instant>) -> Result<(), HighsError> {
        self.stop.deadline.set(deadline);
        if deadline.is_none() {
            return Ok(());
        }
        self.install_callback()
    }

    /// Every later run is interrupted once `flag` is raised (`None`: no flag); an interrupted
    /// run ends with [`ModelStatus::Interrupt`].
    pub fn set_interrupt(&mut self, flag: Option<Interrupt>) -> Result<(), HighsError> {
        let some = flag.is_some();
        *self.stop.interrupt.borrow_mut() = flag;
        if !some {
            return Ok(());
        }
        self.install_callback()
    }

    /// Installs the interrupt callback once.
    fn install_callback(&mut self) -> Result<(), HighsError> {
        if self.callback_set {
            return Ok(());
        }
        let data: *const StopData = &*self.stop;
        // SAFETY: valid instance; `data` points into a box owned by `self` that lives as long
        // as the instance (dropped after `Highs_destroy` in `Drop`, never reallocated), and the
        // callback only reads it through a shared reference on the calling thread (runs are
        // synchronous and the instance is not `Sync`).
        let s = unsafe {
            sys::Highs_setCallback(self.raw(), Some(deadline_callback), data as *mut c_void)
        };
        self.check("Highs_setCallback", s)?;
        for ty in [
            sys::kHighsCallbackSimplexInterrupt,
            sys::kHighsCallbackIpmInterrupt,
            sys::kHighsCallbackMipInterrupt,
            sys::kHighsCallbackQpInterrupt,
        ] {
            // SAFETY: valid instance and a callback type HiGHS defines.
            let s = unsafe { sys::Highs_startCallback(self.raw(), ty) };
            self.check("Highs_startCallback", s)?;
        }
        self.callback_set = true;
        Ok(())
    }

    /// Solves the held model and returns HiGHS's model status. An `Err` means HiGHS failed
    /// without a meaningful status (load, model, presolve, solve or postsolve error, or a
    /// refused model such as an MIQP); limits, infeasibility and unboundedness are statuses.
    pub fn run(&mut self) -> Result<ModelStatus, HighsError> {
        let wanted = self.threads;
        SCHEDULER_THREADS.with(|cell| {
            let prev = cell.get();
            if wanted != 0 && prev.is_some() && prev != Some(wanted) {
                // SAFETY: no HiGHS run is in progress on this thread (runs are synchronous and
                // this is not called from a callback); blocking = 1 joins the old workers.
                unsafe { sys::Highs_resetThreadScheduler(1) };
            }
            cell.set(if wanted == 0 {
                prev.or(Some(0))
            } else {
                Some(wanted)
            });
        });
        // SAFETY: valid instance.
        let s = unsafe { sys::Highs_run(self.raw()) };
        let status = self.model_status();
        match self.check("Highs_run", s) {
            Ok(_) => Ok(status),
            Err(_) if !status.is_error() => Ok(status),
            Err(e) => Err(HighsError::new(
                e.call,
                format!("failed with model status `{}`", status.name()),
            )),
        }
    }

    /// The model status of the last run.
    pub fn model_status(&self) -> ModelStatus {
        // SAFETY: valid instance.
        ModelStatus::from_raw(unsafe { sys::Highs_getModelStatus(self.raw()) })
    }

    /// The objective value of the last run's solution (of the loaded objective, offset included).
    pub fn objective_value(&self) -> f64 {
        // SAFETY: valid instance.
        unsafe { sys::Highs_getObjectiveValue(self.raw()) }
    }

    /// Seconds HiGHS spent in its run clock.
    pub fn run_time(&self) -> f64 {
        // SAFETY: valid instance.
        unsafe { sys::Highs_getRunTime(self.raw()) }
    }

    /// An integer info item (`simplex_iteration_count`, `primal_solution_status`, …);
    /// `None` when HiGHS marks it unavailable.
    pub fn int_info(&self, name: &str) -> Result<Option<i32>, HighsError> {
        const CALL: &str = "Highs_getIntInfoValue";
        let c = cstring(CALL, name)?;
        let mut v: sys::HighsInt = 0;
        // SAFETY: valid instance, NUL-terminated name, valid out-pointer.
        let s = unsafe { sys::Highs_getIntInfoValue(self.raw(), c.as_ptr(), &mut v) };
        match self.check(CALL, s) {
            Ok(CallStatus::Ok) => Ok(Some(v)),
            Ok(CallStatus::Warning) => Ok(None),
            Err(_) => Err(HighsError::new(CALL, format!("no int info `{name}`"))),
        }
    }

    /// A 64-bit integer info item (`mip_node_count`).
    pub fn int64_info(&self, name: &str) -> Result<Option<i64>, HighsError> {
        const CALL: &str = "Highs_getInt64InfoValue";
        let c = cstring(CALL, name)?;
        let mut v: i64 = 0;
        // SAFETY: valid instance, NUL-terminated name, valid out-pointer.
        let s = unsafe { sys::Highs_getInt64InfoValue(self.raw(), c.as_ptr(), &mut v) };
        match self.check(CALL, s) {
            Ok(CallStatus::Ok) => Ok(Some(v)),
            Ok(CallStatus::Warning) => Ok(None),
            Err(_) => Err(HighsError::new(CALL, format!("no int64 info `{name}`"))),
        }
    }

    /// A floating-point info item (`mip_dual_bound`, `mip_gap`, `objective_function_value`).
    pub fn double_info(&self, name: &str) -> Result<Option<f64>, HighsError> {
        const CALL: &str = "Highs_getDoubleInfoValue";
        let c = cstring(CALL, name)?;
        let mut v: f64 = 0.0;
        // SAFETY: valid instance, NUL-terminated name, valid out-pointer.
        let s = unsafe { sys::Highs_getDoubleInfoValue(self.raw(), c.as_ptr(), &mut v) };
        match self.check(CALL, s) {
            Ok(CallStatus::Ok) => Ok(Some(v)),
            Ok(CallStatus::Warning) => Ok(None),
            Err(_) => Err(HighsError::new(CALL, format!("no double info `{name}`"))),
        }
    }

    /// True when the last run left a primal point that HiGHS considers feasible.
    pub fn has_feasible_point(&self) -> bool {
        matches!(
            self.int_info("primal_solution_status"),
            Ok(Some(sys::SOLUTION_STATUS_FEASIBLE))
        )
    }

    /// The best dual bound of the last MIP run (of the loaded objective).
    pub fn mip_dual_bound(&self) -> Option<f64> {
        self.double_info("mip_dual_bound").ok().flatten()
    }

    /// Branch-and-bound nodes of the last MIP run (0 for continuous runs).
    pub fn mip_node_count(&self) -> u64 {
        let n = self
            .int64_info("mip_node_count")
            .ok()
            .flatten()
            .unwrap_or(0);
        u64::try_from(n).unwrap_or(0)
    }

    /// Simplex iterations of the last run.
    pub fn simplex_iteration_count(&self) -> u64 {
        self.count("simplex_iteration_count")
    }

    /// All solver iterations of the last run: simplex + interior point + QP.
    pub fn iteration_count(&self) -> u64 {
        self.count("simplex_iteration_count")
            + self.count("ipm_iteration_count")
            + self.count("qp_iteration_count")
    }

    fn count(&self, name: &str) -> u64 {
        let v = self.int_info(name).ok().flatten().unwrap_or(0);
        u64::try_from(v).unwrap_or(0)
    }

    /// Column duals (reduced costs `c − Aᵀy`, HiGHS's sign convention for the model's sense) of
    /// the last run. Fails when HiGHS holds no dual point.
    pub fn reduced_costs(&self) -> Result<Vec<f64>, HighsError> {
        let n = self.num_cols();
        let mut d = vec![0.0; self.max_cols.max(n)];
        self.solution_into(None, Some(&mut d), None, "no dual solution available")?;
        d.truncate(n);
        Ok(d)
    }

    /// Column values and row activities of the last run: `(x, Ax)`. Fails when HiGHS holds no
    /// primal point.
    pub fn primal_solution(&self) -> Result<(Vec<f64>, Vec<f64>), HighsError> {
        let (n, m) = (self.num_cols(), self.num_rows());
        let mut x = vec![0.0; self.max_cols.max(n)];
        let mut r = vec![0.0; self.max_rows.max(m)];
        self.solution_into(
            Some(&mut x),
            None,
            Some(&mut r),
            "no primal solution available",
        )?;
        x.truncate(n);
        r.truncate(m);
        Ok((x, r))
    }

    /// `Highs_getSolution` into the requested buffers (column values, column duals, row
    /// activities; `None`: not requested). Column buffers must hold `max_cols` entries and the
    /// row buffer `max_rows`: HiGHS copies its stored solution vectors whole, and those never
    /// exceed the largest model this instance held. `missing` is the error text.
    fn solution_into(
        &self,
        col_value: Option<&mut [f64]>,
        col_dual: Option<&mut [f64]>,
        row_value: Option<&mut [f64]>,
        missing: &str,
    ) -> Result<(), HighsError> {
        const CALL: &str = "Highs_getSolution";
        let cols = self.max_cols.max(self.num_cols());
        let rows = self.max_rows.max(self.num_rows());
        let fits = |b: &Option<&mut [f64]>, len: usize| b.as_ref().is_none_or(|b| b.len() >= len);
        if !(fits(&col_value, cols) && fits(&col_dual, cols) && fits(&row_value, rows)) {
            return Err(HighsError::new(CALL, "solution buffer too short"));
        }
        let ptr_of = |b: Option<&mut [f64]>| b.map_or(ptr::null_mut(), |b| b.as_mut_ptr());
        // SAFETY: valid instance; every requested buffer is at least as long as the HiGHS
        // solution vector it receives (checked above); the others are null (not requested).
        let s = unsafe {
            sys::Highs_getSolution(
                self.raw(),
                ptr_of(col_value),
                ptr_of(col_dual),
                ptr_of(row_value),
                ptr::null_mut(),
            )
        };
        self.check(CALL, s)
            .map(|_| ())
            .map_err(|_| HighsError::new(CALL, missing))
    }
}
