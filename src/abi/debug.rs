//! GL_KHR_debug's entry points (desktop GL's unsuffixed names; `glXGetProcAddress` and
//! the others also give them for the KHR-suffixed ones). None is compiled into display
//! lists: the spec names four that are not, and Mesa compiles none of them.
//!
//! The program's callback is called here, by [`deliver`], once the boundary has let go
//! of the context (see [`super::gl_or`]).

use super::{gl, write_array};
use crate::state::debug::{Pending, MAX_MESSAGE_LENGTH};
use crate::state::GlError;
use crate::types::*;
use std::ffi::{c_char, c_void};

/// Calls the program's callback for each message, in order, then records `held` (the
/// GL error the messages report, kept from glGetError until now) on the context that
/// was current, unless an error the callbacks caused came first.
#[cold]
#[inline(never)]
pub fn deliver(pending: Vec<Pending>, held: Option<GlError>) {
    let context = held.as_ref().and_then(|_| crate::winsys::current());
    for p in pending {
        let m = &p.message;
        let length = m.length() as GLsizei;
        // SAFETY: the program gave this function as a GLDEBUGPROC (glDebugMessageCallback's
        // contract); the text is NUL-terminated and lives until the call returns; the
        // user parameter is the pointer it gave, handed back untouched.
        unsafe {
            (p.callback)(
                m.source,
                m.kind,
                m.id,
                m.severity,
                length,
                m.text_with_nul().as_ptr().cast(),
                p.user_param as *const c_void,
            )
        };
    }
    if let (Some(error), Some(context)) = (held, context) {
        crate::winsys::with_context(&context, |c| {
            c.error.get_or_insert(error);
        });
    }
}

/// The bytes of a string argument: `length` of them, or up to its NUL when `length` is
/// negative; NULL reads as empty. With `max`, a `length` of `max` or more reads as
/// empty and a NUL-terminated string stops at `max` bytes (Mesa reads no further
/// before it reports the length as too long); without it, everything is read, as
/// Mesa reads a label.
///
/// # Safety
/// `text` is NULL, or points to `length` readable bytes, or (when `length` is negative)
/// to a NUL-terminated string, which outlive `'a`.
unsafe fn read_text<'a>(text: *const c_char, length: GLsizei, max: Option<usize>) -> &'a [u8] {
    if text.is_null() {
        return &[];
    }
    let bytes = text.cast::<u8>();
    if let Ok(length) = usize::try_from(length) {
        if max.is_some_and(|max| length >= max) {
            return &[];
        }
        // SAFETY: `length` readable bytes (caller contract).
        return unsafe { std::slice::from_raw_parts(bytes, length) };
    }
    let Some(max) = max else {
        // SAFETY: NUL-terminated (caller contract).
        return unsafe { std::ffi::CStr::from_ptr(text) }.to_bytes();
    };
    let mut len = 0;
    // SAFETY: NUL-terminated (caller contract): no byte past the NUL is read.
    while len < max && unsafe { bytes.add(len).read() } != 0 {
        len += 1;
    }
    // SAFETY: the `len` bytes just read.
    unsafe { std::slice::from_raw_parts(bytes, len) }
}

/// Writes `text` into a `buf_size`-byte buffer as glGetObjectLabel does (truncated,
/// NUL-terminated) and its written length to `length`; with no buffer or a bufSize of
/// 0, nothing is written and `length` is the whole label's, as Mesa's.
///
/// # Safety
/// `label` is NULL or has room for `buf_size` bytes; `length` is NULL or writable.
unsafe fn write_label(text: &[u8], buf_size: GLsizei, length: *mut GLsizei, label: *mut c_char) {
    let mut written = text.len();
    if !label.is_null() && buf_size > 0 {
        written = written.min(buf_size as usize - 1);
        let bytes = text[..written].iter().copied().chain([0]);
        // SAFETY: room for buf_size bytes (caller contract); written + 1 <= buf_size.
        unsafe { write_array(label.cast::<u8>(), bytes) };
    }
    // SAFETY: NULL or writable (caller contract).
    unsafe { write_array(length, [written as GLsizei]) };
}

/// # Safety
/// `callback` is NULL or a GLDEBUGPROC; `user_param` is any pointer (never read).
#[no_mangle]
pub unsafe extern "C" fn glDebugMessageCallback(
    // GLDEBUGPROC, written out: a typedef of it here would clash with glext.h's.
    callback: Option<
        unsafe extern "C" fn(GLenum, GLenum, GLuint, GLenum, GLsizei, *const c_char, *const c_void),
    >,
    user_param: *const c_void,
) {
    gl("glDebugMessageCallback", |c| {
        c.debug_message_callback(callback, user_param as usize)
    })
}

