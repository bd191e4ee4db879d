//! GLX 1.4 over Xlib: softgl renders in its own memory and shows frames with XPutImage,
//! as Mesa's Xlib / swrast drivers do, so it works with any X server (Xvfb included) and
//! needs no GLX extension on the server ("direct rendering": glXIsDirect is True).
//!
//! - [`config`]: FBConfigs and visuals, made from the screen's TrueColor visuals.
//! - [`context`]: contexts, binding to drawables, presenting (XPutImage), swap.
//! - [`xlib`]: libX11 loaded at run time, the displays seen, the X error trap.
//!
//! Every entry point here follows the C boundary rules of the GL ones: a panic is caught
//! (never unwinds into C); a NULL display, an unknown context or FBConfig pointer, or an
//! XID that is not a drawable makes the call fail the documented way (False / NULL /
//! an error code) instead of crashing or reaching the program's X error handler. With
//! `SOFTGL_DEBUG=1` each such failure is explained on stderr.
//!
//! Extensions advertised: GLX_ARB_create_context (+ _profile: only compatibility
//! profiles of GL <= 1.5 can be made), GLX_ARB_get_proc_address, GLX_ARB_multisample
//! (GLX 1.4's GLX_SAMPLE_BUFFERS and GLX_SAMPLES, by their ARB names as Mesa lists them),
//! GLX_EXT_swap_control, GLX_MESA_swap_control. Swap intervals are recorded, not honoured (no vertical sync
//! exists for XPutImage). glXMakeContextCurrent accepts a read drawable other than the
//! draw drawable but reads come from the draw buffers, so GLX_SGI_make_current_read is not
//! advertised. Pbuffers and glXUseXFont are not provided (the calls exist and fail).

pub mod config;
pub mod consts;
pub mod context;
pub mod shm;
pub mod types;
pub mod xlib;

use config::Config;
use consts::*;
use context::GlxContext;
use softgl::types::GLubyte;
use softgl::winsys::own_symbol;
use std::ffi::{c_char, c_int, c_uint, c_ulong, c_void, CStr};
use types::*;
use x11_dl::xlib::Xlib;

/// GLX version softgl implements.
const VERSION: (c_int, c_int) = (1, 4);
const VENDOR: &CStr = c"softgl";
const VERSION_STRING: &CStr = c"1.4 softgl";
const EXTENSIONS: &CStr = c"GLX_ARB_create_context GLX_ARB_create_context_profile \
GLX_ARB_get_proc_address GLX_ARB_multisample GLX_EXT_swap_control GLX_MESA_swap_control ";
/// The newest GL version softgl's contexts provide (glXCreateContextAttribsARB refuses more).
const MAX_GL_VERSION: (c_int, c_int) = (1, 5);

const FALSE: Bool = 0;
const TRUE: Bool = 1;

/// The boundary guard (`softgl::abi::guard`): runs `f`, returning `default` if it
/// panicked.
fn guard<R>(name: &str, default: R, f: impl FnOnce() -> R) -> R {
    softgl::abi::guard(name, f, || default)
}

/// Xlib, when `dpy` is not NULL and libX11 is loaded.
fn xlib_for(name: &str, dpy: *mut Display) -> Option<&'static Xlib> {
    if dpy.is_null() {
        xlib::note(name, "NULL display");
        return None;
    }
    xlib::xlib()
}

/// Writes `v` through `p` if it is not NULL.
///
/// # Safety
/// `p` is NULL or points to a writable `T`.
unsafe fn write<T>(p: *mut T, v: T) {
    if !p.is_null() {
        // SAFETY: non-NULL and writable (caller contract).
        unsafe { p.write_unaligned(v) };
    }
}

