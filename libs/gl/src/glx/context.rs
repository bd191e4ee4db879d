//! GLX contexts and the drawables they render to.
//!
//! softgl's core keeps the framebuffer in the GL context, so a context bound to a drawable
//! renders into its own buffers sized to that drawable; glXSwapBuffers (double-buffered)
//! and glFlush / glFinish (single-buffered, and pixmaps) copy them to the X drawable with
//! XPutImage, rows flipped (GL's row 0 is the bottom). Two contexts bound to one window
//! thus have separate back buffers; each presents its own.
//!
//! The drawable's size is read with XGetGeometry at glXMakeCurrent and after every
//! presentation (the round trip that also catches the XPutImage's errors); a new size
//! resizes the framebuffer at the next glXSwapBuffers / glXMakeCurrent, so the frame after
//! a resize is drawn at the new size (Mesa additionally checks at glViewport).
//!
//! Lifetimes follow GLX 1.4 §3.3.7: a context is current to at most one thread; destroying
//! it while current only marks it, and it is freed when released (glXMakeCurrent to
//! another context or None, or the thread's exit). Context handles from C are checked
//! against the live list before use.

use super::config::Config;
use super::shm::ShmImage;
use super::xlib::{self, lock, DisplayId, Geometry};
use softgl::framebuffer::{Framebuffer, Presenter};
use softgl::state::{Context, Visual};
use softgl::winsys::{self, ContextHandle};
use std::cell::{Cell, RefCell};
use std::ffi::{c_int, c_ulong};
use std::sync::atomic::{AtomicBool, AtomicI32, Ordering};
use std::sync::{Arc, Mutex};
use std::thread::ThreadId;
use x11_dl::xlib::{Display, Xlib};

/// One GLX context; `__GLXcontextRec` is its name in `<GL/glx.h>` (opaque to C).
pub struct __GLXcontextRec {
    pub gl: ContextHandle,
    pub config: &'static Config,
    pub render_type: c_int,
    state: Mutex<ContextState>,
}

pub type GlxContext = __GLXcontextRec;

#[derive(Default)]
struct ContextState {
    /// The thread the context is current on.
    owner: Option<ThreadId>,
    /// glXDestroyContext was called while it was current.
    destroyed: bool,
    binding: Option<Binding>,
}

#[derive(Clone)]
struct Binding {
    draw: c_ulong,
    surface: Arc<Surface>,
}

/// An X drawable as a bound context sees it; shared with the context's presenter.
pub struct Surface {
    display: DisplayId,
    pub drawable: c_ulong,
    /// Present at every glFlush / glFinish (single-buffered config, or a pixmap).
    front: bool,
    /// Set while glXSwapBuffers presents.
    swapping: AtomicBool,
    /// Set when a presentation failed (the drawable is gone).
    lost: AtomicBool,
    masks: [c_ulong; 3],
    /// Size and depth at the last XGetGeometry.
    geometry: Mutex<Geometry>,
    gc: Mutex<usize>,
    pub swap_interval: AtomicI32,
}

impl Drop for Surface {
    fn drop(&mut self) {
        let gc = *lock(&self.gc);
        let Some(x) = xlib::xlib() else { return };
        if gc != 0 && xlib::is_open(self.display) {
            // SAFETY: the display is still open and the GC was created on it by us.
            unsafe { (x.XFreeGC)(self.display.address as *mut Display, gc as _) };
        }
    }
}

/// Every context created and not yet freed.
static LIVE: Mutex<Vec<usize>> = Mutex::new(Vec::new());

/// Drawables made with glXCreateWindow / glXCreatePixmap / glXCreateGLXPixmap.
pub struct DrawableRecord {
    pub display: usize,
    pub xid: c_ulong,
    pub pixmap: bool,
    pub config: &'static Config,
}

pub static DRAWABLES: Mutex<Vec<DrawableRecord>> = Mutex::new(Vec::new());

/// This thread's current context and drawables. Dropped at thread exit, which releases
/// the context (so another thread may make it current, or it is freed if destroyed).
#[derive(Default)]
pub struct Current {
    pub context: usize,
    pub display: usize,
    pub draw: c_ulong,
    pub read: c_ulong,
}

struct CurrentSlot(RefCell<Current>);

impl Drop for CurrentSlot {
    fn drop(&mut self) {
        let context = self.0.borrow().context;
        if context != 0 {
            // The core's own thread-local drops its handle by itself; only release ours.
            release(context as *mut GlxContext, false);
        }
    }
}

