//! `libOSMesa.so.8`: every GL entry point (from `softgl::abi`) plus the OSMesa API, with
//! Mesa's signatures and constants. Context logic lives in `softgl::winsys::osmesa`; this
//! file converts C arguments and guards against bad handles and panics.
#![allow(non_camel_case_types, non_snake_case)]

pub use softgl::abi;
use softgl::types::*;
use softgl::winsys::osmesa::*;
use softgl::winsys::{self, own_symbol};
use std::cell::Cell;
use std::ffi::{c_char, c_int, c_uint, c_void, CStr};
use std::sync::Mutex;

/// The opaque context type of `<GL/osmesa.h>`.
pub struct osmesa_context {
    inner: OsMesaContext,
}

pub type OSMesaContext = *mut osmesa_context;
pub type OSMESAproc = Option<unsafe extern "C" fn()>;

/// Every context created and not yet destroyed, so a stale or garbage handle from C is
/// refused instead of dereferenced.
static LIVE: Mutex<Vec<usize>> = Mutex::new(Vec::new());

thread_local! {
    static CURRENT: Cell<usize> = const { Cell::new(0) };
}

fn live() -> std::sync::MutexGuard<'static, Vec<usize>> {
    LIVE.lock().unwrap_or_else(|p| p.into_inner())
}

/// Runs `f` for OSMesa function `name` on the context behind `handle` if it is live;
/// `default` otherwise or on panic (see `softgl::abi::guard`).
fn with_handle<R>(
    name: &str,
    handle: OSMesaContext,
    default: R,
    f: impl FnOnce(&osmesa_context) -> R,
) -> R {
    guard(name, default, || {
        let registry = live();
        if handle.is_null() || !registry.contains(&(handle as usize)) {
            return None;
        }
        // SAFETY: the handle is in LIVE, so it came from Box::into_raw in create() and
        // has not been freed (destroy removes it under the same lock, which we hold).
        let context = unsafe { &*handle };
        Some(f(context))
    })
}

/// Runs `f` for OSMesa function `name`; `default` when it gives None or panics.
fn guard<R>(name: &str, default: R, f: impl FnOnce() -> Option<R>) -> R {
    abi::guard(name, f, || None).unwrap_or(default)
}

/// Creates a context from `attribs`, or NULL saying why under SOFTGL_DEBUG.
fn create(name: &str, attribs: impl FnOnce() -> Result<ContextAttribs, String>) -> OSMesaContext {
    guard(name, std::ptr::null_mut(), || {
        let inner = attribs()
            .and_then(|a| a.create())
            .map_err(|why| softgl::state::error::note(name, &format!("NULL: {why}")))
            .ok()?;
        let handle = Box::into_raw(Box::new(osmesa_context { inner }));
        live().push(handle as usize);
        Some(handle)
    })
}

#[no_mangle]
pub extern "C" fn OSMesaCreateContext(format: GLenum, sharelist: OSMesaContext) -> OSMesaContext {
    OSMesaCreateContextExt(format, 24, 8, 0, sharelist)
}

#[no_mangle]
pub extern "C" fn OSMesaCreateContextExt(
    format: GLenum,
    depthBits: GLint,
    stencilBits: GLint,
    accumBits: GLint,
    _sharelist: OSMesaContext,
) -> OSMesaContext {
    create("OSMesaCreateContextExt", || {
        ContextAttribs::parse([
            (OSMESA_FORMAT, format as GLint),
            (OSMESA_DEPTH_BITS, depthBits),
            (OSMESA_STENCIL_BITS, stencilBits),
            (OSMESA_ACCUM_BITS, accumBits),
        ])
    })
}

