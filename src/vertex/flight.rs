//! Drawing the deferred queue (`primitive::deferred`), and drawing it ahead. A queue
//! that fills up, or that a draw with other state ends, is not drawn on the recording
//! thread at once: a worker thread starts its T&L while the program records the next
//! queue, and the recording thread joins that work at the next flush point, then
//! rasterizes the queue on all the threads ([`Flight::launch`], [`Flight::land`]).
//! Recording glVertex calls is serial; this way the other core works meanwhile.
//!
//! T&L runs segment by segment, each segment claimed by whichever thread comes first,
//! so the recording thread takes what the worker has not begun. The segments are
//! owned pieces of the queue (each behind its uncontended mutex), shared with the
//! worker through an `Arc`; nothing of the framebuffer leaves the recording thread,
//! and a queue is rasterized before anything after it touches the framebuffer (every
//! such access calls `Context::flush_deferred`, which lands the queue in flight
//! first), so the image is the one drawing in order gives.

use super::transform::Queued;
use crate::framebuffer::{ColorBuffer, Framebuffer};
use crate::primitive::deferred::{Deferred, Segment, Taken};
use crate::primitive::{counts_rows, DrawState};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};
use std::thread::JoinHandle;

/// Queues with at least this many vertices are transformed on several threads, and
/// drawn ahead (fewer do not pay for starting a thread).
const PARALLEL_QUEUE: usize = 4 * 1024;

/// A queue taken out to be drawn, with its vertices before T&L.
#[derive(Debug)]
struct Job {
    state: DrawState,
    buffers: &'static [ColorBuffer],
    queued: Queued,
    user_planes: bool,
    /// Whether the segments count row bins (see `primitive::counts_rows`).
    count_rows: bool,
    segments: Vec<Mutex<Segment>>,
    /// The next segment not yet claimed for T&L.
    next: AtomicUsize,
}

/// A segment's lock. No thread panics while holding one (T&L does not panic), and if
/// one did, the segment would only be drawn with some vertices left from before.
fn lock(segment: &Mutex<Segment>) -> MutexGuard<'_, Segment> {
    segment
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

impl Job {
    fn new(taken: Taken, queued: Queued) -> Self {
        Job {
            state: taken.state,
            buffers: taken.buffers,
            user_planes: queued.has_user_planes(),
            count_rows: counts_rows(taken.len),
            queued,
            segments: taken.segments.into_iter().map(Mutex::new).collect(),
            next: AtomicUsize::new(0),
        }
    }

    /// T&L of the segments no thread has claimed yet, until none is left.
    fn transform(&self) {
        loop {
            let i = self.next.fetch_add(1, Ordering::Relaxed);
            let Some(segment) = self.segments.get(i) else {
                return;
            };
            let mut segment = lock(segment);
            let start = segment.start;
            let (out, coords) = segment.outputs();
            let window = coords.whole(self.count_rows);
            let viewport = &self.state.viewport;
            self.queued
                .transform_segment(start, out, window, viewport, self.user_planes);
        }
    }

    /// T&L on up to `threads` threads (this one among them).
    fn transform_on(&self, threads: usize) {
        let helpers = threads.min(self.segments.len()).saturating_sub(1);
        std::thread::scope(|scope| {
            for _ in 0..helpers {
                scope.spawn(|| self.transform());
            }
            self.transform();
        });
    }

    /// Rasterizes the segments (all transformed: every thread's [`Self::transform`]
    /// has returned).
    fn draw(&self, framebuffer: &mut Framebuffer) {
        let segments: Vec<MutexGuard<Segment>> = self.segments.iter().map(lock).collect();
        let segments = segments.iter().map(|s| &**s);
        Taken::draw(&self.state, self.buffers, segments, framebuffer);
    }
}

/// The queue in flight, if any, and the buffers of drawn ones, kept for the next.
#[derive(Debug, Default)]
pub struct Flight {
    in_flight: Option<(Arc<Job>, JoinHandle<()>)>,
    spare_segments: Vec<Segment>,
    spare_queued: Queued,
}

impl Flight {
    /// Finishes the queue in flight, if any: joins its T&L and rasterizes it.
    pub fn land(&mut self, framebuffer: &mut Framebuffer) {
        let Some((job, worker)) = self.in_flight.take() else {
            return;
        };
        job.transform();
        // The worker has no other work, and T&L does not panic; were it to, its
        // segment is drawn as far as it got.
        let _ = worker.join();
        job.draw(framebuffer);
        // The worker has dropped its handle on the job, so this is the only one.
        if let Ok(job) = Arc::try_unwrap(job) {
            self.recycle(job);
        }
    }

    /// Draws the queue in flight and then the queued draws (their vertices in
    /// `queued`), T&L on up to `threads` threads.
    pub fn draw_now(
        &mut self,
        deferred: &mut Deferred,
        queued: &mut Queued,
        threads: usize,
        framebuffer: &mut Framebuffer,
    ) {
        self.land(framebuffer);
        if let Some(job) = self.take(deferred, queued) {
            job.transform_on(threads);
            job.draw(framebuffer);
            self.recycle(job);
        }
    }

    /// Draws the queue in flight, and sends the queued draws on: a worker thread
    /// starts their T&L, and [`Self::land`] finishes them. Small queues, or a single
    /// thread, draw at once instead.
    pub fn launch(
        &mut self,
        deferred: &mut Deferred,
        queued: &mut Queued,
        threads: usize,
        framebuffer: &mut Framebuffer,
    ) {
        if threads <= 1 || deferred.len() < PARALLEL_QUEUE {
            return self.draw_now(deferred, queued, threads, framebuffer);
        }
        self.land(framebuffer);
        let Some(job) = self.take(deferred, queued) else {
            return;
        };
        let job = Arc::new(job);
        let worker_job = job.clone();
        match std::thread::Builder::new().spawn(move || worker_job.transform()) {
            Ok(worker) => self.in_flight = Some((job, worker)),
            // No thread to be had: drawn here and now.
            Err(_) => {
                job.transform();
                job.draw(framebuffer);
            }
        }
    }

    /// Takes the queued draws and their vertices (`queued` is left empty, with the
    /// buffers of a queue drawn before).
    fn take(&mut self, deferred: &mut Deferred, queued: &mut Queued) -> Option<Job> {
        let taken = deferred.take(&mut self.spare_segments)?;
        let vertices = std::mem::replace(queued, std::mem::take(&mut self.spare_queued));
        Some(Job::new(taken, vertices))
    }

    fn recycle(&mut self, job: Job) {
        let segments = job.segments.into_iter();
        self.spare_segments.extend(segments.map(|s| {
            s.into_inner()
                .unwrap_or_else(|poisoned| poisoned.into_inner())
        }));
        let mut queued = job.queued;
        queued.clear();
        self.spare_queued = queued;
    }
}