/// A malloc'ed array (freed by the program with XFree, which is free) of `configs`.
fn config_array(configs: &[&'static Config], count: *mut c_int) -> *mut GLXFBConfig {
    // SAFETY: count is NULL or writable (the caller's contract of the GLX function).
    unsafe { write(count, configs.len() as c_int) };
    if configs.is_empty() {
        return std::ptr::null_mut();
    }
    // SAFETY: malloc of a non-zero size; the result is checked before use.
    let array = unsafe { libc::malloc(std::mem::size_of_val(configs)) } as *mut GLXFBConfig;
    if array.is_null() {
        // SAFETY: as above.
        unsafe { write(count, 0) };
        return array;
    }
    for (i, c) in configs.iter().enumerate() {
        // SAFETY: the array has room for configs.len() pointers.
        unsafe { array.add(i).write(*c as *const Config as GLXFBConfig) };
    }
    array
}

// ---- GLX 1.0 ---------------------------------------------------------------------------

/// # Safety
/// `dpy` is NULL or an open display; the out-pointers are NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn glXQueryExtension(
    dpy: *mut Display,
    errorBase: *mut c_int,
    eventBase: *mut c_int,
) -> Bool {
    guard("glXQueryExtension", FALSE, || {
        let Some(x) = xlib_for("glXQueryExtension", dpy) else {
            return FALSE;
        };
        let (mut opcode, mut event, mut error) = (0, 0, 0);
        // SAFETY: dpy is open (caller contract); the out-pointers are locals.
        let present = unsafe {
            (x.XQueryExtension)(dpy, c"GLX".as_ptr(), &mut opcode, &mut event, &mut error)
        };
        if present == 0 {
            (event, error) = (0, 0);
        }
        // SAFETY: caller contract.
        unsafe {
            write(errorBase, error);
            write(eventBase, event);
        }
        // softgl needs no GLX on the server (it shows frames with XPutImage), like
        // Mesa's Xlib driver, so GLX is available on every display.
        TRUE
    })
}

/// # Safety
/// `dpy` is NULL or an open display; the out-pointers are NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn glXQueryVersion(
    dpy: *mut Display,
    major: *mut c_int,
    minor: *mut c_int,
) -> Bool {
    guard("glXQueryVersion", FALSE, || {
        if dpy.is_null() {
            return FALSE;
        }
        // SAFETY: caller contract.
        unsafe {
            write(major, VERSION.0);
            write(minor, VERSION.1);
        }
        TRUE
    })
}

/// # Safety
/// `dpy` is NULL or an open display; `attribList` is NULL or a None-terminated list.
#[no_mangle]
pub unsafe extern "C" fn glXChooseVisual(
    dpy: *mut Display,
    screen: c_int,
    attribList: *mut c_int,
) -> *mut XVisualInfo {
    guard("glXChooseVisual", std::ptr::null_mut(), || {
        let Some(x) = xlib_for("glXChooseVisual", dpy) else {
            return std::ptr::null_mut();
        };
        // SAFETY: caller contract.
        let list = unsafe { config::read_list(attribList, false) };
        // SAFETY: dpy is open.
        let configs = unsafe { config::configs(x, dpy, screen) };
        let Some(chosen) = config::choose_visual(&configs, &list) else {
            xlib::note("glXChooseVisual", "no visual matches the attributes");
            return std::ptr::null_mut();
        };
        // SAFETY: dpy is open.
        let info = unsafe { xlib::visual_info(x, dpy, screen, chosen.visual_id) };
        config::remember_visual(info, chosen);
        info
    })
}

/// # Safety
/// `dpy` is NULL or an open display; `visual` is NULL or a readable XVisualInfo;
/// `value` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn glXGetConfig(
    dpy: *mut Display,
    visual: *mut XVisualInfo,
    attrib: c_int,
    value: *mut c_int,
) -> c_int {
    guard("glXGetConfig", GLX_BAD_VISUAL, || {
        let Some(x) = xlib_for("glXGetConfig", dpy) else {
            return GLX_NO_EXTENSION;
        };
        // SAFETY: caller contract.
        let Some(config) = (unsafe { config::for_visual(x, dpy, visual) }) else {
            if attrib == GLX_USE_GL && !visual.is_null() {
                // SAFETY: caller contract.
                unsafe { write(value, 0) };
                return 0;
            }
            return GLX_BAD_VISUAL;
        };
        match config.attribute(attrib) {
            Some(v) => {
                // SAFETY: caller contract.
                unsafe { write(value, v) };
                0
            }
            None => GLX_BAD_ATTRIBUTE,
        }
    })
}