thread_local! {
    static CURRENT: CurrentSlot = CurrentSlot(RefCell::new(Current::default()));
    /// Whether this thread has used GLX (no destructor: readable even at thread exit).
    static STARTED: Cell<bool> = const { Cell::new(false) };
}

/// False once this thread's thread-locals are being destroyed: programs call GLX from
/// `atexit` handlers (freeglut's deinitialisation makes its context current again),
/// which glibc runs after the main thread's thread-local destructors. The first use on a
/// thread touches the core's thread-local before ours, so ours, destroyed in reverse
/// order of first use, goes first: while ours is alive, so is the core's.
fn thread_alive() -> bool {
    if !STARTED.with(Cell::get) {
        STARTED.with(|s| s.set(true));
        let _ = winsys::current();
    }
    CURRENT.try_with(|_| ()).is_ok()
}

/// (context, display, draw, read) current on this thread.
pub fn current() -> (usize, usize, c_ulong, c_ulong) {
    CURRENT
        .try_with(|c| {
            let c = c.0.borrow();
            (c.context, c.display, c.draw, c.read)
        })
        .unwrap_or((0, 0, 0, 0))
}

fn set_current_slot(current: Current) {
    let _ = CURRENT.try_with(|c| *c.0.borrow_mut() = current);
}

pub fn forget_display(address: usize) {
    lock(&DRAWABLES).retain(|d| d.display != address);
}

/// Runs `f` on a live context (not yet freed; it may be marked destroyed).
// The handle is only dereferenced after it is found in LIVE, so any pointer is safe here.
#[allow(clippy::not_unsafe_ptr_arg_deref)]
pub fn with_live<R>(handle: *mut GlxContext, f: impl FnOnce(&GlxContext) -> R) -> Option<R> {
    let live = lock(&LIVE);
    if handle.is_null() || !live.contains(&(handle as usize)) {
        return None;
    }
    // SAFETY: the handle is in LIVE, so it came from Box::into_raw in create() and is not
    // freed: freeing removes it from LIVE under this lock first, which we hold.
    let context = unsafe { &*handle };
    Some(f(context))
}

/// Whether the context is live and not marked destroyed.
pub fn is_valid(handle: *mut GlxContext) -> bool {
    with_live(handle, |c| !lock(&c.state).destroyed).unwrap_or(false)
}

/// A new context for `config`; `debug` makes it a debug context (GLX_CONTEXT_DEBUG_BIT_ARB).
pub fn create(config: &'static Config, render_type: c_int, debug: bool) -> *mut GlxContext {
    let mut context = Context::new(Visual {
        depth_bits: config.depth_bits,
        stencil_bits: config.stencil_bits,
        // The core takes the accumulation buffer's bits over all four channels.
        accum_bits: 4 * config.accum_bits,
        double_buffered: config.double,
        no_alpha: config.color[3] == 0,
        back_is_front: false,
        samples: config.samples,
    });
    if debug {
        context.make_debug_context();
    }
    let handle = Box::into_raw(Box::new(GlxContext {
        gl: Arc::new(Mutex::new(context)),
        config,
        render_type,
        state: Mutex::new(ContextState::default()),
    }));
    lock(&LIVE).push(handle as usize);
    handle
}

/// Frees a context: it leaves LIVE first, so no other call can reach it.
fn free(handle: *mut GlxContext) {
    let mut live = lock(&LIVE);
    let Some(i) = live.iter().position(|&h| h == handle as usize) else {
        return;
    };
    live.swap_remove(i);
    drop(live);
    // SAFETY: the handle was live (from Box::into_raw) and is now out of LIVE; this is
    // the only free.
    drop(unsafe { Box::from_raw(handle) });
}

/// glXDestroyContext: frees now, or marks for freeing at release if current somewhere.
pub fn destroy(handle: *mut GlxContext) {
    let free_now = with_live(handle, |c| {
        let mut s = lock(&c.state);
        s.destroyed = true;
        s.owner.is_none()
    });
    if free_now == Some(true) {
        free(handle);
    }
}

