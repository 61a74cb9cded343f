//! Memory and threads for large jobs, asked for so that a process short of either says so in
//! one line or runs slower, rather than aborting or panicking.
//!
//! A job checks first that its largest buffers can be had ([`ensure`]): the memory is asked
//! for fallibly (`try_reserve_exact`), and given back at once; a refusal is
//! [`Error::OutOfMemory`] naming the job and the megabytes. The worker threads are started by
//! [`start_threads`], which falls back to the calling thread alone where no thread can be
//! started.

use crate::{Error, Result};
use std::sync::atomic::{AtomicBool, Ordering};

/// What any job needs beside its buffers: the encoders' state (a deflate stream takes
/// ~256 KB a thread), the threads' first allocations, the messages.
pub const HEADROOM: u64 = 8 << 20;

/// Checks that `bytes` of memory, and [`HEADROOM`], can be had now, for the job `what` names.
pub fn ensure(bytes: u64, what: impl FnOnce() -> String) -> Result<()> {
    let bytes = bytes.saturating_add(HEADROOM);
    let mut probe: Vec<u8> = Vec::new();
    let had = usize::try_from(bytes).is_ok_and(|n| probe.try_reserve_exact(n).is_ok());
    drop(probe);
    if had {
        return Ok(());
    }
    Err(Error::OutOfMemory {
        what: what(),
        mb: bytes.div_ceil(1_000_000),
    })
}

/// `n` zeros (`T::default()`), or `None` where the system will not give them with
/// [`HEADROOM`] beside: for a cache the caller can do without (the mesh renderer's ray bins,
/// which fall back to the hierarchy), or an output a caller reports as too large (the Python
/// package's `g`).
pub fn try_zeros<T: Clone + Default>(n: usize) -> Option<Vec<T>> {
    let bytes = (n as u64).saturating_mul(std::mem::size_of::<T>() as u64);
    ensure(bytes, String::new).ok()?;
    let mut v = Vec::new();
    v.try_reserve_exact(n).ok()?;
    v.resize(n, T::default());
    Some(v)
}

/// The bytes an output's largest buffers take per cell, pixel or panel pixel, at most: the
/// peak resident memory of each command less an idle process's, measured at 2048² (`time -v`,
/// see the README's Limits), with half again for what a measurement may miss.
pub mod per_cell {
    /// `export` to EXR: the grid, the encoder's copy and its compressed blocks.
    pub const GRID_EXR: u64 = 14;
    /// `export` to CSV: the grid (the text is streamed).
    pub const GRID_CSV: u64 = 7;
    /// `export` of a user technique to PNG: the values and the colours (a built-in's rows are
    /// streamed, a few rows at a time).
    pub const GRID_PNG: u64 = 10;
    /// `metrics`, per cell and per thread: each technique's grid of G, one a thread at once.
    pub const METRICS: u64 = 6;
    /// A mesh, per triangle placed: its vertex arrays, smooth normals, tangents and BVH, and
    /// what reading the file takes meanwhile (measured: 393 MB for 980 000 triangles of OBJ).
    pub const MESH_TRIANGLE: u64 = 450;
    /// An OBJ file, per byte, while it is parsed (its text, the parser's arrays, the mesh):
    /// a 27.6 MB file of 980 000 triangles peaked at 393 MB.
    pub const OBJ_BYTE: u64 = 16;
    /// `figure`, per panel pixel: each panel's grid, the canvas and its encoding.
    pub const FIGURE: u64 = 12;
    /// `figure` to SVG or PDF, per panel pixel: the same, with each image embedded as PNG.
    pub const FIGURE_VECTOR: u64 = 18;
    /// `sphere` or `render` to EXR, per pixel: nine float channels and the encoder's copy.
    pub const SPHERE_EXR: u64 = 60;
    /// `sphere` or `render` to PNG, per pixel of each sphere or close-up.
    pub const SPHERE_PNG: u64 = 20;
}

