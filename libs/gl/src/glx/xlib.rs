//! Xlib, loaded when GLX is first used (x11-dl `dlopen`s `libX11.so.6`, which is the very
//! library the program already has loaded, so the `Display *` it hands us is ours to use),
//! the displays softgl has seen, and the X error trap.
//!
//! Errors: a bad drawable XID from the program must make the GLX call fail, not run the
//! program's X error handler (whose default exits). Every request softgl sends that can
//! fail runs inside [`Trap`]: our handler is installed for the duration and swallows the
//! errors of requests from the trap's first serial on, on that display; any other error
//! (an earlier request of the program's own, or another display's) goes to the handler
//! that was installed before. Every trapped sequence ends with a round trip (a reply or
//! `XSync`), so its errors have arrived before the trap ends.
//!
//! Threads: Xlib is only thread-safe when `XInitThreads` ran before any other Xlib call;
//! libX11 1.8 (Debian bookworm) does that itself in `XOpenDisplay`. softgl never calls
//! `XInitThreads` (a library cannot: it would come too late for the display the program
//! has open), so programs that use one display from several threads on an older libX11
//! must call it themselves, as they must with Mesa. softgl's own X requests are serialised
//! by the trap's lock (the handler is process-wide state too).

use std::ffi::{c_int, c_ulong};
use std::ptr::null_mut;
use std::sync::atomic::{AtomicU64, AtomicU8, AtomicUsize, Ordering};
use std::sync::{Mutex, MutexGuard, OnceLock};
use x11_dl::xlib::{Display, XErrorEvent, XExtCodes, Xlib};

/// The Xlib function table; None when libX11 cannot be loaded (then every GLX call fails).
pub fn xlib() -> Option<&'static Xlib> {
    static XLIB: OnceLock<Option<Xlib>> = OnceLock::new();
    XLIB.get_or_init(|| match Xlib::open() {
        Ok(x) => Some(x),
        Err(e) => {
            eprintln!("softgl: GLX: cannot load libX11: {e}");
            None
        }
    })
    .as_ref()
}

/// Whether `SOFTGL_DEBUG` asks for the reason of each failing GLX call on stderr.
pub fn debug_enabled() -> bool {
    static DEBUG: OnceLock<bool> = OnceLock::new();
    *DEBUG.get_or_init(|| std::env::var("SOFTGL_DEBUG").is_ok_and(|v| !v.is_empty() && v != "0"))
}

/// Prints why a GLX call failed when `SOFTGL_DEBUG` is set.
pub fn note(function: &str, why: &str) {
    if debug_enabled() {
        eprintln!("softgl: {function}: {why}");
    }
}

pub fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

/// A display softgl has seen: its address and a generation, so a display closed and a new
/// one opened at the same address are told apart.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DisplayId {
    pub address: usize,
    pub generation: u64,
}

/// Open displays softgl has seen (removed by the close hook that XCloseDisplay calls).
static DISPLAYS: Mutex<Vec<DisplayId>> = Mutex::new(Vec::new());
static GENERATION: AtomicU64 = AtomicU64::new(1);

/// Called for each display the first time softgl sees it. Returns its id; installs a
/// close hook so the per-display data (configs, surfaces) is dropped with the display.
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn register(x: &Xlib, dpy: *mut Display) -> DisplayId {
    let mut displays = lock(&DISPLAYS);
    if let Some(id) = displays.iter().find(|d| d.address == dpy as usize) {
        return *id;
    }
    let id = DisplayId {
        address: dpy as usize,
        generation: GENERATION.fetch_add(1, Ordering::Relaxed),
    };
    displays.push(id);
    drop(displays);
    // SAFETY: dpy is an open display (the caller's contract for every GLX call taking
    // one). XAddExtension allocates an extension record owned by the display; the hook is
    // a plain function that only touches softgl's own tables.
    unsafe {
        let codes = (x.XAddExtension)(dpy);
        if !codes.is_null() {
            (x.XESetCloseDisplay)(dpy, (*codes).extension, Some(on_close));
        }
    }
    id
}

/// Whether display `id` is still open.
pub fn is_open(id: DisplayId) -> bool {
    lock(&DISPLAYS).contains(&id)
}

unsafe extern "C" fn on_close(dpy: *mut Display, _codes: *mut XExtCodes) -> c_int {
    let _ = std::panic::catch_unwind(|| {
        lock(&DISPLAYS).retain(|d| d.address != dpy as usize);
        super::config::forget_display(dpy as usize);
        super::context::forget_display(dpy as usize);
    });
    0
}

type Handler = Option<unsafe extern "C" fn(*mut Display, *mut XErrorEvent) -> c_int>;

static TRAP_LOCK: Mutex<()> = Mutex::new(());
static TRAP_DISPLAY: AtomicUsize = AtomicUsize::new(0);
// c_ulong and usize have the same width on Linux (LP64 and ILP32).
static TRAP_SERIAL: AtomicUsize = AtomicUsize::new(0);
static TRAP_ERROR: AtomicU8 = AtomicU8::new(0);
static PREVIOUS: AtomicUsize = AtomicUsize::new(0);

