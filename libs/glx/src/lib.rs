//! `libGLX_softgl.so.0`: softgl as a libglvnd GLX vendor library (issue #18).
//!
//! With libglvnd, programs link `libGL.so.1` or `libOpenGL.so.0` + `libGLX.so.0`, which
//! are glvnd's dispatchers. For each X screen, `libGLX` picks a vendor — with
//! `__GLX_VENDOR_LIBRARY_NAME=softgl` this one, found as `libGLX_softgl.so.0` on the
//! loader path — dlopens it and calls its `__glx_Main` with the ABI version
//! (`<glvnd/libglxabi.h>`, 1.0 in libglvnd 1.6), libGLX's exports and the table of
//! imports the vendor fills in:
//!
//! - `getProcAddress`: the GLX 1.4 functions (libGLX asks for each of its static table
//!   at load, and refuses a vendor that lacks one), `glXCreateContextAttribsARB` (which
//!   libGLX dispatches itself, by config), the swap-control functions, and every GL
//!   function. libGLX builds the vendor's GL dispatch table from it
//!   (`__glDispatchCreateTable`) and makes that table current in libGLdispatch at
//!   `glXMakeCurrent`; the `gl*` stubs of libGL / libOpenGL then call softgl's functions,
//!   which use softgl's own current context (the GLX code makes it current).
//! - `getDispatchAddress` / `setDispatchIndex`: dispatch stubs for the GLX extension
//!   functions libGLX has none of its own for (GLX_EXT_swap_control,
//!   GLX_MESA_swap_control). A program's `glXGetProcAddress("glXSwapIntervalEXT")` gets
//!   the stub, which finds the vendor owning the drawable (or the current context)
//!   through libGLX's exports and calls that vendor's function.
//! - `isScreenSupported`: every screen softgl makes configs for (TrueColor visuals).
//!
//! The GLX implementation is the stand-alone libGL's (`softgl_gl::glx`, linked in); its
//! `glX*` functions are reached only through the table below, and the process's `glX*`
//! names stay libGLX's (this library is dlopened RTLD_LOCAL and binds its own calls to
//! itself). libGLX answers glXGetCurrentContext / Drawable / Display, glXQueryExtension
//! and glXQueryVersion, and glXGetProcAddress itself.
#![allow(non_snake_case)]

pub use softgl::abi;
pub use softgl_gl::glx;

use glx::consts::GLX_BAD_CONTEXT;
use glx::types::{__GLXextFuncPtr, Bool, Display, GLXContext, GLXDrawable};
use softgl::types::GLubyte;
use std::ffi::{c_int, c_uint, c_void, CStr};
use std::sync::atomic::{AtomicI32, AtomicPtr, Ordering};

/// libGLX's opaque per-vendor record (`__GLXvendorInfo`).
type VendorInfo = *mut c_void;

/// `__GLXapiExports` (`<glvnd/libglxabi.h>`): the functions libGLX gives its vendors,
/// for their dispatch stubs. Only the fields up to the last one used are spelled out
/// with their types; the rest keep the layout.
#[repr(C)]
pub struct Exports {
    pub get_dyn_dispatch: Option<unsafe extern "C" fn(*mut Display, c_int) -> VendorInfo>,
    pub get_current_dyn_dispatch: Option<unsafe extern "C" fn() -> VendorInfo>,
    pub fetch_dispatch_entry: Option<unsafe extern "C" fn(VendorInfo, c_int) -> __GLXextFuncPtr>,
    pub get_current_context: Option<unsafe extern "C" fn() -> GLXContext>,
    pub add_vendor_context_mapping: *const c_void,
    pub remove_vendor_context_mapping: *const c_void,
    pub vendor_from_context: *const c_void,
    pub add_vendor_fbconfig_mapping: *const c_void,
    pub remove_vendor_fbconfig_mapping: *const c_void,
    pub vendor_from_fbconfig: *const c_void,
    pub add_vendor_drawable_mapping: *const c_void,
    pub remove_vendor_drawable_mapping: *const c_void,
    pub vendor_from_drawable: Option<unsafe extern "C" fn(*mut Display, GLXDrawable) -> VendorInfo>,
}

type ProcFn = unsafe extern "C" fn(*const GLubyte) -> *mut c_void;

/// `__GLXapiImports`: what the vendor fills in. libGLX allocates it zeroed; the optional
/// callbacks (error notification, entry-point patching, a speed-up no vendor may rely
/// on) stay NULL.
#[repr(C)]
pub struct Imports {
    pub is_screen_supported: Option<unsafe extern "C" fn(*mut Display, c_int) -> Bool>,
    pub get_proc_address: Option<ProcFn>,
    pub get_dispatch_address: Option<ProcFn>,
    pub set_dispatch_index: Option<unsafe extern "C" fn(*const GLubyte, c_int)>,
}

/// The ABI major version this library implements (`GLX_VENDOR_ABI_MAJOR_VERSION`).
const ABI_MAJOR: u32 = 1;

static EXPORTS: AtomicPtr<Exports> = AtomicPtr::new(std::ptr::null_mut());