/// # Safety
/// `dpy` is NULL or an open display; `vis` is NULL or a readable XVisualInfo.
#[no_mangle]
pub unsafe extern "C" fn glXCreateContext(
    dpy: *mut Display,
    vis: *mut XVisualInfo,
    shareList: GLXContext,
    direct: Bool,
) -> GLXContext {
    let _ = (shareList, direct); // softgl shares nothing between contexts (no objects yet)
    guard("glXCreateContext", std::ptr::null_mut(), || {
        let Some(x) = xlib_for("glXCreateContext", dpy) else {
            return std::ptr::null_mut();
        };
        // SAFETY: caller contract.
        match unsafe { config::for_visual(x, dpy, vis) } {
            Some(config) => context::create(config, GLX_RGBA_TYPE, false),
            None => {
                xlib::note(
                    "glXCreateContext",
                    "not a visual softgl renders to (BadValue)",
                );
                std::ptr::null_mut()
            }
        }
    })
}

// Handles are looked up in the live list before any use, so any pointer is safe.
#[allow(clippy::not_unsafe_ptr_arg_deref)]
#[no_mangle]
pub extern "C" fn glXDestroyContext(dpy: *mut Display, ctx: GLXContext) {
    guard("glXDestroyContext", (), || {
        if dpy.is_null() {
            return;
        }
        context::destroy(ctx)
    })
}

/// # Safety
/// `dpy` is NULL or an open display.
#[no_mangle]
pub unsafe extern "C" fn glXMakeCurrent(
    dpy: *mut Display,
    drawable: GLXDrawable,
    ctx: GLXContext,
) -> Bool {
    // SAFETY: forwarded caller contract.
    unsafe { glXMakeContextCurrent(dpy, drawable, drawable, ctx) }
}

/// # Safety
/// `dpy` is NULL or an open display.
#[no_mangle]
pub unsafe extern "C" fn glXCopyContext(
    dpy: *mut Display,
    src: GLXContext,
    dst: GLXContext,
    mask: c_ulong,
) {
    let _ = mask;
    guard("glXCopyContext", (), || {
        if dpy.is_null() || !context::is_valid(src) || !context::is_valid(dst) {
            xlib::note("glXCopyContext", "bad context (GLXBadContext)");
            return;
        }
        if !context::copy_state(src, dst) {
            xlib::note(
                "glXCopyContext",
                "destination is current or is the source (BadAccess / BadMatch)",
            );
        }
    })
}

/// # Safety
/// `dpy` is NULL or an open display.
#[no_mangle]
pub unsafe extern "C" fn glXSwapBuffers(dpy: *mut Display, drawable: GLXDrawable) {
    guard("glXSwapBuffers", (), || {
        if xlib_for("glXSwapBuffers", dpy).is_none() {
            return;
        }
        if !context::swap(dpy, drawable) {
            xlib::note("glXSwapBuffers", "no context is bound to the drawable");
        }
    })
}

/// # Safety
/// `dpy` is NULL or an open display; `visual` is NULL or a readable XVisualInfo.
#[no_mangle]
pub unsafe extern "C" fn glXCreateGLXPixmap(
    dpy: *mut Display,
    visual: *mut XVisualInfo,
    pixmap: Pixmap,
) -> GLXPixmap {
    guard("glXCreateGLXPixmap", 0, || {
        let Some(x) = xlib_for("glXCreateGLXPixmap", dpy) else {
            return 0;
        };
        // SAFETY: caller contract.
        let Some(config) = (unsafe { config::for_visual(x, dpy, visual) }) else {
            return 0;
        };
        // SAFETY: dpy is open.
        unsafe { record_drawable(x, dpy, config, pixmap, true) }
    })
}

