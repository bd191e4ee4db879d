//! Drawing the deferred queue ([`super::deferred`]), and drawing it ahead. A queue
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
//! and a queue is rasterized before anything after it touches the framebuffer (the
//! only way to it, `Renderer::framebuffer`, lands the queue in flight first), so the
//! image is the one drawing in order gives.

use super::deferred::{draw_segments, Deferred, QueueKey, Segment, Taken};
use crate::framebuffer::Framebuffer;
use crate::memory::OutOfMemory;
use crate::primitive::counts_rows;
use crate::vertex::transform::Queued;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};

/// Queues with at least this many vertices are transformed on several threads, and
/// drawn ahead (fewer do not pay for handing work to another thread).
const PARALLEL_QUEUE: usize = 4 * 1024;

/// A queue taken out to be drawn, with its vertices before T&L.
#[derive(Debug)]
struct Job {
    key: QueueKey,
    queued: Queued,
    user_planes: bool,
    /// Whether the segments count row bins (see `primitive::counts_rows`).
    count_rows: bool,
    segments: Vec<Mutex<Slot>>,
    /// The next segment not yet claimed for T&L.
    next: AtomicUsize,
}

/// A segment and whether its T&L is done: a thread that claimed it may find it done
/// by the recording thread, which transforms what is not done when it draws.
#[derive(Debug)]
struct Slot {
    done: bool,
    segment: Segment,
}

/// A segment's lock. No thread panics while holding one (T&L does not panic), and if
/// one did, the segment would only be drawn with some vertices left from before.
fn lock(slot: &Mutex<Slot>) -> MutexGuard<'_, Slot> {
    slot.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

impl Job {
    fn new(taken: Taken, queued: Queued) -> Self {
        let slot = |segment| {
            Mutex::new(Slot {
                done: false,
                segment,
            })
        };
        Job {
            key: taken.key,
            user_planes: queued.has_user_planes(),
            count_rows: counts_rows(taken.len),
            queued,
            segments: taken.segments.into_iter().map(slot).collect(),
            next: AtomicUsize::new(0),
        }
    }

    /// T&L of the segments no thread has claimed yet, until none is left.
    fn transform(&self) {
        loop {
            let i = self.next.fetch_add(1, Ordering::Relaxed);
            let Some(slot) = self.segments.get(i) else {
                return;
            };
            self.transform_slot(&mut lock(slot));
        }
    }

    fn transform_slot(&self, slot: &mut Slot) {
        if slot.done {
            return;
        }
        let segment = &mut slot.segment;
        let start = segment.start;
        let (out, coords) = segment.outputs();
        let window = coords.whole(self.count_rows);
        let viewport = &self.key.state.viewport;
        self.queued
            .transform_segment(start, out, window, viewport, self.user_planes);
        slot.done = true;
    }

    /// T&L on up to `threads` threads (this one among them).
    fn transform_on(&self, threads: usize) {
        let helpers = threads.min(self.segments.len()).saturating_sub(1);
        crate::workers::on_threads(helpers, || self.transform());
    }

    /// Rasterizes the segments, first transforming any not done yet (claimed by a
    /// worker that has not begun it); a segment a worker is transforming is waited for.
    fn draw(&self, framebuffer: &mut Framebuffer) -> Result<(), OutOfMemory> {
        let mut slots: Vec<MutexGuard<Slot>> = self.segments.iter().map(lock).collect();
        for slot in &mut slots {
            self.transform_slot(slot);
        }
        let segments = slots.iter().map(|s| &s.segment);
        draw_segments(&self.key, segments, framebuffer)
    }
}

/// The queue in flight, if any, and the buffers of drawn ones, kept for the next.
#[derive(Debug, Default)]
pub struct Flight {
    in_flight: Option<Arc<Job>>,
    spare_segments: Vec<Segment>,
    spare_queued: Queued,
}

impl Flight {
    /// Whether no queue is in flight.
    pub fn is_empty(&self) -> bool {
        self.in_flight.is_none()
    }

    /// Finishes the queue in flight, if any: transforms what the worker has not begun
    /// and rasterizes it.
    pub fn land(&mut self, framebuffer: &mut Framebuffer) -> Result<(), OutOfMemory> {
        let Some(job) = self.in_flight.take() else {
            return Ok(());
        };
        job.transform();
        let drawn = job.draw(framebuffer);
        self.recycle_shared(job);
        drawn
    }

    /// Draws the queue in flight and then the queued draws (their vertices in
    /// `queued`), T&L on up to `threads` threads. [`OutOfMemory`]: the queued draws
    /// could not be drawn and are dropped.
    pub fn draw_now(
        &mut self,
        deferred: &mut Deferred,
        queued: &mut Queued,
        threads: usize,
        framebuffer: &mut Framebuffer,
    ) -> Result<(), OutOfMemory> {
        let landed = self.land(framebuffer);
        if let Some(job) = self.take(deferred, queued)? {
            job.transform_on(threads);
            let drawn = job.draw(framebuffer);
            self.recycle(job);
            drawn?;
        }
        landed
    }

    /// Draws the queue in flight, and sends the queued draws on: a worker thread
    /// starts their T&L, and [`Self::land`] finishes them. Small queues, or a single
    /// thread, draw at once instead. [`OutOfMemory`] as for [`Self::draw_now`].
    pub fn launch(
        &mut self,
        deferred: &mut Deferred,
        queued: &mut Queued,
        threads: usize,
        framebuffer: &mut Framebuffer,
    ) -> Result<(), OutOfMemory> {
        if threads <= 1 || deferred.len() < PARALLEL_QUEUE {
            return self.draw_now(deferred, queued, threads, framebuffer);
        }
        let landed = self.land(framebuffer);
        let Some(job) = self.take(deferred, queued)? else {
            return landed;
        };
        let job = Arc::new(job);
        let worker_job = job.clone();
        // Without a worker the queue is still drawn, by the recording thread at `land`.
        crate::workers::in_background(move || worker_job.transform());
        self.in_flight = Some(job);
        landed
    }

    /// Takes the queued draws and their vertices (`queued` is left empty, with the
    /// buffers of a queue drawn before; also when the segments' buffers cannot be had).
    fn take(
        &mut self,
        deferred: &mut Deferred,
        queued: &mut Queued,
    ) -> Result<Option<Job>, OutOfMemory> {
        let taken = deferred.take(&mut self.spare_segments);
        if taken.is_err() {
            queued.clear();
        }
        let Some(taken) = taken? else {
            return Ok(None);
        };
        let vertices = std::mem::replace(queued, std::mem::take(&mut self.spare_queued));
        Ok(Some(Job::new(taken, vertices)))
    }

    /// Keeps the buffers of a drawn job shared with a worker, once the worker has let
    /// go of it: it has no segment left to claim, so only its return is waited for, a
    /// short while (after which the buffers are left to it).
    fn recycle_shared(&mut self, mut job: Arc<Job>) {
        for _ in 0..1000 {
            match Arc::try_unwrap(job) {
                Ok(job) => return self.recycle(job),
                Err(shared) => job = shared,
            }
            std::thread::yield_now();
        }
    }

    fn recycle(&mut self, job: Job) {
        let slots = job.segments.into_iter();
        let slots = slots.map(|s| {
            s.into_inner()
                .unwrap_or_else(|poisoned| poisoned.into_inner())
        });
        self.spare_segments.extend(slots.map(|slot| slot.segment));
        let mut queued = job.queued;
        queued.clear();
        self.spare_queued = queued;
    }
}
