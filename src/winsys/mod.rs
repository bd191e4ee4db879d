//! Window systems: which context is current on this thread, and the drawables contexts
//! render for (OSMesa's caller-owned buffers). Contexts are shared handles so the C
//! boundary can look the current one up and a winsys can present its framebuffer.

pub mod osmesa;

use crate::state::Context;
use std::cell::RefCell;
use std::sync::{Arc, Mutex, MutexGuard};

/// A context as window systems and the C boundary hold it.
pub type ContextHandle = Arc<Mutex<Context>>;

thread_local! {
    static CURRENT: RefCell<Option<ContextHandle>> = const { RefCell::new(None) };
}

/// Makes `context` current on this thread (None: no context).
pub fn set_current(context: Option<ContextHandle>) {
    CURRENT.with(|c| *c.borrow_mut() = context);
}

pub fn current() -> Option<ContextHandle> {
    CURRENT.with(|c| c.borrow().clone())
}

/// Locks a context, recovering it if an earlier panic poisoned the lock (the boundary
/// catches panics; the state stays usable).
pub fn lock(context: &ContextHandle) -> MutexGuard<'_, Context> {
    context
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Runs `f` on the current context, if any.
pub fn with_current<R>(f: impl FnOnce(&mut Context) -> R) -> Option<R> {
    CURRENT.with(|c| c.borrow().as_ref().map(|handle| f(&mut lock(handle))))
}

/// The address of exported function `name` in the shared library that contains `anchor`
/// (one of that library's own functions), or NULL. Lets OSMesaGetProcAddress (and later
/// glXGetProcAddress) answer for every exported GL function without a hand-kept table,
/// and only for this library's own exports: names must start with `prefixes`.
///
/// # Safety
/// `anchor` is an address inside a loaded shared object (a function of it).
pub unsafe fn own_symbol(
    anchor: *const libc::c_void,
    name: &std::ffi::CStr,
    prefixes: &[&str],
) -> *const libc::c_void {
    let Ok(text) = name.to_str() else {
        return std::ptr::null();
    };
    if !prefixes.iter().any(|p| text.starts_with(p)) {
        return std::ptr::null();
    }
    // SAFETY: dladdr only reads the process's link map; `info` is a plain out-struct.
    let mut info: libc::Dl_info = unsafe { std::mem::zeroed() };
    if unsafe { libc::dladdr(anchor, &mut info) } == 0 || info.dli_fname.is_null() {
        return std::ptr::null();
    }
    // SAFETY: dli_fname names a library already loaded (RTLD_NOLOAD never loads one);
    // the handle only adds a reference, released right after the lookup.
    unsafe {
        let handle = libc::dlopen(info.dli_fname, libc::RTLD_NOW | libc::RTLD_NOLOAD);
        if handle.is_null() {
            return std::ptr::null();
        }
        let symbol = libc::dlsym(handle, name.as_ptr());
        libc::dlclose(handle);
        symbol
    }
}