/// Records a drawable made by glXCreateWindow / glXCreatePixmap; its XID stands for it
/// (as in Mesa's Xlib driver). 0 when the XID is not a drawable.
///
/// # Safety
/// `dpy` is an open display.
unsafe fn record_drawable(
    x: &'static Xlib,
    dpy: *mut Display,
    config: &'static Config,
    xid: XID,
    pixmap: bool,
) -> XID {
    // SAFETY: dpy is open (caller contract).
    unsafe { xlib::register(x, dpy) };
    // SAFETY: dpy is open.
    if unsafe { xlib::geometry(x, dpy, xid) }.is_none() {
        xlib::note(
            "glXCreateWindow/Pixmap",
            "not a drawable (BadWindow / BadPixmap)",
        );
        return 0;
    }
    let mut drawables = xlib::lock(&context::DRAWABLES);
    drawables.retain(|d| !(d.display == dpy as usize && d.xid == xid));
    drawables.push(context::DrawableRecord {
        display: dpy as usize,
        xid,
        pixmap,
        config,
    });
    xid
}

fn forget_drawable(dpy: *mut Display, xid: XID) {
    xlib::lock(&context::DRAWABLES).retain(|d| !(d.display == dpy as usize && d.xid == xid));
}

#[no_mangle]
pub extern "C" fn glXDestroyGLXPixmap(dpy: *mut Display, pixmap: GLXPixmap) {
    guard("glXDestroyGLXPixmap", (), || forget_drawable(dpy, pixmap))
}

// Handles are looked up in the live list before any use, so any pointer is safe.
#[allow(clippy::not_unsafe_ptr_arg_deref)]
#[no_mangle]
pub extern "C" fn glXIsDirect(dpy: *mut Display, ctx: GLXContext) -> Bool {
    guard("glXIsDirect", FALSE, || {
        if !dpy.is_null() && context::is_valid(ctx) {
            TRUE
        } else {
            FALSE
        }
    })
}

#[no_mangle]
pub extern "C" fn glXGetCurrentContext() -> GLXContext {
    guard("glXGetCurrentContext", std::ptr::null_mut(), || {
        context::current().0 as GLXContext
    })
}

#[no_mangle]
pub extern "C" fn glXGetCurrentDrawable() -> GLXDrawable {
    guard("glXGetCurrentDrawable", 0, || context::current().2)
}

#[no_mangle]
pub extern "C" fn glXWaitGL() {
    guard("glXWaitGL", (), context::wait_gl)
}

#[no_mangle]
pub extern "C" fn glXWaitX() {
    guard("glXWaitX", (), || {
        let dpy = context::current().1 as *mut Display;
        if let Some(x) = xlib_for("glXWaitX", dpy) {
            // SAFETY: the current display is open while a context is current on it.
            unsafe { (x.XSync)(dpy, FALSE) };
        }
    })
}

#[no_mangle]
pub extern "C" fn glXUseXFont(font: Font, first: c_int, count: c_int, list: c_int) {
    let _ = (font, first, count, list);
    xlib::note("glXUseXFont", "not supported by softgl (no display lists)");
}

// ---- GLX 1.1 ---------------------------------------------------------------------------

#[no_mangle]
pub extern "C" fn glXQueryExtensionsString(dpy: *mut Display, screen: c_int) -> *const c_char {
    let _ = screen;
    if dpy.is_null() {
        return std::ptr::null();
    }
    EXTENSIONS.as_ptr()
}

fn server_string(name: c_int) -> *const c_char {
    match name {
        GLX_VENDOR => VENDOR.as_ptr(),
        GLX_VERSION => VERSION_STRING.as_ptr(),
        GLX_EXTENSIONS => EXTENSIONS.as_ptr(),
        _ => std::ptr::null(),
    }
}

#[no_mangle]
pub extern "C" fn glXQueryServerString(
    dpy: *mut Display,
    screen: c_int,
    name: c_int,
) -> *const c_char {
    let _ = screen;
    if dpy.is_null() {
        return std::ptr::null();
    }
    server_string(name)
}

#[no_mangle]
pub extern "C" fn glXGetClientString(dpy: *mut Display, name: c_int) -> *const c_char {
    let _ = dpy; // the client strings do not depend on the display
    server_string(name)
}

// ---- GLX 1.2 ---------------------------------------------------------------------------

#[no_mangle]
pub extern "C" fn glXGetCurrentDisplay() -> *mut Display {
    guard("glXGetCurrentDisplay", std::ptr::null_mut(), || {
        context::current().1 as *mut Display
    })
}

