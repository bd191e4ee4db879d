//! The EGL entry points libEGL dispatches to this vendor, with the errors EGL 1.5 gives
//! for each bad argument. Each one runs under [`entry`]: the error it returns is the
//! thread's last error (EGL_SUCCESS when it succeeds), a panic is caught and reported as
//! EGL_BAD_ALLOC, and `SOFTGL_DEBUG=1` prints every error with the function's name.

use crate::config::{self, Config, MAX_PBUFFER_SIZE};
use crate::consts::*;
use crate::objects::*;
use crate::{EGLConfig, EGLContext, EGLDeviceEXT, EGLDisplay, EGLSurface};
use softgl::state::Visual;
use softgl::winsys;
use std::ffi::{c_char, c_void, CStr};
use std::sync::atomic::Ordering;
use std::sync::{Arc, Mutex, MutexGuard};

/// The client extensions (eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS)).
const CLIENT_EXTENSIONS: &CStr = c"EGL_EXT_client_extensions EGL_EXT_device_base \
    EGL_EXT_device_enumeration EGL_EXT_device_query EGL_EXT_platform_base \
    EGL_EXT_platform_device EGL_EXT_platform_x11 EGL_KHR_platform_x11 \
    EGL_MESA_platform_surfaceless";
/// The platform extensions, which libEGL adds to its client extensions (and from which
/// it learns that this vendor takes X11 displays: glvnd's eglGetDisplay(Display *)).
pub const PLATFORM_EXTENSIONS: &CStr = c"EGL_EXT_platform_device EGL_EXT_platform_x11 \
    EGL_KHR_platform_x11 EGL_MESA_platform_surfaceless";
/// A display's extensions.
const DISPLAY_EXTENSIONS: &CStr = c"EGL_KHR_create_context EGL_KHR_surfaceless_context";
/// An X11 display's: eglChooseConfig also matches EGL_NATIVE_VISUAL_ID there.
const X11_DISPLAY_EXTENSIONS: &CStr = c"EGL_KHR_create_context EGL_KHR_surfaceless_context \
    EGL_MESA_x11_native_visual_id";
const VENDOR: &CStr = c"softgl";
const VERSION: &CStr = c"1.5 softgl";
const CLIENT_APIS: &CStr = c"OpenGL";
/// The device's extensions (none beyond EGL_EXT_device_query's queries).
const DEVICE_EXTENSIONS: &CStr = c"";

/// EGL_NONE as an EGLenum: eglGetDisplay's platform, and no rendering API.
const NO_PLATFORM: EGLenum = EGL_NONE as EGLenum;

/// The GL version softgl's contexts provide; eglCreateContext refuses more.
const MAX_GL_VERSION: (EGLint, EGLint) = (1, 5);

fn error_name(code: EGLint) -> &'static str {
    match code {
        EGL_NOT_INITIALIZED => "EGL_NOT_INITIALIZED",
        EGL_BAD_ACCESS => "EGL_BAD_ACCESS",
        EGL_BAD_ALLOC => "EGL_BAD_ALLOC",
        EGL_BAD_ATTRIBUTE => "EGL_BAD_ATTRIBUTE",
        EGL_BAD_CONFIG => "EGL_BAD_CONFIG",
        EGL_BAD_CONTEXT => "EGL_BAD_CONTEXT",
        EGL_BAD_DISPLAY => "EGL_BAD_DISPLAY",
        EGL_BAD_MATCH => "EGL_BAD_MATCH",
        EGL_BAD_NATIVE_PIXMAP => "EGL_BAD_NATIVE_PIXMAP",
        EGL_BAD_NATIVE_WINDOW => "EGL_BAD_NATIVE_WINDOW",
        EGL_BAD_PARAMETER => "EGL_BAD_PARAMETER",
        EGL_BAD_SURFACE => "EGL_BAD_SURFACE",
        EGL_BAD_DEVICE_EXT => "EGL_BAD_DEVICE_EXT",
        _ => "EGL error",
    }
}

fn debug_enabled() -> bool {
    static DEBUG: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *DEBUG.get_or_init(|| std::env::var("SOFTGL_DEBUG").is_ok_and(|v| !v.is_empty() && v != "0"))
}

/// Runs EGL function `name`: its result, or `fail` with the error recorded.
fn entry<R>(name: &str, fail: R, f: impl FnOnce() -> Result<R, EGLint>) -> R {
    match softgl::abi::guard(name, f, || Err(EGL_BAD_ALLOC)) {
        Ok(value) => {
            set_error(EGL_SUCCESS);
            value
        }
        Err(code) => {
            if debug_enabled() {
                eprintln!("softgl: {name}: {} (0x{code:04X})", error_name(code));
            }
            set_error(code);
            fail
        }
    }
}

/// The (name, value) pairs of an attribute list ending with EGL_NONE (NULL: none).
///
/// # Safety
/// `list` is NULL or an attribute list ending with EGL_NONE at a name position.
unsafe fn pairs<T: Copy>(list: *const T, to: impl Fn(T) -> i64) -> Vec<(i64, i64)> {
    let mut out = Vec::new();
    if list.is_null() {
        return out;
    }
    // The bound keeps a list missing its terminator from running away.
    for i in 0..1024 {
        // SAFETY: the list holds pairs up to its EGL_NONE (caller contract).
        let name = to(unsafe { list.add(2 * i).read_unaligned() });
        if name == i64::from(EGL_NONE) {
            break;
        }
        // SAFETY: as above: a name before EGL_NONE has its value.
        let value = to(unsafe { list.add(2 * i + 1).read_unaligned() });
        out.push((name, value));
    }
    out
}

/// An attribute list of EGLint pairs.
///
/// # Safety
/// As [`pairs`].
unsafe fn int_pairs(list: *const EGLint) -> Vec<(EGLint, EGLint)> {
    // SAFETY: forwarded caller contract.
    unsafe { pairs(list, i64::from) }
        .into_iter()
        .map(|(n, v)| (n as EGLint, v as EGLint))
        .collect()
}

/// Writes `value` to an out-pointer; EGL_BAD_PARAMETER for NULL.
///
/// # Safety
/// `p` is NULL or points to one writable `T`.
unsafe fn put<T>(p: *mut T, value: T) -> Result<(), EGLint> {
    if p.is_null() {
        return Err(EGL_BAD_PARAMETER);
    }
    // SAFETY: non-NULL and writable (caller contract).
    unsafe { p.write_unaligned(value) };
    Ok(())
}

/// A query writing one value: EGL function `name` answers `f`'s value in `out`.
///
/// # Safety
/// `out` is NULL (EGL_BAD_PARAMETER) or points to one writable `T`.
unsafe fn answer<T>(name: &str, out: *mut T, f: impl FnOnce() -> Result<T, EGLint>) -> EGLBoolean {
    entry(name, EGL_FALSE, || {
        let value = f()?;
        // SAFETY: forwarded caller contract.
        unsafe { put(out, value) }?;
        Ok(EGL_TRUE)
    })
}

/// eglDestroySurface / eglDestroyContext / eglDestroySync: takes the object `handle`
/// off its display's `list`; `error` when it is not on it.
fn destroy<T>(
    name: &str,
    dpy: EGLDisplay,
    handle: *mut c_void,
    error: EGLint,
    list: impl FnOnce(&mut DisplayState) -> &mut Vec<Arc<T>>,
) -> EGLBoolean {
    entry(name, EGL_FALSE, || {
        let mut state = initialized(dpy)?;
        match remove(list(&mut state), handle) {
            true => Ok(EGL_TRUE),
            false => Err(error),
        }
    })
}