/// # Safety
/// `ids` is NULL or points to `count` IDs (read only when the call is valid).
#[no_mangle]
pub unsafe extern "C" fn glDebugMessageControl(
    source: GLenum,
    type_: GLenum,
    severity: GLenum,
    count: GLsizei,
    ids: *const GLuint,
    enabled: GLboolean,
) {
    // Read once the arguments are valid (a NULL array as none).
    let read = || {
        let n = if ids.is_null() {
            0
        } else {
            count.max(0) as usize
        };
        let mut out = crate::memory::with_capacity(n)?;
        // SAFETY: `count` readable IDs (caller contract); unaligned reads keep odd C
        // pointers safe.
        out.extend((0..n).map(|i| unsafe { ids.add(i).read_unaligned() }));
        Ok(out)
    };
    gl("glDebugMessageControl", |c| {
        c.debug_message_control(source, type_, severity, count, read, enabled != 0)
    })
}

/// # Safety
/// `buf` is NULL, `length` readable bytes, or NUL-terminated when `length` is negative.
#[no_mangle]
pub unsafe extern "C" fn glDebugMessageInsert(
    source: GLenum,
    type_: GLenum,
    id: GLuint,
    severity: GLenum,
    length: GLsizei,
    buf: *const c_char,
) {
    // SAFETY: forwarded caller contract.
    let text = unsafe { read_text(buf, length, Some(MAX_MESSAGE_LENGTH)) };
    gl("glDebugMessageInsert", |c| {
        c.debug_message_insert(source, type_, id, severity, length, text)
    })
}

/// # Safety
/// Each array is NULL or has room for `count` values; `message_log` is NULL or has room
/// for `buf_size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glGetDebugMessageLog(
    count: GLuint,
    buf_size: GLsizei,
    sources: *mut GLenum,
    types: *mut GLenum,
    ids: *mut GLuint,
    severities: *mut GLenum,
    lengths: *mut GLsizei,
    message_log: *mut c_char,
) -> GLuint {
    gl("glGetDebugMessageLog", |c| {
        c.debug_message_log(count, buf_size, !message_log.is_null(), |i, m, offset| {
            /// Element `i` of a program's array, or NULL when it gave none.
            fn at<T>(array: *mut T, i: usize) -> *mut T {
                if array.is_null() {
                    array
                } else {
                    array.wrapping_add(i)
                }
            }
            // SAFETY: each array NULL or with room for `count` values, i < count; the
            // log with room for buf_size bytes, which the core keeps offset + text within.
            unsafe {
                write_array(at(sources, i), [m.source]);
                write_array(at(types, i), [m.kind]);
                write_array(at(ids, i), [m.id]);
                write_array(at(severities, i), [m.severity]);
                write_array(at(lengths, i), [m.text_with_nul().len() as GLsizei]);
                write_array(
                    at(message_log.cast::<u8>(), offset),
                    m.text_with_nul().iter().copied(),
                );
            }
        })
    })
}

/// # Safety
/// `message` is NULL, `length` readable bytes, or NUL-terminated when `length` is
/// negative.
#[no_mangle]
pub unsafe extern "C" fn glPushDebugGroup(
    source: GLenum,
    id: GLuint,
    length: GLsizei,
    message: *const c_char,
) {
    // SAFETY: forwarded caller contract.
    let text = unsafe { read_text(message, length, Some(MAX_MESSAGE_LENGTH)) };
    gl("glPushDebugGroup", |c| {
        c.push_debug_group(source, id, length, text)
    })
}

#[no_mangle]
pub extern "C" fn glPopDebugGroup() {
    gl("glPopDebugGroup", |c| c.pop_debug_group())
}

/// # Safety
/// `label` is NULL, `length` readable bytes, or NUL-terminated when `length` is
/// negative.
#[no_mangle]
pub unsafe extern "C" fn glObjectLabel(
    identifier: GLenum,
    name: GLuint,
    length: GLsizei,
    label: *const c_char,
) {
    // Read once the object is known, as Mesa reads it.
    // SAFETY: forwarded caller contract.
    let read = (!label.is_null()).then_some(|| unsafe { read_text(label, length, None) });
    gl("glObjectLabel", |c| {
        c.object_label(identifier, name, length, read)
    })
}

/// # Safety
/// `label` is NULL or has room for `buf_size` bytes; `length` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn glGetObjectLabel(
    identifier: GLenum,
    name: GLuint,
    buf_size: GLsizei,
    length: *mut GLsizei,
    label: *mut c_char,
) {
    gl("glGetObjectLabel", |c| {
        let text = c.object_label_of(identifier, name, buf_size)?;
        // SAFETY: forwarded caller contract.
        unsafe { write_label(text, buf_size, length, label) };
        Ok(())
    })
}

/// # Safety
/// Any arguments: softgl has no sync objects, so nothing is read.
#[no_mangle]
pub unsafe extern "C" fn glObjectPtrLabel(
    ptr: *const c_void,
    length: GLsizei,
    label: *const c_char,
) {
    let _ = (ptr, length, label);
    gl("glObjectPtrLabel", |c| c.sync_label(None))
}

/// # Safety
/// Any arguments: softgl has no sync objects, so nothing is written.
#[no_mangle]
pub unsafe extern "C" fn glGetObjectPtrLabel(
    ptr: *const c_void,
    buf_size: GLsizei,
    length: *mut GLsizei,
    label: *mut c_char,
) {
    let _ = (ptr, length, label);
    gl("glGetObjectPtrLabel", |c| c.sync_label(Some(buf_size)))
}