/// # Safety
/// `attribList` is NULL or a list of (name, value) pairs ending with 0.
#[no_mangle]
pub unsafe extern "C" fn OSMesaCreateContextAttribs(
    attribList: *const c_int,
    _sharelist: OSMesaContext,
) -> OSMesaContext {
    create("OSMesaCreateContextAttribs", || {
        let mut pairs = Vec::new();
        if !attribList.is_null() {
            let mut i = 0;
            // SAFETY: the list is 0-terminated at a name position; each name has a
            // value. The bound keeps a list missing its terminator from running away.
            while i < 2 * 1024 {
                let name = unsafe { *attribList.add(i) };
                if name == 0 {
                    break;
                }
                pairs.push((name, unsafe { *attribList.add(i + 1) }));
                i += 2;
            }
        }
        ContextAttribs::parse(pairs)
    })
}

// The handle is only dereferenced after it is found in LIVE, so any pointer is safe here.
#[allow(clippy::not_unsafe_ptr_arg_deref)]
#[no_mangle]
pub extern "C" fn OSMesaDestroyContext(ctx: OSMesaContext) {
    guard("OSMesaDestroyContext", (), || {
        let mut registry = live();
        let slot = registry.iter().position(|&h| h == ctx as usize && h != 0)?;
        registry.swap_remove(slot);
        drop(registry);
        if CURRENT.with(Cell::get) == ctx as usize {
            CURRENT.with(|c| c.set(0));
            winsys::set_current(None);
        }
        // SAFETY: the handle was live (from Box::into_raw) and is now out of LIVE, so no
        // other call can reach it; this is the only free.
        drop(unsafe { Box::from_raw(ctx) });
        Some(())
    })
}

#[no_mangle]
pub extern "C" fn OSMesaMakeCurrent(
    ctx: OSMesaContext,
    buffer: *mut c_void,
    type_: GLenum,
    width: GLsizei,
    height: GLsizei,
) -> GLboolean {
    if ctx.is_null() && buffer.is_null() {
        return guard("OSMesaMakeCurrent", 0, || {
            CURRENT.with(|c| c.set(0));
            winsys::set_current(None);
            Some(1)
        });
    }
    with_handle("OSMesaMakeCurrent", ctx, 0, |c| {
        let refuse = |why: &str| {
            softgl::state::error::note("OSMesaMakeCurrent", &format!("GL_FALSE: {why}"));
            0
        };
        if let Err(why) = c.inner.bind(buffer as usize, type_, width, height) {
            return refuse(&why);
        }
        if !winsys::set_current(Some(c.inner.context.clone())) {
            return refuse("the context is current on another thread");
        }
        CURRENT.with(|cur| cur.set(ctx as usize));
        1
    })
}

#[no_mangle]
pub extern "C" fn OSMesaGetCurrentContext() -> OSMesaContext {
    let handle = CURRENT.with(Cell::get) as OSMesaContext;
    with_handle(
        "OSMesaGetCurrentContext",
        handle,
        std::ptr::null_mut(),
        |_| handle,
    )
}

fn with_current<R>(name: &str, default: R, f: impl FnOnce(&osmesa_context) -> R) -> R {
    with_handle(name, OSMesaGetCurrentContext(), default, f)
}

#[no_mangle]
pub extern "C" fn OSMesaPixelStore(pname: GLint, value: GLint) {
    with_current("OSMesaPixelStore", (), |c| {
        let mut b = c.inner.binding.lock().unwrap_or_else(|p| p.into_inner());
        match pname {
            OSMESA_ROW_LENGTH if value >= 0 => b.row_length = value,
            OSMESA_Y_UP => b.y_up = value != 0,
            _ => eprintln!("softgl: OSMesaPixelStore: invalid pname 0x{pname:X} or value {value}"),
        }
    })
}

/// # Safety
/// `value` is NULL or points to one writable GLint.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: GLint, value: *mut GLint) {
    let answer = match pname {
        OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT => Some(MAX_SIZE),
        _ => with_current("OSMesaGetIntegerv", None, |c| {
            let b = *c.inner.binding.lock().unwrap_or_else(|p| p.into_inner());
            match pname {
                OSMESA_WIDTH => Some(b.width),
                OSMESA_HEIGHT => Some(b.height),
                OSMESA_FORMAT => Some(c.inner.format as GLint),
                OSMESA_TYPE => Some(b.ty as GLint),
                OSMESA_ROW_LENGTH => Some(b.row_length),
                OSMESA_Y_UP => Some(b.y_up.into()),
                _ => None,
            }
        }),
    };
    match answer {
        // SAFETY: non-NULL and points to one GLint (caller contract).
        Some(v) if !value.is_null() => unsafe { value.write_unaligned(v) },
        Some(_) => {}
        None => eprintln!("softgl: OSMesaGetIntegerv: invalid pname 0x{pname:X}"),
    }
}

