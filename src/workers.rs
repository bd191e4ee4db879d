//! The worker threads: a kept pool that the stages share out work on (T&L, window
//! coordinates, bands of the rasterizer, clears), and the thread count softgl starts
//! with. Every user cuts its work so that the result is the same for any count.

/// The worker threads that help the calling thread: one fewer than
/// [`default_threads`], started at the first draw that uses them and kept, so a draw
/// does not start threads (about 50 µs each here, before the thread runs). None with
/// one thread, or when they cannot be started (then each draw starts its own), and in
/// a child process forked after they started (they do not exist there: waiting for
/// them would hang).
fn workers() -> Option<&'static rayon_core::ThreadPool> {
    type Workers = Option<(rayon_core::ThreadPool, u32)>;
    static WORKERS: std::sync::OnceLock<Workers> = std::sync::OnceLock::new();
    let workers = WORKERS.get_or_init(|| {
        // (A count of 0 would ask rayon for one per CPU.)
        let helpers = default_threads().checked_sub(1).filter(|&n| n > 0)?;
        let pool = rayon_core::ThreadPoolBuilder::new()
            .num_threads(helpers)
            .thread_name(|i| format!("softgl-{i}"))
            // Background work does not panic; were it to, the thread goes on.
            .panic_handler(|_| {})
            .build();
        pool.ok().map(|pool| (pool, std::process::id()))
    });
    let (pool, pid) = workers.as_ref()?;
    (*pid == std::process::id()).then_some(pool)
}

/// Runs `work` on each of `parts` at once, the first on this thread and the others on
/// the worker threads, and returns when all are done.
pub fn run_parts<T: Send>(parts: Vec<T>, work: impl Fn(T) + Sync) {
    let mut parts = parts.into_iter();
    let Some(first) = parts.next() else {
        return;
    };
    let work = &work;
    match workers() {
        Some(pool) => pool.in_place_scope(|scope| {
            for part in parts {
                scope.spawn(move |_| work(part));
            }
            work(first);
        }),
        None => std::thread::scope(|scope| {
            for part in parts {
                scope.spawn(move || work(part));
            }
            work(first);
        }),
    }
}

/// Runs `work` on this thread and on `helpers` worker threads at once.
pub fn on_threads(helpers: usize, work: impl Fn() + Sync) {
    run_parts((0..=helpers).collect(), |_| work());
}

/// Runs `work` on a worker thread, not waiting for it (when no thread can take it, it
/// is dropped: callers do the work themselves later if it is not done).
pub fn in_background(work: impl FnOnce() + Send + 'static) {
    match workers() {
        Some(pool) => pool.spawn(work),
        None => {
            let _ = std::thread::Builder::new().spawn(work);
        }
    }
}

/// The rasterizer thread count: `SOFTGL_THREADS` if set (at least 1), else the
/// machine's available parallelism. Read once per process.
pub fn default_threads() -> usize {
    static THREADS: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *THREADS.get_or_init(|| {
        std::env::var("SOFTGL_THREADS")
            .ok()
            .and_then(|v| v.parse::<usize>().ok())
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
            .clamp(1, 64)
    })
}
