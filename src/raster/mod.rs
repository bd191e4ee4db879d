//! Rasterization: window-space primitives to fragments, following llvmpipe's conventions
//! (DESIGN.md, "Rules that decide pixels"): vertex positions snap to 1/256 pixel, pixel
//! centres at +½, a centre exactly on a left or bottom edge is drawn. Attributes are plane
//! equations evaluated at pixel centres; colour is perspective-correct, depth linear.

pub mod line;
pub mod pixel_rect;
pub mod point;
pub mod triangle;

/// A vertex after clipping, perspective divide and viewport transform.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RasterVertex {
    /// Window x, y (pixels, origin bottom-left, pixel centres at +0.5), window z in [0,1],
    /// and 1/w_clip.
    pub pos: [f32; 4],
    /// RGBA colour in [0,1] (already clamped; for flat shading all vertices already carry
    /// the provoking colour).
    pub color: [f32; 4],
}

/// Half-open pixel rectangle fragments must lie in (framebuffer ∩ scissor);
/// x0 <= x < x1, y0 <= y < y1.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClipRect {
    pub x0: i32,
    pub y0: i32,
    pub x1: i32,
    pub y1: i32,
}

impl ClipRect {
    pub fn is_empty(&self) -> bool {
        self.x0 >= self.x1 || self.y0 >= self.y1
    }
}

/// Sub-pixel precision of vertex positions (GL_SUBPIXEL_BITS).
pub const SUBPIXEL_BITS: u32 = 8;
pub const FIXED_ONE: f32 = (1 << SUBPIXEL_BITS) as f32;

/// A window coordinate in fixed point, relative to pixel centres (llvmpipe subtracts the
/// half-pixel offset before snapping, so pixel (i, j) samples at fixed (i·256, j·256)).
/// Rounds half to even like `lrintf`. Out-of-range values saturate; clipping keeps real
/// coordinates far inside the range.
#[inline]
pub fn snap(coord: f32) -> i64 {
    crate::numeric::round_half_even(((coord - 0.5) * FIXED_ONE) as f64) as i64
}

/// [`snap`] of a coordinate well inside the range (|coord| < 2^42: the window
/// coordinates of a vertex inside the view volume), without a branch or a conversion
/// instruction, so it vectorizes.
#[inline(always)]
pub fn snap_near(coord: f32) -> i64 {
    crate::numeric::round_half_even_i64(((coord - 0.5) * FIXED_ONE) as f64)
}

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
