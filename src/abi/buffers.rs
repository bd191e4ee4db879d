//! Buffer-object entry points (GL 1.5, and ARB_map_buffer_range's). The program's data is copied into and out of
//! the core's stores here; none of these commands is compiled into display lists.

use super::texture::{negative, read_n};
use super::{gl, gl_or, write_array, write_generated_names};
use crate::types::*;

/// # Safety
/// `buffers` is NULL or has room for `n` names.
#[no_mangle]
pub unsafe extern "C" fn glGenBuffers(n: GLsizei, buffers: *mut GLuint) {
    // SAFETY: NULL or room for n names (caller contract).
    unsafe { write_generated_names("glGenBuffers", buffers, |c| c.gen_buffers(n)) }
}

/// # Safety
/// `buffers` is NULL or points to `n` names.
#[no_mangle]
pub unsafe extern "C" fn glDeleteBuffers(n: GLsizei, buffers: *const GLuint) {
    // SAFETY: forwarded caller contract.
    let names = unsafe { read_n(buffers, n) };
    gl("glDeleteBuffers", |c| {
        negative(n)?;
        c.delete_buffers(&names)
    })
}

#[no_mangle]
pub extern "C" fn glIsBuffer(buffer: GLuint) -> GLboolean {
    gl("glIsBuffer", |c| Ok(GLboolean::from(c.is_buffer(buffer)?)))
}

#[no_mangle]
pub extern "C" fn glBindBuffer(target: GLenum, buffer: GLuint) {
    gl("glBindBuffer", |c| c.bind_buffer(target, buffer))
}

/// # Safety
/// `data` is NULL or points to `size` readable bytes.
#[no_mangle]
pub unsafe extern "C" fn glBufferData(
    target: GLenum,
    size: GLsizeiptr,
    data: *const GLvoid,
    usage: GLenum,
) {
    gl("glBufferData", |c| {
        c.buffer_data(target, size, usage, |store| {
            if !data.is_null() {
                // SAFETY: data holds `size` bytes (caller contract), the store's length.
                unsafe {
                    std::ptr::copy_nonoverlapping(data.cast(), store.as_mut_ptr(), store.len())
                }
            }
        })
    })
}

/// # Safety
/// `data` is NULL or points to `size` readable bytes.
#[no_mangle]
pub unsafe extern "C" fn glBufferSubData(
    target: GLenum,
    offset: GLintptr,
    size: GLsizeiptr,
    data: *const GLvoid,
) {
    gl("glBufferSubData", |c| {
        c.buffer_sub_data(target, offset, size, |range| {
            // NULL data leaves the store as it is, as Mesa does.
            if !data.is_null() {
                // SAFETY: data holds `size` bytes (caller contract), the range's length.
                unsafe {
                    std::ptr::copy_nonoverlapping(data.cast(), range.as_mut_ptr(), range.len())
                }
            }
        })
    })
}

/// # Safety
/// `data` is NULL or has room for `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferSubData(
    target: GLenum,
    offset: GLintptr,
    size: GLsizeiptr,
    data: *mut GLvoid,
) {
    gl("glGetBufferSubData", |c| {
        c.get_buffer_sub_data(target, offset, size, |range| {
            if !data.is_null() {
                // SAFETY: data has room for `size` bytes (caller contract), the range's
                // length.
                unsafe { std::ptr::copy_nonoverlapping(range.as_ptr(), data.cast(), range.len()) }
            }
        })
    })
}

/// The store's address, valid until glUnmapBuffer (or glBufferData, or the buffer's
/// deletion); NULL on error.
#[no_mangle]
pub extern "C" fn glMapBuffer(target: GLenum, access: GLenum) -> *mut GLvoid {
    gl("glMapBuffer", |c| c.map_buffer(target, access)) as *mut GLvoid
}

/// ARB_map_buffer_range: the address of bytes `offset..offset + length` of the store,
/// valid until glUnmapBuffer (or glBufferData, or the buffer's deletion); NULL on error.
#[no_mangle]
pub extern "C" fn glMapBufferRange(
    target: GLenum,
    offset: GLintptr,
    length: GLsizeiptr,
    access: GLbitfield,
) -> *mut GLvoid {
    gl("glMapBufferRange", |c| {
        c.map_buffer_range(target, offset, length, access)
    }) as *mut GLvoid
}

#[no_mangle]
pub extern "C" fn glFlushMappedBufferRange(target: GLenum, offset: GLintptr, length: GLsizeiptr) {
    gl("glFlushMappedBufferRange", |c| {
        c.flush_mapped_buffer_range(target, offset, length)
    })
}

#[no_mangle]
pub extern "C" fn glUnmapBuffer(target: GLenum) -> GLboolean {
    gl("glUnmapBuffer", |c| {
        Ok(GLboolean::from(c.unmap_buffer(target)?))
    })
}

/// # Safety
/// `params` is NULL or has room for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    gl("glGetBufferParameteriv", |c| {
        let value = c.buffer_parameter(target, pname)?;
        // SAFETY: NULL or room for one value (caller contract).
        unsafe { write_array(params, [value]) };
        Ok(())
    })
}

/// # Safety
/// `params` is NULL or has room for one pointer.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferPointerv(
    target: GLenum,
    pname: GLenum,
    params: *mut *mut GLvoid,
) {
    let address = gl_or("glGetBufferPointerv", None, |c| {
        c.buffer_pointer(target, pname).map(Some)
    });
    if let Some(address) = address {
        // SAFETY: NULL or room for one pointer (caller contract).
        unsafe { write_array(params, [address as *mut GLvoid]) };
    }
}
