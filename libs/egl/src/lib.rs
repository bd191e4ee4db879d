//! `libEGL_softgl.so.0`: softgl as a libglvnd EGL vendor library (issue #18, headless).
//!
//! libglvnd's `libEGL.so.1` loads the vendors its JSON files name
//! (`/usr/share/glvnd/egl_vendor.d/`, or `__EGL_VENDOR_LIBRARY_FILENAMES`), calls each
//! one's `__egl_Main` with the ABI version (`<glvnd/libeglabi.h>`, 0.2 in libglvnd 1.6),
//! its table of exports and the table of imports the vendor fills in. Everything else
//! this library offers is reached through those imports:
//!
//! - `getProcAddress`: the EGL 1.5 entry points libEGL dispatches by display (it asks for
//!   each by name once, at load), the extension functions, and the GL functions. libEGL
//!   builds the vendor's GL dispatch table from it (`__glDispatchCreateTable`), and at
//!   `eglMakeCurrent` libEGL itself calls `__glDispatchMakeCurrent` with that table; GL
//!   calls through `libOpenGL.so.0` / `libGL.so.1` then reach softgl's `gl*` functions,
//!   which this library exports as `libGL.so.1` does (the core crate's `abi`).
//! - `getDispatchAddress` / `setDispatchIndex`: dispatch stubs for the EGL extension
//!   functions libEGL does not dispatch itself (the device queries of
//!   `EGL_EXT_device_query`), which find the device's vendor through libEGL's exports.
//!
//! The EGL functions themselves are not exported by name (only `__egl_Main` is): libEGL
//! exports the same names, and this library must neither shadow nor call them. The
//! current context, display and surfaces are libEGL's to answer (`eglGetCurrent*`);
//! `eglGetError` here answers for the calls libEGL dispatched to this vendor.
//!
//! Platforms: `EGL_PLATFORM_SURFACELESS_MESA`, `EGL_PLATFORM_DEVICE_EXT` (one softgl
//! device), `EGL_PLATFORM_X11_KHR` (`x11`: glvnd's `eglGetDisplay(Display *)` too) and
//! `eglGetDisplay(EGL_DEFAULT_DISPLAY)`: as Mesa's, the platform `EGL_PLATFORM` names,
//! else X11 on $DISPLAY, else (where Mesa fails) the surfaceless display. Surfaces:
//! pbuffers and X11 windows, presented by the stand-alone libGL's GLX code (linked in,
//! as `libGLX_softgl.so.0` links it; its `glX*` names are never called from outside:
//! libEGL dlopens this library RTLD_LOCAL); contexts made current without a surface
//! (`EGL_KHR_surfaceless_context`) have a 0×0 framebuffer.
#![allow(non_snake_case, non_camel_case_types)]

pub use softgl::abi;

mod api;
mod config;
mod consts;
mod objects;
mod x11;

use consts::*;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::atomic::{AtomicI32, AtomicPtr, Ordering};

pub type EGLDisplay = *mut c_void;
pub type EGLConfig = *mut c_void;
pub type EGLContext = *mut c_void;
pub type EGLSurface = *mut c_void;
pub type EGLDeviceEXT = *mut c_void;
type Vendor = *mut c_void;

/// `__EGLapiExports` (`<glvnd/libeglabi.h>`): the functions libEGL gives its vendors.
#[repr(C)]
pub struct Exports {
    pub thread_init: Option<unsafe extern "C" fn()>,
    pub get_current_api: Option<unsafe extern "C" fn() -> EGLenum>,
    pub get_current_vendor: Option<unsafe extern "C" fn() -> Vendor>,
    pub get_current_context: Option<unsafe extern "C" fn() -> EGLContext>,
    pub get_current_display: Option<unsafe extern "C" fn() -> EGLDisplay>,
    pub get_current_surface: Option<unsafe extern "C" fn(EGLint) -> EGLSurface>,
    pub fetch_dispatch_entry: Option<unsafe extern "C" fn(Vendor, c_int) -> *mut c_void>,
    pub set_egl_error: Option<unsafe extern "C" fn(EGLint)>,
    pub set_last_vendor: Option<unsafe extern "C" fn(Vendor) -> EGLBoolean>,
    pub get_vendor_from_display: Option<unsafe extern "C" fn(EGLDisplay) -> Vendor>,
    pub get_vendor_from_device: Option<unsafe extern "C" fn(EGLDeviceEXT) -> Vendor>,
    // setVendorForDevice (ABI 0.2) follows; softgl does not use it (libEGL's own
    // eglQueryDevicesEXT records the devices a vendor returns).
}