// ---- GLX 1.3 ---------------------------------------------------------------------------

/// # Safety
/// `dpy` is NULL or an open display; `attribList` is NULL or a None-terminated list of
/// pairs; `nitems` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn glXChooseFBConfig(
    dpy: *mut Display,
    screen: c_int,
    attribList: *const c_int,
    nitems: *mut c_int,
) -> *mut GLXFBConfig {
    guard("glXChooseFBConfig", std::ptr::null_mut(), || {
        // SAFETY: caller contract.
        unsafe { write(nitems, 0) };
        let Some(x) = xlib_for("glXChooseFBConfig", dpy) else {
            return std::ptr::null_mut();
        };
        // SAFETY: caller contract.
        let list = unsafe { config::read_list(attribList, true) };
        // SAFETY: dpy is open.
        let configs = unsafe { config::configs(x, dpy, screen) };
        match config::choose_fbconfig(&configs, &list) {
            Some(chosen) => config_array(&chosen, nitems),
            None => {
                xlib::note("glXChooseFBConfig", "unknown attribute (BadAttribute)");
                std::ptr::null_mut()
            }
        }
    })
}

/// # Safety
/// `dpy` is NULL or an open display; `nelements` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn glXGetFBConfigs(
    dpy: *mut Display,
    screen: c_int,
    nelements: *mut c_int,
) -> *mut GLXFBConfig {
    guard("glXGetFBConfigs", std::ptr::null_mut(), || {
        // SAFETY: caller contract.
        unsafe { write(nelements, 0) };
        let Some(x) = xlib_for("glXGetFBConfigs", dpy) else {
            return std::ptr::null_mut();
        };
        // SAFETY: dpy is open.
        let configs = unsafe { config::configs(x, dpy, screen) };
        config_array(&configs, nelements)
    })
}

/// # Safety
/// `value` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn glXGetFBConfigAttrib(
    dpy: *mut Display,
    config: GLXFBConfig,
    attribute: c_int,
    value: *mut c_int,
) -> c_int {
    /// Mesa's answer for a config that is not one (the GLXBadFBConfig error code).
    const BAD_FBCONFIG: c_int = 9;
    guard("glXGetFBConfigAttrib", BAD_FBCONFIG, || {
        if dpy.is_null() {
            return GLX_NO_EXTENSION;
        }
        let Some(config) = config::from_ptr(config) else {
            return BAD_FBCONFIG;
        };
        match config.attribute(attribute) {
            Some(v) => {
                // SAFETY: caller contract.
                unsafe { write(value, v) };
                0
            }
            None => GLX_BAD_ATTRIBUTE,
        }
    })
}

/// # Safety
/// `dpy` is NULL or an open display.
#[no_mangle]
pub unsafe extern "C" fn glXGetVisualFromFBConfig(
    dpy: *mut Display,
    config: GLXFBConfig,
) -> *mut XVisualInfo {
    guard("glXGetVisualFromFBConfig", std::ptr::null_mut(), || {
        let Some(x) = xlib_for("glXGetVisualFromFBConfig", dpy) else {
            return std::ptr::null_mut();
        };
        let Some(config) = config::from_ptr(config) else {
            return std::ptr::null_mut();
        };
        // SAFETY: dpy is open.
        let info = unsafe { xlib::visual_info(x, dpy, config.screen, config.visual_id) };
        config::remember_visual(info, config);
        info
    })
}

/// # Safety
/// `dpy` is NULL or an open display; `attribList` is ignored (no window attributes).
#[no_mangle]
pub unsafe extern "C" fn glXCreateWindow(
    dpy: *mut Display,
    config: GLXFBConfig,
    win: Window,
    attribList: *const c_int,
) -> GLXWindow {
    let _ = attribList;
    guard("glXCreateWindow", 0, || {
        let Some(x) = xlib_for("glXCreateWindow", dpy) else {
            return 0;
        };
        let Some(config) = config::from_ptr(config) else {
            return 0;
        };
        // SAFETY: dpy is open.
        unsafe { record_drawable(x, dpy, config, win, false) }
    })
}