fn display(dpy: EGLDisplay) -> Result<&'static Display, EGLint> {
    Display::from_handle(dpy).ok_or(EGL_BAD_DISPLAY)
}

/// A display that is initialized, locked.
fn initialized(dpy: EGLDisplay) -> Result<MutexGuard<'static, DisplayState>, EGLint> {
    let state = lock(&display(dpy)?.state);
    if !state.initialized {
        return Err(EGL_NOT_INITIALIZED);
    }
    Ok(state)
}

/// A config of display `dpy` (whose state `state` is).
fn config_of(
    dpy: EGLDisplay,
    state: &DisplayState,
    config: EGLConfig,
) -> Result<&'static Config, EGLint> {
    let c = Config::from_handle(config).ok_or(EGL_BAD_CONFIG)?;
    let display = display(dpy)?;
    match display.x11 {
        // An X11 display's configs are its own screen's.
        Some(_) if !state.configs.iter().any(|o| std::ptr::eq(*o, c)) => Err(EGL_BAD_CONFIG),
        None if c.x11.is_some() => Err(EGL_BAD_CONFIG),
        _ => Ok(c),
    }
}

// ---------------------------------------------------------------------------------------
// Displays and devices.

/// `getPlatformDisplay` of the vendor imports: eglGetPlatformDisplay(EXT) and
/// eglGetDisplay (platform EGL_NONE for EGL_DEFAULT_DISPLAY, see [`default_display`]).
///
/// # Safety
/// `attribs` is NULL or an EGLAttrib list ending with EGL_NONE.
pub unsafe extern "C" fn get_platform_display(
    platform: EGLenum,
    native: *mut c_void,
    attribs: *const EGLAttrib,
) -> EGLDisplay {
    entry("eglGetPlatformDisplay", std::ptr::null_mut(), || {
        // SAFETY: forwarded caller contract.
        let attribs = unsafe { pairs(attribs, |a| a as i64) };
        let display = match platform {
            NO_PLATFORM if native.is_null() => default_display(std::env::var("EGL_PLATFORM"))?,
            EGL_PLATFORM_SURFACELESS_MESA if native.is_null() => {
                Display::for_platform(EGL_PLATFORM_SURFACELESS_MESA)
            }
            EGL_PLATFORM_DEVICE_EXT if native == device_handle() => {
                Display::for_platform(EGL_PLATFORM_DEVICE_EXT)
            }
            EGL_PLATFORM_X11_KHR => return Ok(crate::x11::get_display(native, &attribs)?.handle()),
            _ => return Err(EGL_BAD_PARAMETER),
        };
        if !attribs.is_empty() {
            return Err(EGL_BAD_ATTRIBUTE);
        }
        Ok(display.handle())
    })
}

/// eglGetDisplay(EGL_DEFAULT_DISPLAY), which libglvnd hands every vendor as platform
/// EGL_NONE. Mesa's egldisplay.c picks the platform named by `EGL_PLATFORM` (`platform`
/// here), else its build's native platform, X11 on Debian (measured on Mesa 22.3: the
/// display's configs are then the X screen's, with EGL_WINDOW_BIT). softgl does the same
/// for the platforms it has: "x11" is $DISPLAY's X11 display (not connected, so
/// eglInitialize fails, when no server answers: as Mesa), "surfaceless" the surfaceless
/// one, "device" EGL_BAD_PARAMETER (Mesa's answer: that platform needs a device). With
/// no (or another) name, $DISPLAY's X11 display when a server answers there, else the
/// surfaceless display: where Mesa's eglInitialize fails (EGL_NOT_INITIALIZED without
/// $DISPLAY, measured), softgl keeps headless programs working with pbuffers.
fn default_display(
    platform: Result<String, std::env::VarError>,
) -> Result<&'static Display, EGLint> {
    let surfaceless = || Display::for_platform(EGL_PLATFORM_SURFACELESS_MESA);
    match platform.as_deref() {
        Ok("x11") => crate::x11::get_display(std::ptr::null_mut(), &[]),
        Ok("surfaceless") => Ok(surfaceless()),
        Ok("device") => Err(EGL_BAD_PARAMETER),
        _ => {
            let x11 = crate::x11::get_display(std::ptr::null_mut(), &[])?;
            Ok(if x11.x11.is_some() {
                x11
            } else {
                surfaceless()
            })
        }
    }
}

unsafe extern "C" fn eglInitialize(
    dpy: EGLDisplay,
    major: *mut EGLint,
    minor: *mut EGLint,
) -> EGLBoolean {
    entry("eglInitialize", EGL_FALSE, || {
        let display = display(dpy)?;
        if display.platform == EGL_PLATFORM_X11_KHR && display.x11.is_none() {
            // No X server answered at eglGetPlatformDisplay (Mesa: "xcb_connect failed").
            return Err(EGL_NOT_INITIALIZED);
        }
        let mut state = lock(&display.state);
        if let Some(native) = &display.x11 {
            if !state.initialized {
                state.configs = crate::x11::configs(native)?;
            }
        }
        state.initialized = true;
        drop(state);
        for (p, v) in [(major, 1), (minor, 5)] {
            if !p.is_null() {
                // SAFETY: non-NULL out-pointers point to one EGLint (EGL's contract).
                unsafe { p.write_unaligned(v) };
            }
        }
        Ok(EGL_TRUE)
    })
}

extern "C" fn eglTerminate(dpy: EGLDisplay) -> EGLBoolean {
    entry("eglTerminate", EGL_FALSE, || {
        let mut state = lock(&display(dpy)?.state);
        // Handles become invalid now; what is current stays alive until released.
        *state = DisplayState::default();
        Ok(EGL_TRUE)
    })
}

extern "C" fn eglQueryString(dpy: EGLDisplay, name: EGLint) -> *const c_char {
    entry("eglQueryString", std::ptr::null(), || {
        if dpy.is_null() {
            return match name {
                EGL_EXTENSIONS => Ok(CLIENT_EXTENSIONS.as_ptr()),
                _ => Err(EGL_BAD_DISPLAY),
            };
        }
        drop(initialized(dpy)?);
        let text = match name {
            EGL_VENDOR => VENDOR,
            EGL_VERSION => VERSION,
            EGL_EXTENSIONS if display(dpy)?.x11.is_some() => X11_DISPLAY_EXTENSIONS,
            EGL_EXTENSIONS => DISPLAY_EXTENSIONS,
            EGL_CLIENT_APIS => CLIENT_APIS,
            _ => return Err(EGL_BAD_PARAMETER),
        };
        Ok(text.as_ptr())
    })
}

unsafe extern "C" fn eglQueryDevicesEXT(
    max_devices: EGLint,
    devices: *mut EGLDeviceEXT,
    num_devices: *mut EGLint,
) -> EGLBoolean {
    entry("eglQueryDevicesEXT", EGL_FALSE, || {
        if num_devices.is_null() || (!devices.is_null() && max_devices <= 0) {
            return Err(EGL_BAD_PARAMETER);
        }
        if !devices.is_null() {
            // SAFETY: `devices` holds max_devices (> 0) handles (EGL's contract).
            unsafe { devices.write_unaligned(device_handle()) };
        }
        // SAFETY: checked non-NULL above.
        unsafe { put(num_devices, 1) }?;
        Ok(EGL_TRUE)
    })
}

fn check_device(device: EGLDeviceEXT) -> Result<(), EGLint> {
    match device == device_handle() {
        true => Ok(()),
        false => Err(EGL_BAD_DEVICE_EXT),
    }
}