/// Releases the context current on this thread (as glXMakeCurrent does before binding
/// another): implicit glFlush, ownership dropped, freed if it was destroyed.
fn release(handle: *mut GlxContext, flush: bool) {
    let destroyed = with_live(handle, |c| {
        if flush {
            winsys::with_context(&c.gl, |ctx| ctx.present());
        }
        let mut s = lock(&c.state);
        s.owner = None;
        s.binding = None;
        s.destroyed
    });
    if destroyed == Some(true) {
        free(handle);
    }
}

/// Unbinds whatever is current on this thread.
pub fn release_current() {
    if !thread_alive() {
        return; // the core's thread-local releases the context by itself
    }
    let (context, ..) = current();
    if context != 0 {
        release(context as *mut GlxContext, true);
    }
    set_current_slot(Current::default());
    winsys::set_current(None);
}

/// Why glXMakeCurrent failed (the X error a server would send).
#[derive(Debug)]
pub enum BindError {
    BadContext,
    BadAccess,
    /// The thread's locals are gone (an `atexit` handler, as freeglut's teardown):
    /// nothing can be current any more. Not the program's mistake, so not reported.
    ThreadExiting,
    BadDrawable,
    BadAlloc,
}

/// glXMakeContextCurrent(dpy, draw, read, ctx) for a non-NULL context.
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn make_current(
    x: &'static Xlib,
    dpy: *mut Display,
    draw: c_ulong,
    read: c_ulong,
    handle: *mut GlxContext,
) -> Result<(), BindError> {
    if !is_valid(handle) {
        return Err(BindError::BadContext);
    }
    if !thread_alive() {
        return Err(BindError::ThreadExiting);
    }
    // SAFETY: dpy is open (caller contract).
    let display = unsafe { xlib::register(x, dpy) };
    // SAFETY: dpy is open (caller contract).
    let geometry = unsafe { xlib::geometry(x, dpy, draw) }.ok_or(BindError::BadDrawable)?;
    if read != draw {
        // SAFETY: as above.
        unsafe { xlib::geometry(x, dpy, read) }.ok_or(BindError::BadDrawable)?;
    }
    let me = std::thread::current().id();
    let (previous, ..) = current();
    let taken = with_live(handle, |c| lock(&c.state).owner.is_some_and(|o| o != me));
    match taken {
        None => return Err(BindError::BadContext),
        Some(true) => return Err(BindError::BadAccess),
        Some(false) => {}
    }
    if previous != 0 && previous != handle as usize {
        release(previous as *mut GlxContext, true);
        set_current_slot(Current::default());
        winsys::set_current(None);
    }
    let pixmap = lock(&DRAWABLES)
        .iter()
        .any(|d| d.display == dpy as usize && d.xid == draw && d.pixmap);
    let bound = with_live(handle, |c| {
        let mut s = lock(&c.state);
        let same = s
            .binding
            .as_ref()
            .is_some_and(|b| b.draw == draw && b.surface.display == display);
        let surface = match &s.binding {
            Some(b) if same => b.surface.clone(),
            _ => Arc::new(Surface {
                display,
                drawable: draw,
                front: pixmap || !c.config.double,
                swapping: AtomicBool::new(false),
                lost: AtomicBool::new(false),
                masks: c.config.masks,
                geometry: Mutex::new(geometry),
                gc: Mutex::new(0),
                swap_interval: AtomicI32::new(1),
            }),
        };
        *lock(&surface.geometry) = geometry;
        // Through this thread's hold when the context is already current here; None when
        // another thread has it current.
        let sized = winsys::with_context(&c.gl, |ctx| {
            if !same {
                ctx.presenter = Some(Box::new(XPresenter {
                    surface: surface.clone(),
                    scratch: Vec::new(),
                    shm: None,
                    shm_refused: false,
                }));
            }
            ctx.resize(geometry.width as usize, geometry.height as usize)
        });
        match sized {
            None => return Err(BindError::BadAccess),
            Some(false) => return Err(BindError::BadAlloc),
            Some(true) => {}
        }
        if !winsys::set_current(Some(c.gl.clone())) {
            return Err(BindError::BadAccess);
        }
        s.binding = Some(Binding { draw, surface });
        s.owner = Some(me);
        Ok(())
    });
    bound.unwrap_or(Err(BindError::BadContext))?;
    set_current_slot(Current {
        context: handle as usize,
        display: dpy as usize,
        draw,
        read,
    });
    Ok(())
}