#[no_mangle]
pub extern "C" fn glXDestroyWindow(dpy: *mut Display, window: GLXWindow) {
    guard("glXDestroyWindow", (), || forget_drawable(dpy, window))
}

/// # Safety
/// `dpy` is NULL or an open display; `attribList` is ignored (none are defined).
#[no_mangle]
pub unsafe extern "C" fn glXCreatePixmap(
    dpy: *mut Display,
    config: GLXFBConfig,
    pixmap: Pixmap,
    attribList: *const c_int,
) -> GLXPixmap {
    let _ = attribList;
    guard("glXCreatePixmap", 0, || {
        let Some(x) = xlib_for("glXCreatePixmap", dpy) else {
            return 0;
        };
        let Some(config) = config::from_ptr(config) else {
            return 0;
        };
        // SAFETY: dpy is open.
        unsafe { record_drawable(x, dpy, config, pixmap, true) }
    })
}

#[no_mangle]
pub extern "C" fn glXDestroyPixmap(dpy: *mut Display, pixmap: GLXPixmap) {
    guard("glXDestroyPixmap", (), || forget_drawable(dpy, pixmap))
}

/// Pbuffers are not provided (no config has GLX_PBUFFER_BIT): always None.
#[no_mangle]
pub extern "C" fn glXCreatePbuffer(
    dpy: *mut Display,
    config: GLXFBConfig,
    attribList: *const c_int,
) -> GLXPbuffer {
    let _ = (dpy, config, attribList);
    xlib::note("glXCreatePbuffer", "pbuffers are not supported (BadMatch)");
    0
}

#[no_mangle]
pub extern "C" fn glXDestroyPbuffer(dpy: *mut Display, pbuf: GLXPbuffer) {
    let _ = (dpy, pbuf);
}

/// # Safety
/// `dpy` is NULL or an open display; `value` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn glXQueryDrawable(
    dpy: *mut Display,
    draw: GLXDrawable,
    attribute: c_int,
    value: *mut c_uint,
) {
    guard("glXQueryDrawable", (), || {
        let Some(x) = xlib_for("glXQueryDrawable", dpy) else {
            return;
        };
        let record_config = xlib::lock(&context::DRAWABLES)
            .iter()
            .find(|d| d.display == dpy as usize && d.xid == draw)
            .map(|d| d.config);
        let answer = match attribute {
            GLX_WIDTH | GLX_HEIGHT => {
                // SAFETY: dpy is open.
                let g = unsafe { xlib::geometry(x, dpy, draw) };
                g.map(|g| {
                    if attribute == GLX_WIDTH {
                        g.width
                    } else {
                        g.height
                    }
                })
            }
            GLX_PRESERVED_CONTENTS | GLX_LARGEST_PBUFFER => Some(0),
            GLX_FBCONFIG_ID => {
                let current = context::current();
                let from_context = (current.2 == draw)
                    .then(|| context::with_live(current.0 as *mut GlxContext, |c| c.config))
                    .flatten();
                record_config.or(from_context).map(|c| c.id as c_uint)
            }
            GLX_SWAP_INTERVAL_EXT => Some(context::current_surface(draw).map_or(1, |s| {
                s.swap_interval.load(std::sync::atomic::Ordering::Relaxed)
            }) as c_uint),
            GLX_MAX_SWAP_INTERVAL_EXT => Some(1),
            _ => None,
        };
        match answer {
            // SAFETY: caller contract.
            Some(v) => unsafe { write(value, v) },
            None => xlib::note("glXQueryDrawable", "bad drawable or attribute"),
        }
    })
}

/// # Safety
/// `dpy` is NULL or an open display.
#[no_mangle]
pub unsafe extern "C" fn glXCreateNewContext(
    dpy: *mut Display,
    config: GLXFBConfig,
    renderType: c_int,
    shareList: GLXContext,
    direct: Bool,
) -> GLXContext {
    let _ = (shareList, direct);
    guard("glXCreateNewContext", std::ptr::null_mut(), || {
        if dpy.is_null() || renderType != GLX_RGBA_TYPE {
            xlib::note(
                "glXCreateNewContext",
                "only GLX_RGBA_TYPE contexts (BadValue)",
            );
            return std::ptr::null_mut();
        }
        match config::from_ptr(config) {
            Some(config) => context::create(config, renderType, false),
            None => std::ptr::null_mut(),
        }
    })
}