unsafe extern "C" fn trap_handler(dpy: *mut Display, event: *mut XErrorEvent) -> c_int {
    // SAFETY: Xlib passes a valid error event for the duration of the call.
    let (serial, code) = unsafe { ((*event).serial, (*event).error_code) };
    if dpy as usize == TRAP_DISPLAY.load(Ordering::SeqCst)
        && serial as usize >= TRAP_SERIAL.load(Ordering::SeqCst)
    {
        TRAP_ERROR.store(code.max(1), Ordering::SeqCst);
        return 0;
    }
    let previous = PREVIOUS.load(Ordering::SeqCst);
    if previous == 0 {
        return 0;
    }
    // SAFETY: PREVIOUS holds the handler XSetErrorHandler returned (a function of the
    // program's or Xlib's default), stored as an address while the trap is set.
    let previous: unsafe extern "C" fn(*mut Display, *mut XErrorEvent) -> c_int =
        unsafe { std::mem::transmute(previous) };
    // SAFETY: forwarding the same arguments Xlib gave us.
    unsafe { previous(dpy, event) }
}

/// X errors of the requests made while this lives are caught instead of reported to the
/// program. End every trapped sequence with a round trip before reading [`Trap::error`].
pub struct Trap {
    x: &'static Xlib,
    previous: Handler,
    _lock: MutexGuard<'static, ()>,
}

impl Trap {
    /// # Safety
    /// `dpy` is an open display.
    pub unsafe fn new(x: &'static Xlib, dpy: *mut Display) -> Trap {
        let guard = lock(&TRAP_LOCK);
        TRAP_DISPLAY.store(dpy as usize, Ordering::SeqCst);
        // SAFETY: dpy is open (caller contract); XNextRequest only reads it.
        let serial: c_ulong = unsafe { (x.XNextRequest)(dpy) };
        TRAP_SERIAL.store(serial as usize, Ordering::SeqCst);
        TRAP_ERROR.store(0, Ordering::SeqCst);
        // SAFETY: installs a plain function as the process's X error handler; restored by
        // Drop (the lock keeps other softgl threads from interleaving).
        let previous = unsafe { (x.XSetErrorHandler)(Some(trap_handler)) };
        PREVIOUS.store(previous.map_or(0, |f| f as usize), Ordering::SeqCst);
        Trap {
            x,
            previous,
            _lock: guard,
        }
    }

    /// The X error code caught so far (0: none).
    pub fn error(&self) -> u8 {
        TRAP_ERROR.load(Ordering::SeqCst)
    }
}

impl Drop for Trap {
    fn drop(&mut self) {
        // SAFETY: restores the handler that was installed before the trap.
        unsafe { (self.x.XSetErrorHandler)(self.previous) };
        TRAP_DISPLAY.store(0, Ordering::SeqCst);
        PREVIOUS.store(0, Ordering::SeqCst);
    }
}

/// Size and depth of a drawable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Geometry {
    pub width: u32,
    pub height: u32,
    pub depth: u32,
}

/// XGetGeometry of `drawable`, trapped: None when the XID is not a drawable.
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn geometry(x: &'static Xlib, dpy: *mut Display, drawable: c_ulong) -> Option<Geometry> {
    if drawable == 0 {
        return None;
    }
    // SAFETY: dpy is open (caller contract).
    let trap = unsafe { Trap::new(x, dpy) };
    // SAFETY: as above; `geometry_untrapped` is a round trip.
    let g = unsafe { geometry_untrapped(x, dpy, drawable) };
    if trap.error() != 0 {
        None
    } else {
        g
    }
}

/// XGetGeometry without a trap of its own (call inside one).
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn geometry_untrapped(
    x: &Xlib,
    dpy: *mut Display,
    drawable: c_ulong,
) -> Option<Geometry> {
    let (mut root, mut px, mut py) = (0, 0, 0);
    let (mut w, mut h, mut border, mut depth) = (0, 0, 0, 0);
    // SAFETY: dpy is open; all out-pointers are locals.
    let ok = unsafe {
        (x.XGetGeometry)(
            dpy,
            drawable,
            &mut root,
            &mut px,
            &mut py,
            &mut w,
            &mut h,
            &mut border,
            &mut depth,
        )
    };
    (ok != 0 && w > 0 && h > 0).then_some(Geometry {
        width: w,
        height: h,
        depth,
    })
}

/// The Xlib-allocated XVisualInfo of visual `id` on `screen` (freed by the program with
/// XFree), or NULL.
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn visual_info(
    x: &Xlib,
    dpy: *mut Display,
    screen: c_int,
    id: c_ulong,
) -> *mut x11_dl::xlib::XVisualInfo {
    // SAFETY: a zeroed XVisualInfo is a valid template (plain integers and a pointer).
    let mut template: x11_dl::xlib::XVisualInfo = unsafe { std::mem::zeroed() };
    template.visualid = id;
    template.screen = screen;
    let mut count = 0;
    // SAFETY: dpy is open; template and count are locals.
    let info = unsafe {
        (x.XGetVisualInfo)(
            dpy,
            x11_dl::xlib::VisualIDMask | x11_dl::xlib::VisualScreenMask,
            &mut template,
            &mut count,
        )
    };
    if count < 1 {
        return null_mut();
    }
    info
}