/// The context and surface presenting drawable `draw` of `dpy`: this thread's current
/// context if it draws there, else any context bound to it.
fn bound_to(dpy: *mut Display, draw: c_ulong) -> Option<(ContextHandle, Arc<Surface>)> {
    let pick = |c: &GlxContext| {
        let s = lock(&c.state);
        let b = s.binding.as_ref()?;
        (b.draw == draw && b.surface.display.address == dpy as usize)
            .then(|| (c.gl.clone(), b.surface.clone()))
    };
    let (context, ..) = current();
    if let Some(found) = with_live(context as *mut GlxContext, pick).flatten() {
        return Some(found);
    }
    let live: Vec<usize> = lock(&LIVE).clone();
    live.into_iter()
        .find_map(|h| with_live(h as *mut GlxContext, pick).flatten())
}

/// glXSwapBuffers: presents the back buffer, then follows a new drawable size.
pub fn swap(dpy: *mut Display, draw: c_ulong) -> bool {
    if !thread_alive() {
        return false;
    }
    let Some((gl, surface)) = bound_to(dpy, draw) else {
        return false;
    };
    // None when another thread has the context current: that thread presents its own.
    winsys::with_context(&gl, |ctx| swap_surface(ctx, &surface)).is_some()
}

/// Swaps `ctx`'s buffers and presents its front buffer on `surface`'s drawable (dumped
/// with SOFTGL_DUMP), then follows the drawable's new size: glXSwapBuffers, and
/// eglSwapBuffers on an X11 window surface. False when the drawable could not be drawn
/// to (destroyed).
pub fn swap_surface(ctx: &mut Context, surface: &Surface) -> bool {
    surface.lost.store(false, Ordering::SeqCst);
    surface.swapping.store(true, Ordering::SeqCst);
    ctx.swap_buffers();
    ctx.present();
    surface.swapping.store(false, Ordering::SeqCst);
    softgl::framebuffer::dump::dump_frame(ctx.window_framebuffer());
    follow_size(ctx, surface);
    !surface.lost.load(Ordering::SeqCst)
}

/// An X drawable presented as GLX presents it, for another window system (EGL's X11
/// window and pixmap surfaces): `masks` are its visual's, `geometry` its size now, and
/// `front` whether it shows every glFlush / glFinish (a pixmap: one colour buffer) rather
/// than the swaps of a double-buffered window. Install [`presenter`] in the context that
/// draws to it.
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn drawable_surface(
    x: &'static Xlib,
    dpy: *mut Display,
    drawable: c_ulong,
    masks: [c_ulong; 3],
    geometry: Geometry,
    front: bool,
) -> Arc<Surface> {
    // SAFETY: dpy is open (caller contract).
    let display = unsafe { xlib::register(x, dpy) };
    Arc::new(Surface {
        display,
        drawable,
        front,
        swapping: AtomicBool::new(false),
        lost: AtomicBool::new(false),
        masks,
        geometry: Mutex::new(geometry),
        gc: Mutex::new(0),
        swap_interval: AtomicI32::new(1),
    })
}

/// The presenter that shows a context's frames on `surface` (MIT-SHM, else XPutImage).
pub fn presenter(surface: &Arc<Surface>) -> Box<dyn Presenter> {
    Box::new(XPresenter {
        surface: surface.clone(),
        scratch: Vec::new(),
        shm: None,
        shm_refused: false,
    })
}

impl Surface {
    /// The drawable's size and depth at the last XGetGeometry.
    pub fn geometry(&self) -> Geometry {
        *lock(&self.geometry)
    }

    /// Asks the server for the drawable's size now (as glXMakeCurrent does); None when
    /// it is gone or its display closed.
    pub fn query_geometry(&self) -> Option<Geometry> {
        let x = xlib::xlib()?;
        if !xlib::is_open(self.display) {
            return None;
        }
        // SAFETY: the display is open (checked just above).
        let g = unsafe { xlib::geometry(x, self.display.address as *mut Display, self.drawable) }?;
        *lock(&self.geometry) = g;
        Some(g)
    }
}

/// glXWaitGL / implicit flushes: presents a single-buffered drawable, follows its size.
pub fn wait_gl() {
    if !thread_alive() {
        return;
    }
    let (context, ..) = current();
    let _ = with_live(context as *mut GlxContext, |c| {
        let surface = lock(&c.state).binding.as_ref().map(|b| b.surface.clone());
        winsys::with_context(&c.gl, |ctx| {
            ctx.present();
            if let Some(surface) = surface {
                follow_size(ctx, &surface);
            }
        });
    });
}