type ProcFn = unsafe extern "C" fn(*const c_char) -> *mut c_void;

/// `__EGLapiImports`: what the vendor fills in. libEGL allocates it zeroed; the optional
/// entry-point patching callbacks stay NULL (a speed-up the ABI says no vendor may rely
/// on), and so does `findNativeDisplayPlatform` (libEGL recognises X11 displays itself).
#[repr(C)]
pub struct Imports {
    pub get_platform_display:
        Option<unsafe extern "C" fn(EGLenum, *mut c_void, *const EGLAttrib) -> EGLDisplay>,
    pub get_supports_api: Option<extern "C" fn(EGLenum) -> EGLBoolean>,
    pub get_vendor_string: Option<extern "C" fn(c_int) -> *const c_char>,
    pub get_proc_address: Option<ProcFn>,
    pub get_dispatch_address: Option<ProcFn>,
    pub set_dispatch_index: Option<unsafe extern "C" fn(*const c_char, c_int)>,
}

/// The ABI major version this library implements (`EGL_VENDOR_ABI_MAJOR_VERSION`).
const ABI_MAJOR: u32 = 0;

static EXPORTS: AtomicPtr<Exports> = AtomicPtr::new(std::ptr::null_mut());

/// libEGL's exports, once `__egl_Main` has run.
pub(crate) fn exports() -> Option<&'static Exports> {
    let table = EXPORTS.load(Ordering::Acquire);
    // SAFETY: set once from __egl_Main's argument, which libEGL keeps valid for as long
    // as the vendor is loaded (libeglabi.h); NULL before that.
    unsafe { table.as_ref() }
}

/// The vendor handshake: checks the ABI version and fills in the imports.
///
/// # Safety
/// `exports` and `imports` are libEGL's tables (or NULL, refused).
#[no_mangle]
pub unsafe extern "C" fn __egl_Main(
    version: u32,
    exports: *const Exports,
    vendor: *mut c_void,
    imports: *mut Imports,
) -> EGLBoolean {
    let _ = vendor;
    if version >> 16 != ABI_MAJOR || exports.is_null() || imports.is_null() {
        return EGL_FALSE;
    }
    EXPORTS.store(exports as *mut Exports, Ordering::Release);
    // SAFETY: `imports` points to libEGL's zeroed __EGLapiImports, at least as large as
    // the prefix written here (the required fields come first in every 0.x version).
    unsafe {
        (*imports).get_platform_display = Some(api::get_platform_display);
        (*imports).get_supports_api = Some(get_supports_api);
        (*imports).get_vendor_string = Some(get_vendor_string);
        (*imports).get_proc_address = Some(get_proc_address);
        (*imports).get_dispatch_address = Some(get_dispatch_address);
        (*imports).set_dispatch_index = Some(set_dispatch_index);
    }
    EGL_TRUE
}

extern "C" fn get_supports_api(api: EGLenum) -> EGLBoolean {
    (api == EGL_OPENGL_API).into()
}

/// `__EGL_VENDOR_STRING_PLATFORM_EXTENSIONS`, the one name libEGL asks for.
const VENDOR_STRING_PLATFORM_EXTENSIONS: c_int = 0;

extern "C" fn get_vendor_string(name: c_int) -> *const c_char {
    match name {
        VENDOR_STRING_PLATFORM_EXTENSIONS => api::PLATFORM_EXTENSIONS.as_ptr(),
        _ => std::ptr::null(),
    }
}

/// The name a C string holds, if it is one.
///
/// # Safety
/// `name` is NULL or NUL-terminated.
unsafe fn name_of<'a>(name: *const c_char) -> Option<&'a str> {
    if name.is_null() {
        return None;
    }
    // SAFETY: non-NULL and NUL-terminated (caller contract).
    unsafe { CStr::from_ptr(name) }.to_str().ok()
}

/// The EGL entry points by name, and softgl's GL functions.
///
/// # Safety
/// `name` is NULL or NUL-terminated.
unsafe extern "C" fn get_proc_address(name: *const c_char) -> *mut c_void {
    // SAFETY: forwarded caller contract.
    let Some(text) = (unsafe { name_of(name) }) else {
        return std::ptr::null_mut();
    };
    if let Some(f) = api::entry_point(text) {
        return f;
    }
    let anchor = __egl_Main as *const c_void;
    // SAFETY: the anchor is this library's own function; `name` is NUL-terminated.
    unsafe { softgl::winsys::own_symbol(anchor, CStr::from_ptr(name), &["gl"]) as *mut c_void }
}