/// # Safety
/// `dpy` is NULL or an open display.
#[no_mangle]
pub unsafe extern "C" fn glXMakeContextCurrent(
    dpy: *mut Display,
    draw: GLXDrawable,
    read: GLXDrawable,
    ctx: GLXContext,
) -> Bool {
    guard("glXMakeContextCurrent", FALSE, || {
        let Some(x) = xlib_for("glXMakeCurrent", dpy) else {
            return FALSE;
        };
        if ctx.is_null() {
            if draw != 0 || read != 0 {
                xlib::note("glXMakeCurrent", "NULL context with a drawable (BadMatch)");
                return FALSE;
            }
            context::release_current();
            return TRUE;
        }
        // SAFETY: dpy is open (caller contract).
        match unsafe { context::make_current(x, dpy, draw, read, ctx) } {
            Ok(()) => TRUE,
            Err(context::BindError::ThreadExiting) => FALSE,
            Err(e) => {
                xlib::note("glXMakeCurrent", &format!("{e:?}"));
                FALSE
            }
        }
    })
}

#[no_mangle]
pub extern "C" fn glXGetCurrentReadDrawable() -> GLXDrawable {
    guard("glXGetCurrentReadDrawable", 0, || context::current().3)
}

/// # Safety
/// `value` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn glXQueryContext(
    dpy: *mut Display,
    ctx: GLXContext,
    attribute: c_int,
    value: *mut c_int,
) -> c_int {
    guard("glXQueryContext", GLX_BAD_CONTEXT, || {
        if dpy.is_null() {
            return GLX_NO_EXTENSION;
        }
        let answer = context::with_live(ctx, |c| match attribute {
            GLX_FBCONFIG_ID => Some(c.config.id),
            GLX_RENDER_TYPE => Some(c.render_type),
            GLX_SCREEN => Some(c.config.screen),
            _ => None,
        });
        match answer {
            None => GLX_BAD_CONTEXT,
            Some(None) => GLX_BAD_ATTRIBUTE,
            Some(Some(v)) => {
                // SAFETY: caller contract.
                unsafe { write(value, v) };
                0
            }
        }
    })
}

#[no_mangle]
pub extern "C" fn glXSelectEvent(dpy: *mut Display, drawable: GLXDrawable, mask: c_ulong) {
    let _ = (dpy, drawable, mask); // no GLX events (pbuffer clobbers) are ever sent
}

/// # Safety
/// `mask` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn glXGetSelectedEvent(
    dpy: *mut Display,
    drawable: GLXDrawable,
    mask: *mut c_ulong,
) {
    let _ = (dpy, drawable);
    // SAFETY: caller contract.
    unsafe { write(mask, 0) };
}

// ---- GLX 1.4 and GLX_ARB_get_proc_address ----------------------------------------------

/// # Safety
/// `procName` is NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glXGetProcAddress(procName: *const GLubyte) -> __GLXextFuncPtr {
    guard("glXGetProcAddress", None, || {
        if procName.is_null() {
            return None;
        }
        // SAFETY: non-NULL and NUL-terminated (caller contract).
        let name = unsafe { CStr::from_ptr(procName.cast()) };
        let anchor = glXGetProcAddress as *const c_void;
        // SAFETY: the anchor is this library's own function.
        let symbol = unsafe { own_symbol(anchor, name, &["gl"]) };
        // SAFETY: the symbol is one of this library's exported functions (or NULL, which
        // maps to None through the Option niche).
        unsafe { std::mem::transmute::<*const c_void, __GLXextFuncPtr>(symbol) }
    })
}

/// # Safety
/// `procName` is NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glXGetProcAddressARB(procName: *const GLubyte) -> __GLXextFuncPtr {
    // SAFETY: forwarded caller contract.
    unsafe { glXGetProcAddress(procName) }
}

// ---- GLX_ARB_create_context(_profile) --------------------------------------------------