/// libGLX's exports, once `__glx_Main` has run.
fn exports() -> Option<&'static Exports> {
    let table = EXPORTS.load(Ordering::Acquire);
    // SAFETY: set once from __glx_Main's argument, which libGLX keeps valid for as long
    // as the vendor is loaded (libglxabi.h); NULL before that.
    unsafe { table.as_ref() }
}

/// The vendor handshake: checks the ABI version and fills in the imports.
///
/// # Safety
/// `exports` and `imports` are libGLX's tables (or NULL, refused).
#[no_mangle]
pub unsafe extern "C" fn __glx_Main(
    version: u32,
    exports: *const Exports,
    vendor: VendorInfo,
    imports: *mut Imports,
) -> Bool {
    let _ = vendor;
    if version >> 16 != ABI_MAJOR || exports.is_null() || imports.is_null() {
        return 0;
    }
    EXPORTS.store(exports as *mut Exports, Ordering::Release);
    // SAFETY: `imports` points to libGLX's zeroed __GLXapiImports, whose first four
    // fields (the required ones) are written here.
    unsafe {
        (*imports).is_screen_supported = Some(is_screen_supported);
        (*imports).get_proc_address = Some(get_proc_address);
        (*imports).get_dispatch_address = Some(get_dispatch_address);
        (*imports).set_dispatch_index = Some(set_dispatch_index);
    }
    1
}

/// Whether softgl renders on `screen`: it has configs there (a TrueColor visual).
unsafe extern "C" fn is_screen_supported(dpy: *mut Display, screen: c_int) -> Bool {
    softgl::abi::guard(
        "isScreenSupported",
        || {
            let Some(x) = (!dpy.is_null()).then(glx::xlib::xlib).flatten() else {
                return 0;
            };
            // SAFETY: libGLX passes an open display.
            Bool::from(!unsafe { glx::config::configs(x, dpy, screen) }.is_empty())
        },
        || 0,
    )
}

/// The name a C string holds, if it is one.
///
/// # Safety
/// `name` is NULL or NUL-terminated.
unsafe fn name_of<'a>(name: *const GLubyte) -> Option<&'a CStr> {
    // SAFETY: non-NULL and NUL-terminated (caller contract).
    (!name.is_null()).then(|| unsafe { CStr::from_ptr(name.cast()) })
}

/// The GLX functions this vendor implements, by name: libGLX's static table (GLX 1.4),
/// glXCreateContextAttribsARB, and the extension functions of [`DISPATCHED`].
fn glx_function(name: &[u8]) -> Option<*mut c_void> {
    macro_rules! table {
        ($($f:ident)*) => {
            match name {
                $(n if n == stringify!($f).as_bytes() => Some(glx::$f as *mut c_void),)*
                _ => None,
            }
        };
    }
    table! {
        glXChooseVisual glXCopyContext glXCreateContext glXCreateGLXPixmap
        glXDestroyContext glXDestroyGLXPixmap glXGetConfig glXIsDirect glXMakeCurrent
        glXSwapBuffers glXUseXFont glXWaitGL glXWaitX glXQueryServerString
        glXGetClientString glXQueryExtensionsString glXChooseFBConfig glXCreateNewContext
        glXCreatePbuffer glXCreatePixmap glXCreateWindow glXDestroyPbuffer glXDestroyPixmap
        glXDestroyWindow glXGetFBConfigAttrib glXGetFBConfigs glXGetSelectedEvent
        glXGetVisualFromFBConfig glXMakeContextCurrent glXQueryContext glXQueryDrawable
        glXSelectEvent glXCreateContextAttribsARB glXSwapIntervalEXT glXSwapIntervalMESA
        glXGetSwapIntervalMESA
    }
}

/// The GLX functions by name, and softgl's GL functions.
///
/// # Safety
/// `name` is NULL or NUL-terminated.
unsafe extern "C" fn get_proc_address(name: *const GLubyte) -> *mut c_void {
    // SAFETY: forwarded caller contract.
    let Some(name) = (unsafe { name_of(name) }) else {
        return std::ptr::null_mut();
    };
    if name.to_bytes().starts_with(b"glX") {
        return glx_function(name.to_bytes()).unwrap_or(std::ptr::null_mut());
    }
    let anchor = __glx_Main as *const c_void;
    // SAFETY: the anchor is this library's own function; `name` is NUL-terminated.
    unsafe { softgl::winsys::own_symbol(anchor, name, &["gl"]) as *mut c_void }
}

/// The GLX extension functions libGLX has no dispatch stub of its own for.
const DISPATCHED: [&str; 3] = [
    "glXSwapIntervalEXT",
    "glXSwapIntervalMESA",
    "glXGetSwapIntervalMESA",
];

/// The dispatch table index libGLX gave each of [`DISPATCHED`] (-1: none yet).
static DISPATCH_INDEX: [AtomicI32; 3] =
    [AtomicI32::new(-1), AtomicI32::new(-1), AtomicI32::new(-1)];