/// The EGL extension functions libEGL has no dispatch stub of its own for, and which
/// take a handle this library can dispatch on: the device queries.
const DISPATCHED: [&str; 2] = ["eglQueryDeviceStringEXT", "eglQueryDeviceAttribEXT"];

/// The dispatch table index libEGL gave each of [`DISPATCHED`] (-1: none yet).
static DISPATCH_INDEX: [AtomicI32; 2] = [AtomicI32::new(-1), AtomicI32::new(-1)];

/// # Safety
/// `name` is NULL or NUL-terminated.
unsafe extern "C" fn get_dispatch_address(name: *const c_char) -> *mut c_void {
    // SAFETY: forwarded caller contract.
    match unsafe { name_of(name) } {
        Some("eglQueryDeviceStringEXT") => dispatch_query_device_string as *mut c_void,
        Some("eglQueryDeviceAttribEXT") => dispatch_query_device_attrib as *mut c_void,
        _ => std::ptr::null_mut(),
    }
}

/// # Safety
/// `name` is NULL or NUL-terminated.
unsafe extern "C" fn set_dispatch_index(name: *const c_char, index: c_int) {
    // SAFETY: forwarded caller contract.
    let Some(text) = (unsafe { name_of(name) }) else {
        return;
    };
    if let Some(slot) = DISPATCHED.iter().position(|&n| n == text) {
        DISPATCH_INDEX[slot].store(index, Ordering::Release);
    }
}

/// What every vendor dispatch stub does first (as libglvnd's `egldispatchstubs.c`):
/// finds the vendor that owns `device` and its function at dispatch slot `slot`, and
/// tells libEGL which vendor the call went to (so eglGetError asks that one). None, with
/// EGL_BAD_DEVICE_EXT recorded by libEGL, when no vendor owns the device.
fn fetch_by_device(device: EGLDeviceEXT, slot: usize) -> Option<*mut c_void> {
    let exports = exports()?;
    let set_error = |code| {
        if let Some(set) = exports.set_egl_error {
            // SAFETY: libEGL's export, called as its prototype says.
            unsafe { set(code) };
        }
    };
    // SAFETY: libEGL's exports, called as their prototypes say; `device` is only
    // looked up in libEGL's table, never dereferenced.
    unsafe {
        if let Some(init) = exports.thread_init {
            init();
        }
        let vendor = exports.get_vendor_from_device?(device);
        let index = DISPATCH_INDEX[slot].load(Ordering::Acquire);
        let function = match vendor.is_null() || index < 0 {
            true => std::ptr::null_mut(),
            false => exports.fetch_dispatch_entry?(vendor, index),
        };
        if function.is_null() {
            set_error(EGL_BAD_DEVICE_EXT);
            return None;
        }
        if exports.set_last_vendor?(vendor) == EGL_FALSE {
            return None;
        }
        Some(function)
    }
}

type QueryDeviceString = unsafe extern "C" fn(EGLDeviceEXT, EGLint) -> *const c_char;
type QueryDeviceAttrib = unsafe extern "C" fn(EGLDeviceEXT, EGLint, *mut EGLAttrib) -> EGLBoolean;

/// eglQueryDeviceStringEXT as libEGL hands it to programs: the device's vendor's.
unsafe extern "C" fn dispatch_query_device_string(
    device: EGLDeviceEXT,
    name: EGLint,
) -> *const c_char {
    let Some(function) = fetch_by_device(device, 0) else {
        return std::ptr::null();
    };
    // SAFETY: libEGL returned the owning vendor's eglQueryDeviceStringEXT, whose
    // prototype this is.
    unsafe { std::mem::transmute::<*mut c_void, QueryDeviceString>(function)(device, name) }
}

/// eglQueryDeviceAttribEXT as libEGL hands it to programs: the device's vendor's.
unsafe extern "C" fn dispatch_query_device_attrib(
    device: EGLDeviceEXT,
    attribute: EGLint,
    value: *mut EGLAttrib,
) -> EGLBoolean {
    let Some(function) = fetch_by_device(device, 1) else {
        return EGL_FALSE;
    };
    // SAFETY: as above, for eglQueryDeviceAttribEXT; `value` is passed through.
    unsafe {
        std::mem::transmute::<*mut c_void, QueryDeviceAttrib>(function)(device, attribute, value)
    }
}