/// Whether [`start_threads`] fell back to the calling thread: then no other thread may wait on
/// the pool (it has no worker of its own), so the core starts none.
static ONE_THREAD: AtomicBool = AtomicBool::new(false);

/// How many threads the parallel loops run on.
pub fn threads() -> usize {
    rayon::current_num_threads()
}

/// Whether the core runs on the calling thread alone (see [`start_threads`]).
pub fn one_thread() -> bool {
    ONE_THREAD.load(Ordering::Relaxed)
}

/// Starts the worker threads of the parallel loops, one a core, and returns how many there
/// are. Where they cannot all be started (little memory: each needs its stack), the loops run
/// on the calling thread alone, which must then be the thread that runs them. Call it once,
/// first thing, from the thread that will do the work; a later call changes nothing.
pub fn start_threads() -> usize {
    one_arena();
    let n = std::thread::available_parallelism().map_or(1, std::num::NonZero::get);
    // Room for every stack, and for each thread's first allocations beside it: a thread that
    // starts but cannot allocate its first bytes aborts the process.
    let room = n as u64 * (THREAD_STACK + THREAD_MARGIN);
    if n > 1
        && ensure(room, String::new).is_ok()
        && can_start(n)
        && rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .is_ok()
    {
        return n;
    }
    let alone = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .use_current_thread()
        .build_global()
        .is_ok();
    if alone {
        ONE_THREAD.store(true, Ordering::Relaxed);
    }
    rayon::current_num_threads()
}

/// One allocator arena for every thread. glibc's malloc otherwise gives each thread that
/// allocates an arena of its own, reserving 64 MiB of address space for it at that moment
/// (`HEAP_MAX_SIZE`, glibc's `malloc/arena.c`): a reservation [`ensure`] cannot foresee,
/// made whenever a worker first allocates, so under `ulimit -v` a job that had been promised
/// its memory could still abort, at one limit and not the next, as the threads' timing fell.
/// With one arena the address space a job needs is what it asks for.
#[cfg(all(target_os = "linux", target_env = "gnu"))]
fn one_arena() {
    // SAFETY: mallopt only sets a parameter of the allocator; M_ARENA_MAX takes any positive
    // count, and it is set before the worker threads exist.
    unsafe {
        libc::mallopt(libc::M_ARENA_MAX, 1);
    }
}

#[cfg(not(all(target_os = "linux", target_env = "gnu")))]
fn one_arena() {}

/// The stack a worker thread gets: Rust's default, which the pool keeps.
const THREAD_STACK: u64 = 2 << 20;

/// What a thread needs beside its stack to start and run: its first allocations (in the one
/// arena every thread shares, see [`one_arena`]).
const THREAD_MARGIN: u64 = 4 << 20;

/// Whether `n` threads with the stacks the pool would give them can run at once: each is
/// started and held until all are, then all end. The pool can be built only once, so it is
/// not built on a guess.
fn can_start(n: usize) -> bool {
    let mut held = Vec::with_capacity(n);
    let mut all = true;
    for _ in 0..n {
        let (release, wait) = std::sync::mpsc::channel::<()>();
        match std::thread::Builder::new().spawn(move || {
            let _ = wait.recv();
        }) {
            Ok(handle) => held.push((release, handle)),
            Err(_) => {
                all = false;
                break;
            }
        }
    }
    for (release, handle) in held {
        drop(release);
        let _ = handle.join();
    }
    all
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn memory_that_cannot_be_had_is_one_line_naming_the_job() {
        ensure(1 << 20, || "a small job".into()).unwrap();
        let err = ensure(u64::MAX / 2, || "a 2³² × 2³² EXR".into()).unwrap_err();
        assert!(!err.is_usage());
        let msg = err.to_string();
        assert!(
            msg.starts_with("not enough memory: a 2³² × 2³² EXR needs 9223372036864 MB"),
            "{msg}"
        );
    }

    #[test]
    fn threads_that_can_run_are_found_so() {
        assert!(can_start(2));
    }
}