/// # Safety
/// `name` is NULL or NUL-terminated.
unsafe extern "C" fn get_dispatch_address(name: *const GLubyte) -> *mut c_void {
    // SAFETY: forwarded caller contract.
    let name = unsafe { name_of(name) }.and_then(|n| n.to_str().ok());
    match name {
        Some("glXSwapIntervalEXT") => dispatch_swap_interval_ext as *mut c_void,
        Some("glXSwapIntervalMESA") => dispatch_swap_interval_mesa as *mut c_void,
        Some("glXGetSwapIntervalMESA") => dispatch_get_swap_interval_mesa as *mut c_void,
        _ => std::ptr::null_mut(),
    }
}

/// # Safety
/// `name` is NULL or NUL-terminated.
unsafe extern "C" fn set_dispatch_index(name: *const GLubyte, index: c_int) {
    // SAFETY: forwarded caller contract.
    let Some(name) = (unsafe { name_of(name) }).and_then(|n| n.to_str().ok()) else {
        return;
    };
    if let Some(slot) = DISPATCHED.iter().position(|&n| n == name) {
        DISPATCH_INDEX[slot].store(index, Ordering::Release);
    }
}

/// What each dispatch stub does first (as libglvnd's GLX dispatch stubs do): the
/// function at dispatch slot `slot` of the vendor `find` returns from libGLX's exports
/// (the drawable's vendor, or the current context's). None when there is no such vendor
/// or it lacks the function.
fn fetch(slot: usize, find: impl FnOnce(&Exports) -> VendorInfo) -> Option<unsafe extern "C" fn()> {
    let exports = exports()?;
    let vendor = find(exports);
    let index = DISPATCH_INDEX[slot].load(Ordering::Acquire);
    if vendor.is_null() || index < 0 {
        return None;
    }
    // SAFETY: libGLX's export, called with a vendor it returned and an index it gave.
    unsafe { exports.fetch_dispatch_entry?(vendor, index) }
}

/// The current context's vendor, from libGLX.
fn current_vendor(exports: &Exports) -> VendorInfo {
    match exports.get_current_dyn_dispatch {
        // SAFETY: libGLX's export, as its prototype says.
        Some(current) => unsafe { current() },
        None => std::ptr::null_mut(),
    }
}

type SwapIntervalExt = unsafe extern "C" fn(*mut Display, GLXDrawable, c_int);
type SwapIntervalMesa = unsafe extern "C" fn(c_uint) -> c_int;
type GetSwapIntervalMesa = unsafe extern "C" fn() -> c_int;

/// glXSwapIntervalEXT as libGLX hands it to programs: the drawable's vendor's.
unsafe extern "C" fn dispatch_swap_interval_ext(
    dpy: *mut Display,
    drawable: GLXDrawable,
    interval: c_int,
) {
    let function = fetch(0, |exports| match exports.vendor_from_drawable {
        // SAFETY: libGLX's export; it only looks the display and XID up.
        Some(find) if !dpy.is_null() => unsafe { find(dpy, drawable) },
        _ => std::ptr::null_mut(),
    });
    if let Some(function) = function {
        // SAFETY: the vendor's glXSwapIntervalEXT, whose prototype this is.
        unsafe {
            std::mem::transmute::<unsafe extern "C" fn(), SwapIntervalExt>(function)(
                dpy, drawable, interval,
            )
        }
    }
}

/// glXSwapIntervalMESA as libGLX hands it to programs: the current context's vendor's.
unsafe extern "C" fn dispatch_swap_interval_mesa(interval: c_uint) -> c_int {
    match fetch(1, current_vendor) {
        // SAFETY: the vendor's glXSwapIntervalMESA, whose prototype this is.
        Some(f) => unsafe {
            std::mem::transmute::<unsafe extern "C" fn(), SwapIntervalMesa>(f)(interval)
        },
        None => GLX_BAD_CONTEXT,
    }
}

/// glXGetSwapIntervalMESA as libGLX hands it to programs: the current context's vendor's.
unsafe extern "C" fn dispatch_get_swap_interval_mesa() -> c_int {
    match fetch(2, current_vendor) {
        // SAFETY: the vendor's glXGetSwapIntervalMESA, whose prototype this is.
        Some(f) => unsafe {
            std::mem::transmute::<unsafe extern "C" fn(), GetSwapIntervalMesa>(f)()
        },
        None => 0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_glx_function_libglx_asks_for_is_there() {
        for name in [
            "glXChooseVisual",
            "glXSelectEvent",
            "glXCreateContextAttribsARB",
        ]
        .iter()
        .chain(DISPATCHED.iter())
        {
            assert!(glx_function(name.as_bytes()).is_some(), "{name}");
        }
        assert!(glx_function(b"glXGetProcAddress").is_none());
    }

    #[test]
    fn only_the_extension_functions_have_dispatch_stubs() {
        for name in DISPATCHED {
            let c = std::ffi::CString::new(name).unwrap();
            // SAFETY: a NUL-terminated string.
            assert!(!unsafe { get_dispatch_address(c.as_ptr().cast()) }.is_null());
        }
        // SAFETY: a NUL-terminated string, and NULL.
        unsafe {
            assert!(get_dispatch_address(c"glXMakeCurrent".as_ptr().cast()).is_null());
            assert!(get_dispatch_address(std::ptr::null()).is_null());
        }
    }
}
