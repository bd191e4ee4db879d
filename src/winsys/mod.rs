//! Window systems: which context is current on this thread, and the drawables contexts
//! render for (OSMesa's caller-owned buffers). Contexts are shared handles so the C
//! boundary can look the current one up and a winsys can present its framebuffer.

pub mod osmesa;

use crate::state::Context;
use std::cell::RefCell;
use std::sync::{Arc, Mutex, MutexGuard, TryLockError};

/// A context as window systems and the C boundary hold it.
pub type ContextHandle = Arc<Mutex<Context>>;

/// The context current on this thread, locked for as long as it is current: GL calls
/// then reach it without any atomic operation (a context is current on at most one
/// thread, which the lock enforces). Measured: the per-call lock and unlock cost about
/// 14% of an immediate-mode lit-triangle frame.
struct Current {
    // Field order matters: the guard drops (unlocks) before the handle that owns the
    // mutex it borrows.
    guard: MutexGuard<'static, Context>,
    handle: ContextHandle,
}

thread_local! {
    static CURRENT: RefCell<Option<Current>> = const { RefCell::new(None) };
}

/// Locks a context that is not current on this thread, recovering it if an earlier
/// panic poisoned the lock (the boundary catches panics; the state stays usable).
/// Returns None when another thread has it current.
fn try_lock(context: &ContextHandle) -> Option<MutexGuard<'_, Context>> {
    match context.try_lock() {
        Ok(guard) => Some(guard),
        Err(TryLockError::Poisoned(poisoned)) => Some(poisoned.into_inner()),
        Err(TryLockError::WouldBlock) => None,
    }
}

/// Makes `context` current on this thread (None: release the current one). Returns
/// false, changing nothing, when the context is current on another thread.
pub fn set_current(context: Option<ContextHandle>) -> bool {
    // try_with: after this thread's locals are destroyed (atexit handlers, e.g.
    // freeglut's) there is no current context and nothing can become current.
    let releasing = context.is_none();
    let result = CURRENT.try_with(|current| {
        let mut current = current.borrow_mut();
        if let (Some(new), Some(old)) = (&context, current.as_ref()) {
            if Arc::ptr_eq(new, &old.handle) {
                return true;
            }
        }
        *current = None;
        let Some(handle) = context else {
            return true;
        };
        let Some(guard) = try_lock(&handle) else {
            return false;
        };
        // SAFETY: the guard borrows the mutex inside `handle`'s allocation. `Current`
        // keeps that Arc alive and drops the guard first, so the borrow never outlives
        // the mutex; 'static only hides that the two live in one struct.
        let guard = unsafe {
            std::mem::transmute::<MutexGuard<'_, Context>, MutexGuard<'static, Context>>(guard)
        };
        *current = Some(Current { guard, handle });
        true
    });
    result.unwrap_or(releasing)
}

/// The handle of the context current on this thread.
pub fn current() -> Option<ContextHandle> {
    CURRENT
        .try_with(|c| c.borrow().as_ref().map(|c| c.handle.clone()))
        .ok()
        .flatten()
}

/// Whether `context` is the one current on this thread.
pub fn is_current(context: &ContextHandle) -> bool {
    CURRENT
        .try_with(|c| {
            c.borrow()
                .as_ref()
                .is_some_and(|c| Arc::ptr_eq(&c.handle, context))
        })
        .unwrap_or(false)
}

/// Runs `f` on the current context, if any.
#[inline(always)]
pub fn with_current<R>(f: impl FnOnce(&mut Context) -> R) -> Option<R> {
    CURRENT
        .try_with(|c| c.borrow_mut().as_mut().map(|c| f(&mut c.guard)))
        .ok()
        .flatten()
}

/// Runs `f` on `context`: through this thread's hold when it is current here, else by
/// locking it. None when another thread has it current.
pub fn with_context<R>(context: &ContextHandle, f: impl FnOnce(&mut Context) -> R) -> Option<R> {
    if is_current(context) {
        return with_current(f);
    }
    try_lock(context).map(|mut guard| f(&mut guard))
}

/// The address of exported function `name` in the shared library that contains `anchor`
/// (one of that library's own functions), or NULL. Lets OSMesaGetProcAddress and
/// glXGetProcAddress answer for every exported GL function without a hand-kept table,
/// and only for this library's own exports: names must start with `prefixes`. The
/// suffixed names of an advertised extension's entry points give the core functions
/// (`state::extensions`).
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
        let mut symbol = libc::dlsym(handle, name.as_ptr());
        // An advertised extension's suffixed name is the core function.
        if symbol.is_null() {
            let core = crate::state::extensions::core_name(text);
            if let Some(core) = core.and_then(|c| std::ffi::CString::new(c).ok()) {
                symbol = libc::dlsym(handle, core.as_ptr());
            }
        }
        libc::dlclose(handle);
        symbol
    }
}
