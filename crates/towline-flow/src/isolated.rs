//! Parallel builds on threads of their own.
//!
//! A field build is parallel inside (rayon) and its results are shared: the panel body is built
//! once per process under a lock, and the application's flow cache lets parallel callers wait for
//! one build of each state. A rayon worker that waits for work it spawned steals other jobs of
//! its pool meanwhile, so a worker holding such a lock could pick up a job that wants the same
//! lock, or the same cache entry, and wait for itself for ever. A build therefore runs on an
//! ordinary thread of its own, which blocks plainly while it waits, with a rayon pool of its own
//! whose workers only ever see the build's jobs.

/// Runs `f` on a new thread inside a new rayon pool of as many threads as the caller's pool has
/// (so `-j`, an installed pool or `RAYON_NUM_THREADS` still decide), and returns its result. A
/// panic in `f` is resumed in the caller.
pub fn run_isolated<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    let threads = rayon::current_num_threads();
    let outcome = std::thread::scope(|scope| {
        scope
            .spawn(move || {
                match rayon::ThreadPoolBuilder::new().num_threads(threads).thread_name(|k| format!("towline-build-{k}")).build() {
                    Ok(pool) => pool.install(f),
                    // No threads to be had for a pool: run here, its rayon calls going to the global
                    // pool (this thread is not one of its workers, so it waits without stealing).
                    Err(_) => f(),
                }
            })
            .join()
    });
    match outcome {
        Ok(value) => value,
        Err(panic) => std::panic::resume_unwind(panic),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;

    /// The pattern that deadlocked: jobs of one pool each take a lock and, holding it, run a
    /// parallel build; without isolation a worker waiting inside its build steals a sibling job
    /// and locks again. `build` is the way the build is run; the result comes back within
    /// `seconds` or not at all (a deadlocked test would otherwise hang the suite).
    fn locked_builds_finish(build: fn(&(dyn Fn() -> u64 + Sync)) -> u64, seconds: u64) -> Option<u64> {
        static LOCK: Mutex<u64> = Mutex::new(0);
        let (tx, rx) = std::sync::mpsc::channel();
        let pool = std::sync::Arc::new(rayon::ThreadPoolBuilder::new().num_threads(2).build().expect("pool"));
        // Callers from outside the pool, as test threads or a study's callers are: each job they
        // inject takes the lock and runs a parallel build.
        for k in 0..8u32 {
            let (tx, pool) = (tx.clone(), std::sync::Arc::clone(&pool));
            std::thread::spawn(move || {
                // Staggered, so that a job arrives while a build is under way with both workers
                // busy in it.
                std::thread::sleep(std::time::Duration::from_millis(5 * u64::from(k)));
                let value = pool.install(|| {
                    let mut held = LOCK.lock().unwrap_or_else(|e| e.into_inner());
                    // A short part and a long sequential one (as the panel body beside the
                    // boundary layer's march): the worker done first waits for the other.
                    let spin = move |n: u64| (0..n).fold(u64::from(k), |a, j| a.wrapping_mul(31).wrapping_add(j)) % 7;
                    let work = move || -> u64 {
                        let (a, b) = rayon::join(|| spin(2_000_000), || spin(20_000_000));
                        a + b
                    };
                    *held += build(&work);
                    *held
                });
                let _ = tx.send(value);
            });
        }
        drop(tx);
        let mut last = None;
        for _ in 0..8 {
            last = Some(rx.recv_timeout(std::time::Duration::from_secs(seconds)).ok()?);
        }
        last
    }

    #[test]
    fn parallel_builds_under_a_shared_lock_called_from_parallel_jobs_finish() {
        // Run the same builds directly (`|w| w()`) and they deadlock within seconds on two
        // workers (checked by hand when this was written; not a test, as it leaves threads hung).
        let isolated = locked_builds_finish(|w| run_isolated(w), 120);
        assert!(isolated.is_some(), "isolated builds under a lock did not finish in 120 s");
    }

    #[test]
    fn the_build_gets_as_many_threads_as_the_callers_pool() {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(3).build().expect("pool");
        assert_eq!(pool.install(|| run_isolated(rayon::current_num_threads)), 3);
    }

    #[test]
    fn a_panic_in_the_build_reaches_the_caller() {
        let r = std::panic::catch_unwind(|| run_isolated(|| panic!("boom")));
        assert!(r.is_err());
    }
}