fn follow_size(ctx: &mut Context, surface: &Surface) {
    let g = *lock(&surface.geometry);
    let (w, h) = (g.width as usize, g.height as usize);
    let window = ctx.window_framebuffer();
    if (w, h) != (window.width, window.height) {
        ctx.resize(w, h);
    }
}

/// The surface of this thread's current drawable `draw`, if any (swap interval).
pub fn current_surface(draw: c_ulong) -> Option<Arc<Surface>> {
    let (context, display, ..) = current();
    bound_to(display as *mut Display, draw)
        .filter(|_| context != 0)
        .map(|(_, s)| s)
}

/// Copies `src`'s state to `dst` (glXCopyContext; GL's attribute groups are not split in
/// softgl's state, so every mask copies everything). False when `dst` is current.
pub fn copy_state(src: *mut GlxContext, dst: *mut GlxContext) -> bool {
    if src == dst || !thread_alive() {
        return false;
    }
    let state = with_live(src, |c| {
        winsys::with_context(&c.gl, |ctx| ctx.state.clone())
    });
    let Some(Some(state)) = state else {
        return false;
    };
    with_live(dst, |c| {
        if lock(&c.state).owner.is_some() {
            return false;
        }
        winsys::with_context(&c.gl, |ctx| *ctx.state = state).is_some()
    })
    .unwrap_or(false)
}

/// Delivers a context's framebuffer to its X drawable.
struct XPresenter {
    surface: Arc<Surface>,
    /// The XPutImage staging bytes, when MIT-SHM is not used.
    scratch: Vec<u8>,
    /// The MIT-SHM image, made for the framebuffer's size and the drawable's depth.
    shm: Option<ShmImage>,
    /// MIT-SHM failed once for this surface: XPutImage from now on.
    shm_refused: bool,
}

impl Presenter for XPresenter {
    fn present(&mut self, fb: &Framebuffer) {
        let s = &self.surface;
        // A double-buffered window shows its front buffer at swaps, and at flushes while
        // the program draws to the front buffer.
        let shown = s.front || s.swapping.load(Ordering::SeqCst) || fb.drawing_to_front();
        if !shown || fb.width == 0 || fb.height == 0 {
            return;
        }
        let Some(x) = xlib::xlib() else { return };
        if !xlib::is_open(s.display) {
            return;
        }
        let dpy = s.display.address as *mut Display;
        let size = (fb.width as u32, fb.height as u32, lock(&s.geometry).depth);
        let fits = |i: &ShmImage| (i.width, i.height, i.depth) == size;
        if !self.shm_refused && !self.shm.as_ref().is_some_and(fits) {
            self.shm = None;
            // SAFETY: the display is open (checked just above; closing it from another
            // thread while this one renders to it would be the program's own
            // use-after-free); no trap is active here.
            self.shm = unsafe { ShmImage::new(x, dpy, s.display, size.2, size.0, size.1) };
            self.shm_refused = self.shm.is_none();
        }
        // SAFETY: as above.
        let ok = unsafe { put_image(x, dpy, s, fb, &mut self.scratch, self.shm.as_mut()) };
        if !ok {
            s.lost.store(true, Ordering::SeqCst);
            xlib::note(
                "glXSwapBuffers",
                "XPutImage to the drawable failed (destroyed?)",
            );
        }
    }

    fn drawable_size(&mut self) -> Option<(usize, usize)> {
        let s = &self.surface;
        let x = xlib::xlib()?;
        if !xlib::is_open(s.display) {
            return None;
        }
        let dpy = s.display.address as *mut Display;
        // SAFETY: the display is open (checked just above), as in `present`.
        let g = unsafe { xlib::geometry(x, dpy, s.drawable) }?;
        *lock(&s.geometry) = g;
        Some((g.width as usize, g.height as usize))
    }
}

/// One channel's contribution to a pixel value, for each 8-bit level.
fn channel_table(mask: c_ulong) -> [u32; 256] {
    let shift = mask.trailing_zeros();
    let bits = (mask >> shift).count_ones();
    std::array::from_fn(|v| {
        if mask == 0 {
            return 0;
        }
        let max = (1u64 << bits) - 1;
        let scaled = (v as u64 * max + 127) / 255;
        (scaled << shift) as u32
    })
}

