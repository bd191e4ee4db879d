//! The X11 platform (EGL_KHR_platform_x11 / EGL_EXT_platform_x11): an EGLDisplay for each
//! X display and screen, configs made from that screen's TrueColor visuals, and window
//! surfaces presented by the GLX code of softgl's libGL (`softgl_gl::glx`: MIT-SHM, else
//! XPutImage, through its X error trap), not by a second presenter.
//!
//! libglvnd's `eglGetDisplay(Display *)` finds this platform by itself (it recognises an
//! Xlib display when a vendor names EGL_KHR_platform_x11 among its platform extensions),
//! so the vendor needs no `findNativeDisplayPlatform`.

use crate::config::{self, Config, X11Visual};
use crate::consts::*;
use crate::objects::{lock, Display, DisplayState};
use softgl_gl::glx::xlib::{self as glx_xlib, DisplayId, Geometry, Trap};
use std::ffi::{c_int, c_ulong, c_void};
use std::sync::{Mutex, MutexGuard};
use x11_dl::xlib::{self, Xlib};

/// The X connection behind an X11 EGLDisplay.
#[derive(Clone, Copy, Debug)]
pub struct Native {
    /// The `Display *`.
    pub address: usize,
    pub id: DisplayId,
    pub screen: c_int,
}

impl Native {
    pub fn dpy(&self) -> *mut xlib::Display {
        self.address as *mut xlib::Display
    }

    /// Whether the X display is still open (softgl's close hook forgets closed ones).
    pub fn is_open(&self) -> bool {
        glx_xlib::is_open(self.id)
    }
}

/// Every X11 EGLDisplay made (they live as long as the process, as EGLDisplays do).
static DISPLAYS: Mutex<Vec<&'static Display>> = Mutex::new(Vec::new());

fn displays() -> MutexGuard<'static, Vec<&'static Display>> {
    lock(&DISPLAYS)
}

pub fn display_from_handle(handle: *mut c_void) -> Option<&'static Display> {
    displays().iter().find(|d| d.handle() == handle).copied()
}

/// The connection eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, NULL) and
/// eglGetDisplay(EGL_DEFAULT_DISPLAY) use: XOpenDisplay(NULL) ($DISPLAY), opened once and
/// kept for the life of the process, as an EGLDisplay is (opened again only if the
/// program closed it). None when there is no X server to connect to.
fn default_connection(x: &'static Xlib) -> Option<*mut xlib::Display> {
    static DEFAULT: Mutex<Option<(usize, DisplayId)>> = Mutex::new(None);
    let mut kept = lock(&DEFAULT);
    if let Some((address, id)) = *kept {
        if glx_xlib::is_open(id) {
            return Some(address as *mut xlib::Display);
        }
    }
    // SAFETY: XOpenDisplay(NULL) opens $DISPLAY; NULL when it cannot.
    let dpy = unsafe { (x.XOpenDisplay)(std::ptr::null()) };
    if dpy.is_null() {
        return None;
    }
    // SAFETY: `dpy` was just opened; registering installs softgl's close hook on it.
    let id = unsafe { glx_xlib::register(x, dpy) };
    *kept = Some((dpy as usize, id));
    Some(dpy)
}

/// eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, native, attribs): the EGLDisplay of X
/// display `native` and the screen that EGL_PLATFORM_X11_SCREEN_KHR names (default: the
/// display's default screen). For a NULL `native`, $DISPLAY's ([`default_connection`]);
/// when no server answers there, the X11 display that is not connected, whose
/// eglInitialize fails with EGL_NOT_INITIALIZED, as Mesa's (measured: Mesa 22.3 gives a
/// display there and fails eglInitialize). The same display and screen give the same
/// EGLDisplay while the X display is open.
pub fn get_display(
    native: *mut c_void,
    attribs: &[(i64, i64)],
) -> Result<&'static Display, EGLint> {
    let mut screen = None;
    for &(name, value) in attribs {
        match name {
            n if n == i64::from(EGL_PLATFORM_X11_SCREEN_KHR) => screen = Some(value),
            _ => return Err(EGL_BAD_ATTRIBUTE),
        }
    }
    let unconnected = || Display::for_platform(EGL_PLATFORM_X11_KHR);
    let Some(x) = glx_xlib::xlib() else {
        // No libX11: no display can be opened, nor was one handed over.
        return match native.is_null() {
            true => Ok(unconnected()),
            false => Err(EGL_BAD_PARAMETER),
        };
    };
    let dpy = match native.is_null() {
        true => match default_connection(x) {
            Some(dpy) => dpy,
            None => return Ok(unconnected()),
        },
        false => native.cast::<xlib::Display>(),
    };
    // SAFETY: `dpy` is an open display: the program's (EGL_KHR_platform_x11 says the
    // native display is a `Display *`), or the default connection.
    let (count, default) = unsafe { ((x.XScreenCount)(dpy), (x.XDefaultScreen)(dpy)) };
    let screen = match screen {
        None => default,
        Some(s) if (0..i64::from(count)).contains(&s) => s as c_int,
        Some(_) => return Err(EGL_BAD_ATTRIBUTE),
    };
    // SAFETY: as above; registering installs softgl's close hook on the display.
    let id = unsafe { glx_xlib::register(x, dpy) };
    let mut list = displays();
    let found = list.iter().find(|d| {
        d.x11
            .is_some_and(|n| n.id == id && n.screen == screen && n.is_open())
    });
    if let Some(d) = found {
        return Ok(d);
    }
    let display: &'static Display = Box::leak(Box::new(Display {
        platform: EGL_PLATFORM_X11_KHR,
        x11: Some(Native {
            address: dpy as usize,
            id,
            screen,
        }),
        state: Mutex::new(DisplayState::default()),
    }));
    list.push(display);
    Ok(display)
}

/// The configs of an X11 display's screen: four for each kind of TrueColor visual of
/// depth 24 or 32 with 8-bit channels (depth 24 first, the default visual's kind first
/// among equals). Err(EGL_NOT_INITIALIZED) when the X display is closed.
pub fn configs(native: &Native) -> Result<Vec<&'static Config>, EGLint> {
    let x = glx_xlib::xlib().ok_or(EGL_NOT_INITIALIZED)?;
    if !native.is_open() {
        return Err(EGL_NOT_INITIALIZED);
    }
    let dpy = native.dpy();
    // SAFETY: the display is open (checked above); a zeroed XVisualInfo is a valid
    // template (integers and a pointer).
    let mut template: xlib::XVisualInfo = unsafe { std::mem::zeroed() };
    template.screen = native.screen;
    template.class = xlib::TrueColor;
    let mut count = 0;
    // SAFETY: dpy is open; template and count are locals. The list is freed below.
    let list = unsafe {
        (x.XGetVisualInfo)(
            dpy,
            xlib::VisualScreenMask | xlib::VisualClassMask,
            &mut template,
            &mut count,
        )
    };
    let infos: Vec<(c_ulong, c_int, [c_ulong; 3])> = match list.is_null() {
        true => Vec::new(),
        false => {
            // SAFETY: XGetVisualInfo returned `count` entries.
            let slice = unsafe { std::slice::from_raw_parts(list, count.max(0) as usize) };
            let v = slice
                .iter()
                .map(|i| (i.visualid, i.depth, [i.red_mask, i.green_mask, i.blue_mask]))
                .collect();
            // SAFETY: the list came from Xlib and is freed once.
            unsafe { (x.XFree)(list.cast()) };
            v
        }
    };
    // SAFETY: dpy is open.
    let default = unsafe { (x.XVisualIDFromVisual)((x.XDefaultVisual)(dpy, native.screen)) };
    let eight_bits = |m: c_ulong| m.count_ones() == 8 && (m >> m.trailing_zeros()) == 0xFF;
    let mut kinds: Vec<X11Visual> = Vec::new();
    for (id, depth, masks) in infos {
        if !(depth == 24 || depth == 32) || !masks.iter().all(|&m| eight_bits(m)) {
            continue;
        }
        match kinds
            .iter_mut()
            .find(|k| k.depth == depth && k.masks == masks)
        {
            Some(k) => {
                k.ids.push(id);
                if id == default {
                    k.id = id;
                }
            }
            None => kinds.push(X11Visual {
                screen: native.screen,
                id,
                ids: vec![id],
                depth,
                masks,
            }),
        }
    }
    kinds.sort_by_key(|k| (k.depth, !k.ids.contains(&default)));
    let mut out = Vec::new();
    for kind in kinds {
        let first = out.len() as EGLint + 1;
        out.extend(config::x11_configs(kind, first));
    }
    Ok(out)
}