extern "C" fn eglQueryDeviceStringEXT(device: EGLDeviceEXT, name: EGLint) -> *const c_char {
    entry("eglQueryDeviceStringEXT", std::ptr::null(), || {
        check_device(device)?;
        match name {
            EGL_EXTENSIONS => Ok(DEVICE_EXTENSIONS.as_ptr()),
            _ => Err(EGL_BAD_PARAMETER),
        }
    })
}

extern "C" fn eglQueryDeviceAttribEXT(
    device: EGLDeviceEXT,
    attribute: EGLint,
    value: *mut EGLAttrib,
) -> EGLBoolean {
    let _ = (attribute, value);
    entry("eglQueryDeviceAttribEXT", EGL_FALSE, || {
        check_device(device)?;
        // EGL_EXT_device_query defines no device attributes of its own.
        Err(EGL_BAD_ATTRIBUTE)
    })
}

unsafe extern "C" fn eglQueryDisplayAttribEXT(
    dpy: EGLDisplay,
    attribute: EGLint,
    value: *mut EGLAttrib,
) -> EGLBoolean {
    // SAFETY: `value` is NULL or one writable EGLAttrib (EGL's contract).
    unsafe {
        answer("eglQueryDisplayAttribEXT", value, || {
            drop(initialized(dpy)?);
            match attribute {
                EGL_DEVICE_EXT => Ok(device_handle() as EGLAttrib),
                _ => Err(EGL_BAD_ATTRIBUTE),
            }
        })
    }
}

// ---------------------------------------------------------------------------------------
// Configs.