/// XShmPutImage (with `shm`) or XPutImage of `fb`'s front buffer (rows flipped) to the
/// surface's drawable, then XGetGeometry (the round trip that reports errors and the
/// drawable's new size, and after which the server is done reading the segment), all
/// trapped.
///
/// # Safety
/// `dpy` is an open display; `shm`, if any, is attached to it.
unsafe fn put_image(
    x: &'static Xlib,
    dpy: *mut Display,
    s: &Surface,
    fb: &Framebuffer,
    scratch: &mut Vec<u8>,
    shm: Option<&mut ShmImage>,
) -> bool {
    // SAFETY: dpy is open (caller contract); everything below runs inside the trap.
    let trap = unsafe { xlib::Trap::new(x, dpy) };
    let depth = lock(&s.geometry).depth;
    let mut gc = lock(&s.gc);
    if *gc == 0 {
        // SAFETY: dpy is open; a GC with default values for the drawable's depth.
        *gc = unsafe { (x.XCreateGC)(dpy, s.drawable, 0, std::ptr::null_mut()) } as usize;
    }
    if let Some(shm) = shm {
        let (bpl, bpp, msb) = shm.layout();
        fill(shm.data(), bpl, bpp, msb, s.masks, depth, fb);
        // SAFETY: dpy is open and the image attached to it; `gc` is a GC of it.
        unsafe { shm.put(dpy, s.drawable, *gc as _) };
    } else if !unsafe { put_plain(x, dpy, s, fb, scratch, *gc as _, depth) } {
        return false;
    }
    // SAFETY: dpy is open; the reply is the round trip that flushes the put's errors.
    let g = unsafe { xlib::geometry_untrapped(x, dpy, s.drawable) };
    if let Some(g) = g {
        *lock(&s.geometry) = g;
    }
    trap.error() == 0 && g.is_some()
}

/// XPutImage of `fb`'s front buffer from `scratch`. False when no image can be made.
///
/// # Safety
/// `dpy` is an open display; `gc` is a GC of it.
unsafe fn put_plain(
    x: &'static Xlib,
    dpy: *mut Display,
    s: &Surface,
    fb: &Framebuffer,
    scratch: &mut Vec<u8>,
    gc: x11_dl::xlib::GC,
    depth: u32,
) -> bool {
    let (width, height) = (fb.width as u32, fb.height as u32);
    // SAFETY: dpy is open; with a NULL data pointer XCreateImage only fills in the layout
    // (bytes per line, bits per pixel, byte order) for this depth.
    let image = unsafe {
        (x.XCreateImage)(
            dpy,
            std::ptr::null_mut(),
            depth,
            x11_dl::xlib::ZPixmap,
            0,
            std::ptr::null_mut(),
            width,
            height,
            32,
            0,
        )
    };
    if image.is_null() {
        return false;
    }
    // SAFETY: XCreateImage returned a valid image; read its layout fields.
    let (bpl, bpp, msb) = unsafe {
        (
            (*image).bytes_per_line as usize,
            (*image).bits_per_pixel,
            (*image).byte_order == x11_dl::xlib::MSBFirst,
        )
    };
    let bytes = bpl * height as usize;
    scratch.clear();
    scratch.resize(bytes, 0);
    fill(scratch, bpl, bpp, msb, s.masks, depth, fb);
    // SAFETY: the image's data points at `scratch` (bytes_per_line × height bytes) only
    // for the XPutImage, and is reset to NULL before XDestroyImage so Xlib never frees it.
    unsafe {
        (*image).data = scratch.as_mut_ptr().cast();
        (x.XPutImage)(dpy, s.drawable, gc, image, 0, 0, 0, 0, width, height);
        (*image).data = std::ptr::null_mut();
        (x.XDestroyImage)(image);
    }
    true
}