/// # Safety
/// `dpy` is NULL or an open display; `attrib_list` is NULL or a None-terminated list of
/// pairs.
#[no_mangle]
pub unsafe extern "C" fn glXCreateContextAttribsARB(
    dpy: *mut Display,
    config: GLXFBConfig,
    share_context: GLXContext,
    direct: Bool,
    attrib_list: *const c_int,
) -> GLXContext {
    let _ = (share_context, direct);
    guard("glXCreateContextAttribsARB", std::ptr::null_mut(), || {
        if dpy.is_null() {
            return std::ptr::null_mut();
        }
        let Some(config) = config::from_ptr(config) else {
            xlib::note(
                "glXCreateContextAttribsARB",
                "bad FBConfig (GLXBadFBConfig)",
            );
            return std::ptr::null_mut();
        };
        // SAFETY: caller contract.
        let list = unsafe { config::read_list(attrib_list, true) };
        let mut version = (1, 0);
        let mut profile = GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB;
        let mut render_type = GLX_RGBA_TYPE;
        let mut debug = false;
        for (name, value) in list {
            match name {
                GLX_CONTEXT_MAJOR_VERSION_ARB => version.0 = value,
                GLX_CONTEXT_MINOR_VERSION_ARB => version.1 = value,
                GLX_CONTEXT_FLAGS_ARB
                    if value
                        & !(GLX_CONTEXT_DEBUG_BIT_ARB | GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB)
                        == 0 =>
                {
                    debug = value & GLX_CONTEXT_DEBUG_BIT_ARB != 0;
                }
                GLX_CONTEXT_PROFILE_MASK_ARB => profile = value,
                GLX_RENDER_TYPE => render_type = value,
                _ => {
                    xlib::note(
                        "glXCreateContextAttribsARB",
                        &format!("unknown attribute 0x{name:X} (BadValue)"),
                    );
                    return std::ptr::null_mut();
                }
            }
        }
        // GLX_ARB_create_context_profile: the profile mask is ignored below GL 3.2; one
        // bit exactly otherwise.
        let core = version >= (3, 2) && profile & GLX_CONTEXT_CORE_PROFILE_BIT_ARB != 0;
        let bad_profile = profile
            & !(GLX_CONTEXT_CORE_PROFILE_BIT_ARB | GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB)
            != 0;
        if version.0 < 1 || version.1 < 0 || version > MAX_GL_VERSION || core || bad_profile {
            xlib::note(
                "glXCreateContextAttribsARB",
                &format!("GL {}.{} profile mask {profile:#x}: softgl provides GL 1.5 compatibility contexts only", version.0, version.1),
            );
            return std::ptr::null_mut();
        }
        if render_type != GLX_RGBA_TYPE {
            return std::ptr::null_mut();
        }
        context::create(config, render_type, debug)
    })
}

// ---- GLX_EXT_swap_control / GLX_MESA_swap_control --------------------------------------

#[no_mangle]
pub extern "C" fn glXSwapIntervalEXT(dpy: *mut Display, drawable: GLXDrawable, interval: c_int) {
    guard("glXSwapIntervalEXT", (), || {
        let _ = dpy;
        if let Some(s) = context::current_surface(drawable) {
            s.swap_interval
                .store(interval.max(0), std::sync::atomic::Ordering::Relaxed);
        }
    })
}

#[no_mangle]
pub extern "C" fn glXSwapIntervalMESA(interval: c_uint) -> c_int {
    guard("glXSwapIntervalMESA", GLX_BAD_CONTEXT, || {
        let (_, _, draw, _) = context::current();
        match context::current_surface(draw) {
            Some(s) => {
                s.swap_interval.store(
                    interval.min(i32::MAX as c_uint) as c_int,
                    std::sync::atomic::Ordering::Relaxed,
                );
                0
            }
            None => GLX_BAD_CONTEXT,
        }
    })
}

#[no_mangle]
pub extern "C" fn glXGetSwapIntervalMESA() -> c_int {
    guard("glXGetSwapIntervalMESA", 0, || {
        let (_, _, draw, _) = context::current();
        context::current_surface(draw).map_or(0, |s| {
            s.swap_interval.load(std::sync::atomic::Ordering::Relaxed)
        })
    })
}
