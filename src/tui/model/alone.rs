//! A background job's runs apart from the live colony: in a rayon pool of their own, so that
//! the live colony's parallel iteration (the global pool) never waits for a worker busy with
//! a job's run, and a frame never waits with it. The verdict and the landscape share it.

use crate::experiment::{Control, Tick};
use std::sync::atomic::AtomicBool;

/// `go` with a [`Control`] stopped by `stop` that reports each finished run to `progress`
/// (done, total), run in a pool of its own (on this thread when no pool can be built).
pub fn run_alone<T: Send>(
    stop: &AtomicBool,
    progress: &(dyn Fn(u64, u64) + Sync),
    go: impl FnOnce(Control<'_>) -> T + Send,
) -> T {
    let on_run = |t: Tick| progress(t.done as u64, t.total as u64);
    let control = Control {
        stop,
        on_run: &on_run,
    };
    let go = || go(control);
    match rayon::ThreadPoolBuilder::new().build() {
        Ok(pool) => pool.install(go),
        Err(_) => go(),
    }
}