/// Writes up to `size` handles of `found` to `configs` (NULL: none) and the number
/// written (or, for NULL, the number there are) to `num`.
///
/// # Safety
/// `configs` is NULL or holds `size` handles; `num` is NULL or one writable EGLint.
unsafe fn hand_out(
    found: &[&'static Config],
    configs: *mut EGLConfig,
    size: EGLint,
    num: *mut EGLint,
) -> Result<EGLBoolean, EGLint> {
    if num.is_null() {
        return Err(EGL_BAD_PARAMETER);
    }
    let count = match configs.is_null() {
        true => found.len(),
        false => found.len().min(size.max(0) as usize),
    };
    if !configs.is_null() {
        for (i, c) in found.iter().take(count).enumerate() {
            // SAFETY: i < size, and `configs` holds `size` handles (caller contract).
            unsafe { configs.add(i).write_unaligned(c.handle()) };
        }
    }
    // SAFETY: non-NULL (checked) and writable (caller contract).
    unsafe { put(num, count as EGLint) }?;
    Ok(EGL_TRUE)
}

unsafe extern "C" fn eglGetConfigs(
    dpy: EGLDisplay,
    configs: *mut EGLConfig,
    size: EGLint,
    num: *mut EGLint,
) -> EGLBoolean {
    entry("eglGetConfigs", EGL_FALSE, || {
        let all = display(dpy)?.configs(&*initialized(dpy)?);
        // SAFETY: forwarded caller contract.
        unsafe { hand_out(&all, configs, size, num) }
    })
}

unsafe extern "C" fn eglChooseConfig(
    dpy: EGLDisplay,
    attribs: *const EGLint,
    configs: *mut EGLConfig,
    size: EGLint,
    num: *mut EGLint,
) -> EGLBoolean {
    entry("eglChooseConfig", EGL_FALSE, || {
        let all = display(dpy)?.configs(&*initialized(dpy)?);
        // SAFETY: `attribs` is NULL or an EGL_NONE-terminated list (EGL's contract).
        let found = config::choose(&all, &unsafe { int_pairs(attribs) })?;
        // SAFETY: forwarded caller contract.
        unsafe { hand_out(&found, configs, size, num) }
    })
}

unsafe extern "C" fn eglGetConfigAttrib(
    dpy: EGLDisplay,
    config: EGLConfig,
    attribute: EGLint,
    value: *mut EGLint,
) -> EGLBoolean {
    // SAFETY: `value` is NULL or one writable value (EGL's contract).
    unsafe {
        answer("eglGetConfigAttrib", value, || {
            config_of(dpy, &*initialized(dpy)?, config)?
                .attrib(attribute)
                .ok_or(EGL_BAD_ATTRIBUTE)
        })
    }
}

// ---------------------------------------------------------------------------------------
// Surfaces.

unsafe extern "C" fn eglCreatePbufferSurface(
    dpy: EGLDisplay,
    config: EGLConfig,
    attribs: *const EGLint,
) -> EGLSurface {
    entry("eglCreatePbufferSurface", std::ptr::null_mut(), || {
        let mut state = initialized(dpy)?;
        let config = config_of(dpy, &state, config)?;
        let (mut width, mut height, mut largest) = (0, 0, false);
        // SAFETY: `attribs` is NULL or an EGL_NONE-terminated list (EGL's contract).
        for (name, value) in unsafe { int_pairs(attribs) } {
            match name {
                EGL_WIDTH | EGL_HEIGHT if value < 0 => return Err(EGL_BAD_PARAMETER),
                EGL_WIDTH => width = value,
                EGL_HEIGHT => height = value,
                EGL_LARGEST_PBUFFER => largest = value != 0,
                // No config binds to textures, so these take only their defaults (as
                // Mesa, which refuses them for such configs with EGL_BAD_ATTRIBUTE).
                EGL_TEXTURE_FORMAT | EGL_TEXTURE_TARGET if value == EGL_NO_TEXTURE => {}
                EGL_MIPMAP_TEXTURE if value == EGL_FALSE as EGLint => {}
                EGL_GL_COLORSPACE if value == EGL_GL_COLORSPACE_LINEAR => {}
                EGL_GL_COLORSPACE if value == EGL_GL_COLORSPACE_SRGB => return Err(EGL_BAD_MATCH),
                EGL_VG_COLORSPACE | EGL_VG_ALPHA_FORMAT => return Err(EGL_BAD_MATCH),
                _ => return Err(EGL_BAD_ATTRIBUTE),
            }
        }
        if width > MAX_PBUFFER_SIZE || height > MAX_PBUFFER_SIZE {
            if !largest {
                return Err(EGL_BAD_ALLOC);
            }
            (width, height) = (width.min(MAX_PBUFFER_SIZE), height.min(MAX_PBUFFER_SIZE));
        }
        let surface = Arc::new(Surface::new(config, None, false, (width, height), largest));
        let handle = Arc::as_ptr(&surface) as EGLSurface;
        state.surfaces.push(surface);
        Ok(handle)
    })
}

/// What an X11 surface is drawn on.
#[derive(Clone, Copy, PartialEq)]
enum Native {
    Window,
    Pixmap,
}

/// eglCreateWindowSurface / eglCreatePixmapSurface and their platform forms: a surface
/// on X drawable `xid` (EGL 1.5 §3.5.1 and §3.5.4, with EGL_KHR_platform_x11).
fn native_surface(
    name: &str,
    (dpy, config): (EGLDisplay, EGLConfig),
    kind: Native,
    xid: Option<std::ffi::c_ulong>,
    attribs: Vec<(i64, i64)>,
) -> EGLSurface {
    let bad_native = match kind {
        Native::Window => EGL_BAD_NATIVE_WINDOW,
        Native::Pixmap => EGL_BAD_NATIVE_PIXMAP,
    };
    entry(name, std::ptr::null_mut(), || {
        let display = display(dpy)?;
        // In Mesa's order (eglapi.c): no drawable, then a headless display, whose
        // platforms have no windows or pixmaps (EGL_MESA_platform_surfaceless:
        // EGL_BAD_NATIVE_WINDOW / _PIXMAP; Mesa says the same on the device platform).
        let xid = xid.ok_or(bad_native)?;
        if display.platform != EGL_PLATFORM_X11_KHR {
            return Err(bad_native);
        }
        let mut state = initialized(dpy)?;
        let config = config_of(dpy, &state, config)?;
        let (Some(native), Some(visual)) = (display.x11, config.x11.as_ref()) else {
            return Err(EGL_BAD_MATCH);
        };
        for (name, value) in attribs {
            let value = value as EGLint;
            match name as EGLint {
                // Softgl draws windows double-buffered; EGL_SINGLE_BUFFER is a request
                // the spec lets an implementation not honour (EGL_RENDER_BUFFER then
                // says EGL_BACK_BUFFER), as Mesa's X11 windows do. Pixmaps do not take
                // it (EGL 1.5 §3.5.4).
                EGL_RENDER_BUFFER
                    if kind == Native::Window
                        && (value == EGL_BACK_BUFFER || value == EGL_SINGLE_BUFFER) => {}
                EGL_GL_COLORSPACE if value == EGL_GL_COLORSPACE_LINEAR => {}
                EGL_GL_COLORSPACE if value == EGL_GL_COLORSPACE_SRGB => return Err(EGL_BAD_MATCH),
                EGL_VG_COLORSPACE | EGL_VG_ALPHA_FORMAT => return Err(EGL_BAD_MATCH),
                _ => return Err(EGL_BAD_ATTRIBUTE),
            }
        }
        let x = softgl_gl::glx::xlib::xlib().ok_or(bad_native)?;
        let geometry = match kind {
            Native::Window => {
                let info = crate::x11::window_info(x, &native, xid).ok_or(bad_native)?;
                // "the attributes of native_window do not correspond to config": another
                // kind of visual packs pixels another way.
                if !visual.ids.contains(&info.visual) {
                    return Err(EGL_BAD_MATCH);
                }
                info.geometry
            }
            Native::Pixmap => {
                let g = crate::x11::pixmap_geometry(x, &native, xid).ok_or(bad_native)?;
                // A pixmap has no visual: its depth must be the config's visual's.
                if g.depth as i32 != visual.depth {
                    return Err(EGL_BAD_MATCH);
                }
                g
            }
        };
        // One EGL surface per native window or pixmap.
        if state
            .surfaces
            .iter()
            .any(|s| s.window.as_ref().is_some_and(|w| w.drawable == xid))
        {
            return Err(EGL_BAD_ALLOC);
        }
        let pixmap = kind == Native::Pixmap;
        // SAFETY: the display is open (window_info / pixmap_geometry checked it).
        let presented = unsafe {
            softgl_gl::glx::context::drawable_surface(
                x,
                native.dpy(),
                xid,
                visual.masks,
                geometry,
                pixmap,
            )
        };
        let surface = Arc::new(Surface::new(config, Some(presented), pixmap, (0, 0), false));
        let handle = Arc::as_ptr(&surface) as EGLSurface;
        state.surfaces.push(surface);
        Ok(handle)
    })
}

unsafe extern "C" fn eglCreateWindowSurface(
    dpy: EGLDisplay,
    config: EGLConfig,
    window: usize,
    attribs: *const EGLint,
) -> EGLSurface {
    // SAFETY: `attribs` is NULL or an EGL_NONE-terminated list (EGL's contract).
    let attribs = unsafe { pairs(attribs, i64::from) };
    // On X11, EGLNativeWindowType is the Window XID itself.
    let window = (window != 0).then_some(window as std::ffi::c_ulong);
    native_surface(
        "eglCreateWindowSurface",
        (dpy, config),
        Native::Window,
        window,
        attribs,
    )
}

/// The XID a platform window or pixmap points at: EGL_KHR_platform_x11 passes a
/// `Window *` or `Pixmap *`.
///
/// # Safety
/// `drawable` is NULL or points to a readable XID.
unsafe fn platform_xid(drawable: *mut c_void) -> Option<std::ffi::c_ulong> {
    // SAFETY: non-NULL pointers point to an XID (caller contract).
    let xid = (!drawable.is_null())
        .then(|| unsafe { drawable.cast::<std::ffi::c_ulong>().read_unaligned() });
    xid.filter(|&w| w != 0)
}

unsafe extern "C" fn eglCreatePlatformWindowSurface(
    dpy: EGLDisplay,
    config: EGLConfig,
    window: *mut c_void,
    attribs: *const EGLAttrib,
) -> EGLSurface {
    // SAFETY: `attribs` is NULL or an EGL_NONE-terminated list (EGL's contract).
    let attribs = unsafe { pairs(attribs, |a| a as i64) };
    // SAFETY: `window` is NULL or a `Window *` (EGL_KHR_platform_x11).
    let window = unsafe { platform_xid(window) };
    native_surface(
        "eglCreatePlatformWindowSurface",
        (dpy, config),
        Native::Window,
        window,
        attribs,
    )
}

/// EGL_EXT_platform_base's form: the attribute list holds EGLints.
unsafe extern "C" fn eglCreatePlatformWindowSurfaceEXT(
    dpy: EGLDisplay,
    config: EGLConfig,
    window: *mut c_void,
    attribs: *const EGLint,
) -> EGLSurface {
    // SAFETY: `attribs` is NULL or an EGL_NONE-terminated list (EGL's contract).
    let attribs = unsafe { pairs(attribs, i64::from) };
    // SAFETY: `window` is NULL or a `Window *` (EGL_EXT_platform_x11).
    let window = unsafe { platform_xid(window) };
    native_surface(
        "eglCreatePlatformWindowSurfaceEXT",
        (dpy, config),
        Native::Window,
        window,
        attribs,
    )
}

unsafe extern "C" fn eglCreatePixmapSurface(
    dpy: EGLDisplay,
    config: EGLConfig,
    pixmap: usize,
    attribs: *const EGLint,
) -> EGLSurface {
    // SAFETY: `attribs` is NULL or an EGL_NONE-terminated list (EGL's contract).
    let attribs = unsafe { pairs(attribs, i64::from) };
    // On X11, EGLNativePixmapType is the Pixmap XID itself.
    let pixmap = (pixmap != 0).then_some(pixmap as std::ffi::c_ulong);
    native_surface(
        "eglCreatePixmapSurface",
        (dpy, config),
        Native::Pixmap,
        pixmap,
        attribs,
    )
}

unsafe extern "C" fn eglCreatePlatformPixmapSurface(
    dpy: EGLDisplay,
    config: EGLConfig,
    pixmap: *mut c_void,
    attribs: *const EGLAttrib,
) -> EGLSurface {
    // SAFETY: `attribs` is NULL or an EGL_NONE-terminated list (EGL's contract).
    let attribs = unsafe { pairs(attribs, |a| a as i64) };
    // SAFETY: `pixmap` is NULL or a `Pixmap *` (EGL_KHR_platform_x11).
    let pixmap = unsafe { platform_xid(pixmap) };
    native_surface(
        "eglCreatePlatformPixmapSurface",
        (dpy, config),
        Native::Pixmap,
        pixmap,
        attribs,
    )
}

/// EGL_EXT_platform_base's form: the attribute list holds EGLints.
unsafe extern "C" fn eglCreatePlatformPixmapSurfaceEXT(
    dpy: EGLDisplay,
    config: EGLConfig,
    pixmap: *mut c_void,
    attribs: *const EGLint,
) -> EGLSurface {
    // SAFETY: `attribs` is NULL or an EGL_NONE-terminated list (EGL's contract).
    let attribs = unsafe { pairs(attribs, i64::from) };
    // SAFETY: `pixmap` is NULL or a `Pixmap *` (EGL_EXT_platform_x11).
    let pixmap = unsafe { platform_xid(pixmap) };
    native_surface(
        "eglCreatePlatformPixmapSurfaceEXT",
        (dpy, config),
        Native::Pixmap,
        pixmap,
        attribs,
    )
}

extern "C" fn eglCreatePbufferFromClientBuffer(
    dpy: EGLDisplay,
    buftype: EGLenum,
    _buffer: *mut c_void,
    _config: EGLConfig,
    _attribs: *const EGLint,
) -> EGLSurface {
    entry(
        "eglCreatePbufferFromClientBuffer",
        std::ptr::null_mut(),
        || {
            drop(initialized(dpy)?);
            // EGL_OPENVG_IMAGE is the one client buffer type, and there is no OpenVG here
            // to own a VGImage: either way the buffer is not one this display knows.
            let _ = buftype;
            Err(EGL_BAD_PARAMETER)
        },
    )
}

extern "C" fn eglDestroySurface(dpy: EGLDisplay, surface: EGLSurface) -> EGLBoolean {
    destroy("eglDestroySurface", dpy, surface, EGL_BAD_SURFACE, |s| {
        &mut s.surfaces
    })
}

unsafe extern "C" fn eglQuerySurface(
    dpy: EGLDisplay,
    surface: EGLSurface,
    attribute: EGLint,
    value: *mut EGLint,
) -> EGLBoolean {
    // SAFETY: `value` is NULL or one writable value (EGL's contract).
    unsafe {
        answer("eglQuerySurface", value, || {
            let s = initialized(dpy)?.surface(surface).ok_or(EGL_BAD_SURFACE)?;
            // A window's size as softgl last saw it (make-current and every swap ask).
            let (width, height) = s.size(false).unwrap_or((0, 0));
            Ok(match attribute {
                EGL_CONFIG_ID => s.config.id,
                EGL_WIDTH => width,
                EGL_HEIGHT => height,
                EGL_LARGEST_PBUFFER => s.largest as EGLint,
                EGL_TEXTURE_FORMAT | EGL_TEXTURE_TARGET => EGL_NO_TEXTURE,
                EGL_MIPMAP_TEXTURE => EGL_FALSE as EGLint,
                EGL_MIPMAP_LEVEL => s.mipmap_level.load(Ordering::Relaxed),
                EGL_RENDER_BUFFER => render_buffer(&s),
                EGL_SWAP_BEHAVIOR => s.swap_behavior.load(Ordering::Relaxed),
                EGL_MULTISAMPLE_RESOLVE => s.multisample_resolve.load(Ordering::Relaxed),
                EGL_HORIZONTAL_RESOLUTION | EGL_VERTICAL_RESOLUTION | EGL_PIXEL_ASPECT_RATIO => {
                    EGL_UNKNOWN
                }
                EGL_GL_COLORSPACE => EGL_GL_COLORSPACE_LINEAR,
                EGL_VG_COLORSPACE => EGL_GL_COLORSPACE_SRGB,
                EGL_VG_ALPHA_FORMAT => EGL_VG_ALPHA_FORMAT_NONPRE,
                _ => return Err(EGL_BAD_ATTRIBUTE),
            })
        })
    }
}

extern "C" fn eglSurfaceAttrib(
    dpy: EGLDisplay,
    surface: EGLSurface,
    attribute: EGLint,
    value: EGLint,
) -> EGLBoolean {
    entry("eglSurfaceAttrib", EGL_FALSE, || {
        let s = initialized(dpy)?.surface(surface).ok_or(EGL_BAD_SURFACE)?;
        let slot = match attribute {
            EGL_MIPMAP_LEVEL => &s.mipmap_level,
            EGL_SWAP_BEHAVIOR => match value {
                EGL_BUFFER_DESTROYED => &s.swap_behavior,
                // The configs lack EGL_SWAP_BEHAVIOR_PRESERVED_BIT.
                EGL_BUFFER_PRESERVED => return Err(EGL_BAD_MATCH),
                _ => return Err(EGL_BAD_PARAMETER),
            },
            EGL_MULTISAMPLE_RESOLVE => match value {
                EGL_MULTISAMPLE_RESOLVE_DEFAULT => &s.multisample_resolve,
                // The configs lack EGL_MULTISAMPLE_RESOLVE_BOX_BIT.
                EGL_MULTISAMPLE_RESOLVE_BOX => return Err(EGL_BAD_MATCH),
                _ => return Err(EGL_BAD_PARAMETER),
            },
            _ => return Err(EGL_BAD_ATTRIBUTE),
        };
        slot.store(value, Ordering::Relaxed);
        Ok(EGL_TRUE)
    })
}

/// A surface's EGL_RENDER_BUFFER: a pixmap's one colour buffer, or the back buffer.
fn render_buffer(surface: &Surface) -> EGLint {
    match surface.pixmap {
        true => EGL_SINGLE_BUFFER,
        false => EGL_BACK_BUFFER,
    }
}

/// eglBindTexImage / eglReleaseTexImage: no pbuffer here has a texture format.
fn tex_image(name: &str, dpy: EGLDisplay, surface: EGLSurface, buffer: EGLint) -> EGLBoolean {
    entry(name, EGL_FALSE, || {
        initialized(dpy)?.surface(surface).ok_or(EGL_BAD_SURFACE)?;
        if buffer != EGL_BACK_BUFFER {
            return Err(EGL_BAD_PARAMETER);
        }
        // Its EGL_TEXTURE_FORMAT is EGL_NO_TEXTURE.
        Err(EGL_BAD_MATCH)
    })
}

extern "C" fn eglBindTexImage(dpy: EGLDisplay, surface: EGLSurface, buffer: EGLint) -> EGLBoolean {
    tex_image("eglBindTexImage", dpy, surface, buffer)
}

extern "C" fn eglReleaseTexImage(
    dpy: EGLDisplay,
    surface: EGLSurface,
    buffer: EGLint,
) -> EGLBoolean {
    tex_image("eglReleaseTexImage", dpy, surface, buffer)
}

/// eglCopyBuffers (EGL 1.5 §3.9.2): the surface's colour buffer (a window's back buffer)
/// into X pixmap `pixmap`, which must have the surface's size and its config's visual
/// depth. Mesa 22.3's swrast answers EGL_TRUE and leaves the pixmap as it was (measured:
/// a pbuffer cleared orange copies as black), so the pixels are compared with Mesa's
/// drawing of the same scene into a pixmap surface.
extern "C" fn eglCopyBuffers(dpy: EGLDisplay, surface: EGLSurface, pixmap: usize) -> EGLBoolean {
    entry("eglCopyBuffers", EGL_FALSE, || {
        let display = display(dpy)?;
        let s = initialized(dpy)?.surface(surface).ok_or(EGL_BAD_SURFACE)?;
        // Headless displays have no pixmaps.
        let (Some(native), Some(visual)) = (display.x11, s.config.x11.as_ref()) else {
            return Err(EGL_BAD_NATIVE_PIXMAP);
        };
        let x = softgl_gl::glx::xlib::xlib().ok_or(EGL_BAD_NATIVE_PIXMAP)?;
        let xid = pixmap as std::ffi::c_ulong;
        let g = crate::x11::pixmap_geometry(x, &native, xid).ok_or(EGL_BAD_NATIVE_PIXMAP)?;
        let (width, height) = s.size(false).ok_or(EGL_BAD_NATIVE_WINDOW)?;
        if g.depth as i32 != visual.depth || (g.width, g.height) != (width as u32, height as u32) {
            return Err(EGL_BAD_MATCH);
        }
        let pixels = color_copy(&s, (width as usize, height as usize))?;
        // SAFETY: the display is open (pixmap_geometry checked it).
        let target = unsafe {
            softgl_gl::glx::context::drawable_surface(x, native.dpy(), xid, visual.masks, g, true)
        };
        softgl_gl::glx::context::presenter(&target).present(&pixels);
        Ok(EGL_TRUE)
    })
}

/// The surface current on this thread's context, if `surface` of `dpy` is it.
fn current_surface(dpy: EGLDisplay) -> Result<Option<Arc<Surface>>, EGLint> {
    with_bound(|b| match b {
        Some(b) if b.display.handle() == dpy => Ok(b.surface.clone()),
        _ => Err(EGL_BAD_CONTEXT),
    })
}

extern "C" fn eglSwapBuffers(dpy: EGLDisplay, surface: EGLSurface) -> EGLBoolean {
    entry("eglSwapBuffers", EGL_FALSE, || {
        let s = initialized(dpy)?.surface(surface).ok_or(EGL_BAD_SURFACE)?;
        // EGL 1.5 §3.10.1: the surface must be bound to the current context.
        let bound = current_surface(dpy).map_err(|_| EGL_BAD_SURFACE)?;
        if !bound.is_some_and(|b| Arc::ptr_eq(&b, &s)) {
            return Err(EGL_BAD_SURFACE);
        }
        let Some(window) = s.window.as_ref().filter(|_| !s.pixmap) else {
            // A pbuffer or pixmap has no back buffer to post: no effect (§3.10.1).
            return Ok(EGL_TRUE);
        };
        // The back buffer to the window, then the window's new size (GLX's swap).
        let shown = winsys::with_current(|gl| softgl_gl::glx::context::swap_surface(gl, window));
        match shown {
            Some(true) => Ok(EGL_TRUE),
            // The window was destroyed (EGL 1.5 §3.10.1: EGL_BAD_NATIVE_WINDOW).
            _ => Err(EGL_BAD_NATIVE_WINDOW),
        }
    })
}

extern "C" fn eglSwapInterval(dpy: EGLDisplay, interval: EGLint) -> EGLBoolean {
    entry("eglSwapInterval", EGL_FALSE, || {
        drop(initialized(dpy)?);
        let surface = current_surface(dpy)?.ok_or(EGL_BAD_SURFACE)?;
        let (min, max) = (
            surface.config.attrib(EGL_MIN_SWAP_INTERVAL).unwrap_or(0),
            surface.config.attrib(EGL_MAX_SWAP_INTERVAL).unwrap_or(1),
        );
        surface
            .swap_interval
            .store(interval.clamp(min, max), Ordering::Relaxed);
        Ok(EGL_TRUE)
    })
}

// ---------------------------------------------------------------------------------------
// Contexts.

/// Checks an eglCreateContext attribute list for an OpenGL context (EGL 1.5 §3.7.1 and
/// EGL_KHR_create_context) and returns the major version asked for. A version softgl
/// does not provide (above 1.5, or one that does not exist) is EGL_BAD_MATCH, as are a
/// forward-compatible context (only 3.0 and later have one), robust access and reset
/// notification (softgl has no GL_ARB_robustness). The profile mask is ignored below 3.2,
/// as the spec says. Also returns whether a debug context was asked for
/// (EGL_CONTEXT_OPENGL_DEBUG, or its bit in EGL_CONTEXT_FLAGS_KHR).
fn context_version(attribs: &[(EGLint, EGLint)]) -> Result<(EGLint, bool), EGLint> {
    let (mut major, mut minor, mut flags) = (1, 0, 0);
    let mut profile = EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT;
    let mut lose_on_reset = false;
    for &(name, value) in attribs {
        match name {
            EGL_CONTEXT_MAJOR_VERSION => major = value,
            EGL_CONTEXT_MINOR_VERSION => minor = value,
            EGL_CONTEXT_OPENGL_PROFILE_MASK => profile = value,
            EGL_CONTEXT_FLAGS_KHR => flags = value,
            EGL_CONTEXT_OPENGL_DEBUG => set_flag(&mut flags, 1, value)?,
            EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE => set_flag(&mut flags, 2, value)?,
            EGL_CONTEXT_OPENGL_ROBUST_ACCESS => set_flag(&mut flags, 4, value)?,
            EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY => match value {
                EGL_NO_RESET_NOTIFICATION => lose_on_reset = false,
                EGL_LOSE_CONTEXT_ON_RESET => lose_on_reset = true,
                _ => return Err(EGL_BAD_ATTRIBUTE),
            },
            _ => return Err(EGL_BAD_ATTRIBUTE),
        }
    }
    if flags & !7 != 0 {
        return Err(EGL_BAD_ATTRIBUTE);
    }
    let exists = match major {
        1 => (0..=5).contains(&minor),
        2 => (0..=1).contains(&minor),
        3 => (0..=3).contains(&minor),
        4 => (0..=6).contains(&minor),
        _ => false,
    };
    let from_3_2 = (major, minor) >= (3, 2);
    let profile_ok = !from_3_2
        || profile == EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT
        || profile == EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT;
    if !exists || !profile_ok || (major, minor) > MAX_GL_VERSION {
        return Err(EGL_BAD_MATCH);
    }
    if flags & (2 | 4) != 0 || lose_on_reset {
        return Err(EGL_BAD_MATCH);
    }
    Ok((major, flags & 1 != 0))
}

/// EGL 1.5's boolean context attributes, as flag bits.
fn set_flag(flags: &mut EGLint, bit: EGLint, value: EGLint) -> Result<(), EGLint> {
    match value as EGLBoolean {
        EGL_TRUE => *flags |= bit,
        EGL_FALSE => *flags &= !bit,
        _ => return Err(EGL_BAD_ATTRIBUTE),
    }
    Ok(())
}

/// The rendering API bound on this thread (libEGL keeps it).
fn current_api() -> EGLenum {
    let Some(get) = crate::exports().and_then(|e| e.get_current_api) else {
        return EGL_OPENGL_ES_API;
    };
    // SAFETY: libEGL's export, called as its prototype says.
    unsafe { get() }
}

unsafe extern "C" fn eglCreateContext(
    dpy: EGLDisplay,
    config: EGLConfig,
    share: EGLContext,
    attribs: *const EGLint,
) -> EGLContext {
    entry("eglCreateContext", std::ptr::null_mut(), || {
        let mut state = initialized(dpy)?;
        // EGL_KHR_no_config_context is not offered: a context needs a config.
        let config = config_of(dpy, &state, config)?;
        match current_api() {
            EGL_OPENGL_API => {}
            NO_PLATFORM => return Err(EGL_BAD_MATCH), // EGL_NONE
            // OpenGL ES: the config's EGL_RENDERABLE_TYPE does not have it.
            _ => return Err(EGL_BAD_CONFIG),
        }
        if !share.is_null() {
            state.context(share).ok_or(EGL_BAD_CONTEXT)?;
            // softgl's contexts keep their objects to themselves: no shared name spaces.
            return Err(EGL_BAD_MATCH);
        }
        // SAFETY: `attribs` is NULL or an EGL_NONE-terminated list (EGL's contract).
        let (major, debug) = context_version(&unsafe { int_pairs(attribs) })?;
        let visual = Visual {
            depth_bits: config.depth as u32,
            stencil_bits: config.stencil as u32,
            accum_bits: 0,
            // Mesa's pbuffers have one colour buffer, which GL_FRONT and GL_BACK both
            // name: GL_DRAW_BUFFER starts as GL_BACK, GL_READ_BUFFER as GL_FRONT
            // (measured), and eglSwapBuffers does not swap.
            // An X11 config's windows are double-buffered, as GLX's: drawn to the
            // back buffer, shown by eglSwapBuffers.
            double_buffered: config.x11.is_some(),
            no_alpha: config.alpha == 0,
            back_is_front: config.x11.is_none(),
            samples: config.samples as usize,
        };
        let mut gl = softgl::state::Context::new(visual);
        if debug {
            gl.make_debug_context();
        }
        let context = Arc::new(EglContext {
            config,
            visual,
            gl: Arc::new(Mutex::new(gl)),
            major,
            owner: Mutex::new(None),
            holds: Mutex::new(std::sync::Weak::new()),
        });
        let handle = Arc::as_ptr(&context) as EGLContext;
        state.contexts.push(context);
        Ok(handle)
    })
}

extern "C" fn eglDestroyContext(dpy: EGLDisplay, ctx: EGLContext) -> EGLBoolean {
    destroy("eglDestroyContext", dpy, ctx, EGL_BAD_CONTEXT, |s| {
        &mut s.contexts
    })
}

unsafe extern "C" fn eglQueryContext(
    dpy: EGLDisplay,
    ctx: EGLContext,
    attribute: EGLint,
    value: *mut EGLint,
) -> EGLBoolean {
    // SAFETY: `value` is NULL or one writable value (EGL's contract).
    unsafe {
        answer("eglQueryContext", value, || {
            let c = initialized(dpy)?.context(ctx).ok_or(EGL_BAD_CONTEXT)?;
            Ok(match attribute {
                EGL_CONFIG_ID => c.config.id,
                EGL_CONTEXT_CLIENT_TYPE => EGL_OPENGL_API as EGLint,
                EGL_CONTEXT_CLIENT_VERSION => c.major,
                EGL_RENDER_BUFFER => {
                    let on_surface = with_bound(|b| {
                        b.filter(|b| Arc::ptr_eq(&b.context, &c))
                            .and_then(|b| b.surface.as_deref().map(render_buffer))
                    });
                    // The buffer the surface it is current on renders to; otherwise none.
                    on_surface.unwrap_or(EGL_NONE)
                }
                _ => return Err(EGL_BAD_ATTRIBUTE),
            })
        })
    }
}

extern "C" fn eglMakeCurrent(
    dpy: EGLDisplay,
    draw: EGLSurface,
    read: EGLSurface,
    ctx: EGLContext,
) -> EGLBoolean {
    entry("eglMakeCurrent", EGL_FALSE, || {
        let display = display(dpy)?;
        let state = lock(&display.state);
        if ctx.is_null() {
            if !draw.is_null() || !read.is_null() {
                return Err(EGL_BAD_MATCH);
            }
            // Releasing is allowed on a display that is not initialized (as Mesa).
            drop(state);
            release_current();
            return Ok(EGL_TRUE);
        }
        if !state.initialized {
            return Err(EGL_NOT_INITIALIZED);
        }
        let context = state.context(ctx).ok_or(EGL_BAD_CONTEXT)?;
        let surface = match (draw.is_null(), read.is_null()) {
            (true, true) => None, // EGL_KHR_surfaceless_context
            (true, false) | (false, true) => return Err(EGL_BAD_MATCH),
            (false, false) => {
                let d = state.surface(draw).ok_or(EGL_BAD_SURFACE)?;
                state.surface(read).ok_or(EGL_BAD_SURFACE)?;
                // softgl's context renders into and reads from one framebuffer, its
                // own, so it draws and reads one surface.
                if draw != read {
                    return Err(EGL_BAD_MATCH);
                }
                Some(d)
            }
        };
        drop(state);
        if let Some(s) = &surface {
            let c = s.config;
            let x = context.config;
            let same_buffers = (c.alpha, c.depth, c.stencil, c.samples)
                == (x.alpha, x.depth, x.stencil, x.samples);
            if !same_buffers {
                return Err(EGL_BAD_MATCH);
            }
        }
        let me = std::thread::current().id();
        let elsewhere =
            |owner: &Mutex<Option<std::thread::ThreadId>>| lock(owner).is_some_and(|o| o != me);
        if elsewhere(&context.owner) || surface.as_ref().is_some_and(|s| elsewhere(&s.owner)) {
            return Err(EGL_BAD_ACCESS);
        }
        // The framebuffer first, so a failure leaves the old binding current.
        attach(&context, surface.as_ref())?;
        // The old binding's owners are cleared before the new ones are set.
        set_bound(None);
        if !winsys::set_current(Some(context.gl.clone())) {
            winsys::set_current(None);
            return Err(EGL_BAD_ACCESS);
        }
        *lock(&context.owner) = Some(me);
        if let Some(s) = &surface {
            *lock(&s.owner) = Some(me);
        }
        set_bound(Some(Bound {
            display,
            context,
            surface,
        }));
        Ok(EGL_TRUE)
    })
}

// ---------------------------------------------------------------------------------------
// Threads, errors, waits.

extern "C" fn eglGetError() -> EGLint {
    take_error()
}

extern "C" fn eglBindAPI(api: EGLenum) -> EGLBoolean {
    // libEGL checks the API and keeps it; this only answers for the vendor.
    entry("eglBindAPI", EGL_FALSE, || match api {
        EGL_OPENGL_API => Ok(EGL_TRUE),
        _ => Err(EGL_BAD_PARAMETER),
    })
}

extern "C" fn eglReleaseThread() -> EGLBoolean {
    entry("eglReleaseThread", EGL_TRUE, || {
        release_current();
        Ok(EGL_TRUE)
    })
}

/// eglWaitGL / eglWaitClient: GL rendering is complete when they return.
fn wait_client(name: &str) -> EGLBoolean {
    entry(name, EGL_FALSE, || {
        // Drawing what is queued is glFinish's work; between glBegin and glEnd it
        // reports GL_INVALID_OPERATION, which is GL's error, not this call's.
        winsys::with_current(|gl| {
            let _ = gl.finish();
        });
        Ok(EGL_TRUE)
    })
}

extern "C" fn eglWaitGL() -> EGLBoolean {
    wait_client("eglWaitGL")
}

extern "C" fn eglWaitClient() -> EGLBoolean {
    wait_client("eglWaitClient")
}

extern "C" fn eglWaitNative(engine: EGLint) -> EGLBoolean {
    entry("eglWaitNative", EGL_FALSE, || match engine {
        // No native rendering on these platforms: nothing to wait for.
        EGL_CORE_NATIVE_ENGINE => Ok(EGL_TRUE),
        _ => Err(EGL_BAD_PARAMETER),
    })
}

// ---------------------------------------------------------------------------------------
// Fence syncs (EGL 1.5 §3.8).

/// EGLSync handles.
type EGLSync = *mut c_void;

unsafe extern "C" fn eglCreateSync(
    dpy: EGLDisplay,
    kind: EGLenum,
    attribs: *const EGLAttrib,
) -> EGLSync {
    entry("eglCreateSync", std::ptr::null_mut(), || {
        drop(initialized(dpy)?);
        if kind != EGL_SYNC_FENCE {
            // EGL_SYNC_CL_EVENT needs OpenCL; no other type exists in EGL 1.5.
            return Err(EGL_BAD_PARAMETER);
        }
        // SAFETY: `attribs` is NULL or an EGL_NONE-terminated list (EGL's contract).
        if !unsafe { pairs(attribs, |a| a as i64) }.is_empty() {
            return Err(EGL_BAD_ATTRIBUTE);
        }
        // A fence goes into the current context's command stream, on this display.
        let on_display = with_bound(|b| b.is_some_and(|b| b.display.handle() == dpy));
        if !on_display {
            return Err(EGL_BAD_MATCH);
        }
        winsys::with_current(|gl| {
            let _ = gl.finish();
        });
        let sync = Arc::new(FenceSync);
        let handle = Arc::as_ptr(&sync) as EGLSync;
        initialized(dpy)?.syncs.push(sync);
        Ok(handle)
    })
}

extern "C" fn eglDestroySync(dpy: EGLDisplay, sync: EGLSync) -> EGLBoolean {
    destroy("eglDestroySync", dpy, sync, EGL_BAD_PARAMETER, |s| {
        &mut s.syncs
    })
}

extern "C" fn eglClientWaitSync(
    dpy: EGLDisplay,
    sync: EGLSync,
    flags: EGLint,
    timeout: u64,
) -> EGLint {
    let _ = (flags, timeout);
    entry("eglClientWaitSync", EGL_FALSE as EGLint, || {
        initialized(dpy)?.sync(sync).ok_or(EGL_BAD_PARAMETER)?;
        // Signaled since it was made.
        Ok(EGL_CONDITION_SATISFIED)
    })
}

extern "C" fn eglWaitSync(dpy: EGLDisplay, sync: EGLSync, flags: EGLint) -> EGLBoolean {
    entry("eglWaitSync", EGL_FALSE, || {
        initialized(dpy)?.sync(sync).ok_or(EGL_BAD_PARAMETER)?;
        if flags != 0 {
            return Err(EGL_BAD_PARAMETER);
        }
        if !with_bound(|b| b.is_some_and(|b| b.display.handle() == dpy)) {
            return Err(EGL_BAD_MATCH);
        }
        Ok(EGL_TRUE)
    })
}

unsafe extern "C" fn eglGetSyncAttrib(
    dpy: EGLDisplay,
    sync: EGLSync,
    attribute: EGLint,
    value: *mut EGLAttrib,
) -> EGLBoolean {
    // SAFETY: `value` is NULL or one writable value (EGL's contract).
    unsafe {
        answer("eglGetSyncAttrib", value, || {
            initialized(dpy)?.sync(sync).ok_or(EGL_BAD_PARAMETER)?;
            Ok(match attribute {
                EGL_SYNC_TYPE => EGL_SYNC_FENCE as EGLint,
                EGL_SYNC_STATUS => EGL_SIGNALED,
                EGL_SYNC_CONDITION => EGL_SYNC_PRIOR_COMMANDS_COMPLETE,
                _ => return Err(EGL_BAD_ATTRIBUTE),
            } as EGLAttrib)
        })
    }
}

/// The EGL function called `name`, as getProcAddress hands it to libEGL.
pub fn entry_point(name: &str) -> Option<*mut c_void> {
    Some(match name {
        "eglInitialize" => eglInitialize as *mut c_void,
        "eglTerminate" => eglTerminate as *mut c_void,
        "eglQueryString" => eglQueryString as *mut c_void,
        "eglGetConfigs" => eglGetConfigs as *mut c_void,
        "eglChooseConfig" => eglChooseConfig as *mut c_void,
        "eglGetConfigAttrib" => eglGetConfigAttrib as *mut c_void,
        "eglCreatePbufferSurface" => eglCreatePbufferSurface as *mut c_void,
        "eglCreateWindowSurface" => eglCreateWindowSurface as *mut c_void,
        "eglCreatePixmapSurface" => eglCreatePixmapSurface as *mut c_void,
        "eglCreatePlatformWindowSurface" => eglCreatePlatformWindowSurface as *mut c_void,
        "eglCreatePlatformWindowSurfaceEXT" => eglCreatePlatformWindowSurfaceEXT as *mut c_void,
        "eglCreatePlatformPixmapSurface" => eglCreatePlatformPixmapSurface as *mut c_void,
        "eglCreatePlatformPixmapSurfaceEXT" => eglCreatePlatformPixmapSurfaceEXT as *mut c_void,
        "eglCreatePbufferFromClientBuffer" => eglCreatePbufferFromClientBuffer as *mut c_void,
        "eglDestroySurface" => eglDestroySurface as *mut c_void,
        "eglQuerySurface" => eglQuerySurface as *mut c_void,
        "eglSurfaceAttrib" => eglSurfaceAttrib as *mut c_void,
        "eglBindTexImage" => eglBindTexImage as *mut c_void,
        "eglReleaseTexImage" => eglReleaseTexImage as *mut c_void,
        "eglCopyBuffers" => eglCopyBuffers as *mut c_void,
        "eglSwapBuffers" => eglSwapBuffers as *mut c_void,
        "eglSwapInterval" => eglSwapInterval as *mut c_void,
        "eglCreateContext" => eglCreateContext as *mut c_void,
        "eglDestroyContext" => eglDestroyContext as *mut c_void,
        "eglQueryContext" => eglQueryContext as *mut c_void,
        "eglMakeCurrent" => eglMakeCurrent as *mut c_void,
        "eglGetError" => eglGetError as *mut c_void,
        "eglBindAPI" => eglBindAPI as *mut c_void,
        "eglReleaseThread" => eglReleaseThread as *mut c_void,
        "eglWaitGL" => eglWaitGL as *mut c_void,
        "eglWaitClient" => eglWaitClient as *mut c_void,
        "eglWaitNative" => eglWaitNative as *mut c_void,
        "eglCreateSync" => eglCreateSync as *mut c_void,
        "eglDestroySync" => eglDestroySync as *mut c_void,
        "eglClientWaitSync" => eglClientWaitSync as *mut c_void,
        "eglWaitSync" => eglWaitSync as *mut c_void,
        "eglGetSyncAttrib" => eglGetSyncAttrib as *mut c_void,
        "eglQueryDevicesEXT" => eglQueryDevicesEXT as *mut c_void,
        "eglQueryDeviceStringEXT" => eglQueryDeviceStringEXT as *mut c_void,
        "eglQueryDeviceAttribEXT" => eglQueryDeviceAttribEXT as *mut c_void,
        "eglQueryDisplayAttribEXT" | "eglQueryDisplayAttribKHR" => {
            eglQueryDisplayAttribEXT as *mut c_void
        }
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn context_versions() {
        assert_eq!(context_version(&[]), Ok((1, false)));
        assert_eq!(
            context_version(&[
                (EGL_CONTEXT_MAJOR_VERSION, 1),
                (EGL_CONTEXT_MINOR_VERSION, 5)
            ]),
            Ok((1, false))
        );
        assert_eq!(
            context_version(&[(EGL_CONTEXT_MAJOR_VERSION, 2)]),
            Err(EGL_BAD_MATCH)
        );
        assert_eq!(
            context_version(&[
                (EGL_CONTEXT_MAJOR_VERSION, 3),
                (EGL_CONTEXT_MINOR_VERSION, 2),
                (
                    EGL_CONTEXT_OPENGL_PROFILE_MASK,
                    EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT
                )
            ]),
            Err(EGL_BAD_MATCH)
        );
        // Below 3.2 the profile mask is ignored.
        assert_eq!(
            context_version(&[(
                EGL_CONTEXT_OPENGL_PROFILE_MASK,
                EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT
            )]),
            Ok((1, false))
        );
        assert_eq!(context_version(&[(0x1234, 0)]), Err(EGL_BAD_ATTRIBUTE));
        assert_eq!(
            context_version(&[(EGL_CONTEXT_OPENGL_DEBUG, EGL_TRUE as EGLint)]),
            Ok((1, true))
        );
    }
}
