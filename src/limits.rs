//! What the process may take from the machine, and what happens at the edge of it: an
//! allocation that fails ends the process with one line naming the size (never an abort
//! or a panic, whose backtrace could itself wait forever for memory), a buffer reserved
//! with [`try_reserve`] fails as an error its caller names, and the worker threads are
//! capped ([`MAX_THREADS`]).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// The most worker threads antlab starts, whatever `RAYON_NUM_THREADS` asks: each costs a
/// stack, and beyond the cores they only take turns.
pub const MAX_THREADS: usize = 256;

thread_local! {
    /// Set while a [`try_reserve`] runs on this thread: a failure is then the caller's.
    static FALLIBLE: Cell<bool> = const { Cell::new(false) };
}

/// The system allocator, ending the process with one line on stderr (exit code 2) when
/// memory runs out — under `ulimit -v`, or a map too large for the machine — except inside
/// [`try_reserve`], whose caller gets the failure as an error. The binary installs it.
pub struct Guarded;

// SAFETY: every call is passed to `System` unchanged; only a null result is looked at.
unsafe impl GlobalAlloc for Guarded {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's contract is System's.
        checked(unsafe { System.alloc(layout) }, layout.size())
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: as `alloc`.
        checked(unsafe { System.alloc_zeroed(layout) }, layout.size())
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: as `alloc`.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: as `alloc`.
        checked(unsafe { System.realloc(ptr, layout, new_size) }, new_size)
    }
}

fn checked(ptr: *mut u8, size: usize) -> *mut u8 {
    if ptr.is_null() && !FALLIBLE.try_with(Cell::get).unwrap_or(false) {
        out_of_memory(size);
    }
    ptr
}

/// Ends the process: one line on stderr, exit code 2. Nothing here allocates: the line is
/// formatted on the stack and written with one system call.
fn out_of_memory(size: usize) -> ! {
    use std::io::Write;
    let mut buf = [0u8; 200];
    let len = {
        let mut cursor = std::io::Cursor::new(&mut buf[..]);
        let _ = writeln!(
            cursor,
            "antlab: out of memory: {size} bytes more could not be had \
             (a memory limit such as ulimit -v, or too large an input for this machine)"
        );
        cursor.position() as usize
    };
    #[cfg(unix)]
    // SAFETY: writes `len` initialised bytes of `buf` to stderr, then ends the process
    // without running anything that could allocate.
    unsafe {
        let _ = libc::write(2, buf.as_ptr().cast(), len);
        libc::_exit(2)
    }
    #[cfg(not(unix))]
    {
        let _ = len;
        std::process::abort()
    }
}

/// Reserves room for `additional` more elements of `v`, returning an error (not ending the
/// process) when the memory cannot be had.
pub fn try_reserve<T>(
    v: &mut Vec<T>,
    additional: usize,
) -> Result<(), std::collections::TryReserveError> {
    let before = FALLIBLE.replace(true);
    let result = v.try_reserve_exact(additional);
    FALLIBLE.set(before);
    result
}

/// `RAYON_NUM_THREADS` capped at [`MAX_THREADS`]: the number to use when it asks for more
/// (`None` when it does not), so the caller can say so.
pub fn capped_threads(requested: Option<&str>) -> Option<usize> {
    let n: u128 = requested?.trim().parse().ok()?;
    (n > MAX_THREADS as u128).then_some(MAX_THREADS)
}

/// Sets up the process for a command — call it first, before any thread is started: caps the worker threads (returning a line saying so
/// when it did), starts the worker pool (an error when it cannot be started), and lets a
/// file-size limit (`ulimit -f`) fail a write with an error instead of killing the process.
pub fn start() -> Result<Option<String>, String> {
    let requested = std::env::var("RAYON_NUM_THREADS").ok();
    let mut note = None;
    if let Some(n) = capped_threads(requested.as_deref()) {
        note = Some(format!(
            "RAYON_NUM_THREADS={}: using {n} threads, the most antlab starts",
            requested.unwrap_or_default().trim()
        ));
        // Every pool reads the variable (the workbench's verdict builds its own).
        // SAFETY: called first in `main`, before any other thread exists to read the
        // environment at the same time.
        unsafe { std::env::set_var("RAYON_NUM_THREADS", n.to_string()) };
    }
    rayon::ThreadPoolBuilder::new()
        .build_global()
        .map_err(|e| {
            format!("cannot start the worker threads ({e}); a memory or process limit (ulimit)?")
        })?;
    #[cfg(unix)]
    // SAFETY: setting a signal's disposition to "ignore" has no handler to be unsafe in.
    unsafe {
        libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
    }
    Ok(note)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thread_counts_above_the_cap_are_capped_and_others_left_alone() {
        assert_eq!(capped_threads(Some("99999999999")), Some(MAX_THREADS));
        assert_eq!(capped_threads(Some("257")), Some(MAX_THREADS));
        assert_eq!(capped_threads(Some("256")), None);
        assert_eq!(capped_threads(Some("2")), None);
        assert_eq!(capped_threads(Some("x")), None);
        assert_eq!(capped_threads(None), None);
    }

    #[test]
    fn a_reservation_too_large_fails_as_an_error() {
        let mut v: Vec<u64> = Vec::new();
        assert!(try_reserve(&mut v, usize::MAX / 4).is_err());
        assert!(try_reserve(&mut v, 10).is_ok());
        assert!(v.capacity() >= 10);
    }
}