/// What eglCreateWindowSurface needs of an X window.
pub struct WindowInfo {
    pub visual: c_ulong,
    pub geometry: Geometry,
}

/// The window `window` of `native`'s display, asked of the server inside softgl's X
/// error trap: None when it is not a window (EGL_BAD_NATIVE_WINDOW), or is an InputOnly
/// one (it has no pixels to show).
pub fn window_info(x: &'static Xlib, native: &Native, window: c_ulong) -> Option<WindowInfo> {
    if window == 0 || !native.is_open() {
        return None;
    }
    let dpy = native.dpy();
    // SAFETY: the display is open; the request and its reply run inside the trap.
    let trap = unsafe { Trap::new(x, dpy) };
    // SAFETY: a zeroed XWindowAttributes is a valid out-struct (integers and pointers).
    let mut attrs: xlib::XWindowAttributes = unsafe { std::mem::zeroed() };
    // SAFETY: dpy is open; `attrs` is a local. A bad XID comes back as an error, caught.
    let ok = unsafe { (x.XGetWindowAttributes)(dpy, window, &mut attrs) };
    if ok == 0 || trap.error() != 0 || attrs.class != xlib::InputOutput || attrs.visual.is_null() {
        return None;
    }
    // SAFETY: the visual pointer Xlib just filled in belongs to the display.
    let visual = unsafe { (x.XVisualIDFromVisual)(attrs.visual) };
    Some(WindowInfo {
        visual,
        geometry: Geometry {
            width: attrs.width.max(0) as u32,
            height: attrs.height.max(0) as u32,
            depth: attrs.depth.max(0) as u32,
        },
    })
}

/// What eglCreatePixmapSurface needs of an X pixmap: its size and depth, asked of the
/// server inside softgl's X error trap. None when `pixmap` is no drawable, or is a
/// window (EGL_BAD_NATIVE_PIXMAP either way).
pub fn pixmap_geometry(x: &'static Xlib, native: &Native, pixmap: c_ulong) -> Option<Geometry> {
    if pixmap == 0 || !native.is_open() {
        return None;
    }
    let dpy = native.dpy();
    // SAFETY: the display is open; the request and its reply run inside the trap.
    let trap = unsafe { Trap::new(x, dpy) };
    // SAFETY: a zeroed XWindowAttributes is a valid out-struct (integers and pointers).
    let mut attrs: xlib::XWindowAttributes = unsafe { std::mem::zeroed() };
    // SAFETY: dpy is open; `attrs` is a local. A pixmap's XID comes back as BadWindow,
    // caught by the trap.
    let ok = unsafe { (x.XGetWindowAttributes)(dpy, pixmap, &mut attrs) };
    let window = ok != 0 && trap.error() == 0;
    drop(trap);
    if window {
        return None;
    }
    // SAFETY: dpy is open; glx's geometry traps its own errors (BadDrawable).
    unsafe { glx_xlib::geometry(x, dpy, pixmap) }
}