/// Packs the framebuffer into XImage bytes (top row first).
fn fill(
    out: &mut [u8],
    bpl: usize,
    bpp: c_int,
    msb: bool,
    masks: [c_ulong; 3],
    depth: u32,
    fb: &Framebuffer,
) {
    let [r, g, b] = masks;
    let alpha = if depth >= 32 {
        0xFFFF_FFFFu64 as c_ulong & !(r | g | b)
    } else {
        0
    };
    let tables = [
        channel_table(r),
        channel_table(g),
        channel_table(b),
        channel_table(alpha),
    ];
    let bytes_pp = (bpp as usize).div_ceil(8);
    // A multisample window shows its front buffer resolved (out of memory: not shown).
    let Some(front) = fb.shown() else { return };
    if (bytes_pp, msb, masks) == (4, false, [0xFF_0000, 0xFF00, 0xFF]) {
        // The TrueColor visuals of every X server here (BGRX or BGRA bytes): a swap of
        // red and blue per pixel, in a loop the compiler vectorizes, where the tables
        // took a quarter of a small window's frame (glxgears, 300×300).
        let alpha_bits = if alpha == 0xFF00_0000 { 0xFF00_0000 } else { 0 };
        for (y, row) in out.chunks_exact_mut(bpl).enumerate().take(fb.height) {
            let src = &front[(fb.height - 1 - y) * fb.width..][..fb.width];
            for (px, dst) in src.iter().zip(row.chunks_exact_mut(4)) {
                let v = u32::from_le_bytes(*px);
                let swapped = (v & 0xFF00) | (v >> 16 & 0xFF) | (v & 0xFF) << 16;
                dst.copy_from_slice(&(swapped | v & alpha_bits).to_le_bytes());
            }
        }
        return;
    }
    for (y, row) in out.chunks_exact_mut(bpl).enumerate().take(fb.height) {
        let src = &front[(fb.height - 1 - y) * fb.width..][..fb.width];
        for (px, dst) in src.iter().zip(row.chunks_exact_mut(bytes_pp)) {
            let v = tables[0][px[0] as usize]
                | tables[1][px[1] as usize]
                | tables[2][px[2] as usize]
                | tables[3][px[3] as usize];
            let le = v.to_le_bytes();
            let be = v.to_be_bytes();
            match (bytes_pp, msb) {
                (4, false) => dst.copy_from_slice(&le),
                (4, true) => dst.copy_from_slice(&be),
                (3, false) => dst.copy_from_slice(&le[..3]),
                (3, true) => dst.copy_from_slice(&be[1..]),
                (2, false) => dst.copy_from_slice(&le[..2]),
                (2, true) => dst.copy_from_slice(&be[2..]),
                _ => {}
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pixels_pack_to_visual_masks() {
        let mut fb = Framebuffer::new(2, 2, 0, 0).unwrap();
        fb.color = vec![
            [255, 0, 0, 255],
            [0, 255, 0, 255],
            [0, 0, 255, 0],
            [1, 2, 3, 4],
        ];
        let mut out = vec![0u8; 16];
        fill(&mut out, 8, 32, false, [0xff0000, 0xff00, 0xff], 24, &fb);
        // Top row first: framebuffer row 1.
        assert_eq!(&out[0..8], &[255, 0, 0, 0, 3, 2, 1, 0]);
        assert_eq!(&out[8..16], &[0, 0, 255, 0, 0, 255, 0, 0]);
        let mut out = vec![0u8; 8];
        fill(&mut out, 4, 16, false, [0xf800, 0x07e0, 0x001f], 16, &fb);
        assert_eq!(u16::from_le_bytes([out[4], out[5]]), 0xF800);
        let mut out = vec![0u8; 16];
        fill(&mut out, 8, 32, false, [0xff0000, 0xff00, 0xff], 32, &fb);
        assert_eq!(
            &out[4..8],
            &[3, 2, 1, 4],
            "alpha in the top byte of depth-32 visuals"
        );
    }

    #[test]
    fn true_color_pixels_pack_as_the_tables_say() {
        // The BGRX/BGRA loop against the masks' tables, for many colours.
        let (width, height) = (37, 5);
        let mut fb = Framebuffer::new(width, height, 0, 0).unwrap();
        for (i, px) in fb.color.iter_mut().enumerate() {
            *px = (i as u32).wrapping_mul(2_654_435_761).to_le_bytes();
        }
        let masks = [0xff0000, 0xff00, 0xff];
        for (depth, alpha) in [(24, 0), (32, 0xff00_0000)] {
            let tables = [0xff0000, 0xff00, 0xff, alpha].map(channel_table);
            let mut out = vec![0u8; width * height * 4];
            fill(&mut out, width * 4, 32, false, masks, depth, &fb);
            for (i, px) in fb.color.iter().enumerate() {
                let (x, y) = (i % width, i / width);
                let at = ((height - 1 - y) * width + x) * 4;
                let v = (0..4).fold(0, |v, c| v | tables[c][px[c] as usize]);
                assert_eq!(out[at..at + 4], v.to_le_bytes(), "depth {depth} pixel {i}");
            }
        }
    }
}