/// Writes `values` to the out-pointers that are not NULL.
///
/// # Safety
/// Each pointer is NULL or points to one writable value of its type.
unsafe fn write_out(
    ints: [(*mut GLint, GLint); 3],
    buffer: *mut *mut c_void,
    address: *mut c_void,
) {
    for (p, v) in ints {
        if !p.is_null() {
            // SAFETY: caller contract.
            unsafe { p.write_unaligned(v) };
        }
    }
    if !buffer.is_null() {
        // SAFETY: caller contract.
        unsafe { buffer.write_unaligned(address) };
    }
}

/// # Safety
/// The out-pointers are NULL or point to writable values.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetDepthBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    bytesPerValue: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    let depth = with_handle("OSMesaGetDepthBuffer", c, None, |c| c.inner.copy_depth());
    let (w, h, bytes, address) = depth.unwrap_or((0, 0, 0, std::ptr::null_mut()));
    // SAFETY: forwarded caller contract.
    unsafe {
        write_out(
            [(width, w), (height, h), (bytesPerValue, bytes)],
            buffer,
            address as *mut c_void,
        )
    };
    GLboolean::from(depth.is_some())
}

/// # Safety
/// The out-pointers are NULL or point to writable values.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetColorBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    format: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    let found = with_handle("OSMesaGetColorBuffer", c, None, |c| {
        // Deliver pending rendering, so the buffer handed out is up to date.
        winsys::with_context(&c.inner.context, |ctx| ctx.present());
        let b = *c.inner.binding.lock().unwrap_or_else(|p| p.into_inner());
        (b.address != 0).then_some((b.width, b.height, c.inner.format as GLint, b.address))
    });
    let (w, h, f, address) = found.unwrap_or((0, 0, 0, 0));
    // SAFETY: forwarded caller contract.
    unsafe {
        write_out(
            [(width, w), (height, h), (format, f)],
            buffer,
            address as *mut c_void,
        )
    };
    GLboolean::from(found.is_some())
}

/// # Safety
/// `funcName` is NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetProcAddress(funcName: *const c_char) -> OSMESAproc {
    if funcName.is_null() {
        return None;
    }
    // SAFETY: non-NULL and NUL-terminated (caller contract).
    let name = unsafe { CStr::from_ptr(funcName) };
    let anchor = OSMesaGetProcAddress as *const c_void;
    // SAFETY: the anchor is this library's own function.
    let symbol = unsafe { own_symbol(anchor, name, &["gl", "OSMesa"]) };
    // SAFETY: the symbol is one of this library's exported functions (or NULL, which maps
    // to None through the Option niche).
    unsafe { std::mem::transmute::<*const c_void, OSMESAproc>(symbol) }
}

#[no_mangle]
pub extern "C" fn OSMesaColorClamp(enable: GLboolean) {
    // softgl's colour buffers are 8-bit fixed point, where colours are always clamped
    // (Mesa's GL_FIXED_ONLY for unclamped requests behaves the same for them).
    let _ = enable;
}

/// # Safety
/// `filter` is NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn OSMesaPostprocess(
    osmesa: OSMesaContext,
    filter: *const c_char,
    enable_value: c_uint,
) {
    let _ = (osmesa, enable_value);
    if !filter.is_null() {
        // SAFETY: non-NULL and NUL-terminated (caller contract).
        let name = unsafe { CStr::from_ptr(filter) };
        eprintln!("softgl: OSMesaPostprocess: filter {name:?} is not supported; ignored");
    }
}
