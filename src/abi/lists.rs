//! Display-list entry points. glCallList, glCallLists and glListBase are themselves
//! recorded into lists; the others execute at once, as the spec says.

use super::{gl, gl_cmd};
use crate::enums::*;
use crate::state::{bad_enum, invalid_value, GlResult};
use crate::types::*;

#[no_mangle]
pub extern "C" fn glGenLists(range: GLsizei) -> GLuint {
    gl("glGenLists", |c| c.gen_lists(range))
}

#[no_mangle]
pub extern "C" fn glNewList(list: GLuint, mode: GLenum) {
    gl("glNewList", |c| c.new_list(list, mode))
}

#[no_mangle]
pub extern "C" fn glEndList() {
    gl("glEndList", |c| c.end_list())
}

#[no_mangle]
pub extern "C" fn glCallList(list: GLuint) {
    gl_cmd("glCallList", move |c| c.call_list(list))
}

#[no_mangle]
pub extern "C" fn glListBase(base: GLuint) {
    gl_cmd("glListBase", move |c| c.list_base(base))
}

#[no_mangle]
pub extern "C" fn glDeleteLists(list: GLuint, range: GLsizei) {
    gl("glDeleteLists", |c| c.delete_lists(list, range))
}

#[no_mangle]
pub extern "C" fn glIsList(list: GLuint) -> GLboolean {
    gl("glIsList", |c| c.is_list(list).map(GLboolean::from))
}

/// The list names glCallLists reads: `n` values of `ty` from `lists`.
///
/// # Safety
/// `lists` is NULL or points to `n` values of `ty`.
unsafe fn read_names(n: GLsizei, ty: GLenum, lists: *const GLvoid) -> GlResult<Vec<u32>> {
    if n < 0 {
        return Err(invalid_value(format!("count {n} is negative")));
    }
    let size = match ty {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT | GL_2_BYTES => 2,
        GL_3_BYTES => 3,
        GL_INT | GL_UNSIGNED_INT | GL_FLOAT | GL_4_BYTES => 4,
        _ => return bad_enum("list name type", ty),
    };
    if lists.is_null() || n == 0 {
        return Ok(Vec::new());
    }
    // SAFETY: `lists` holds n values of `size` bytes (caller contract).
    let bytes = unsafe { std::slice::from_raw_parts(lists as *const u8, n as usize * size) };
    Ok(bytes
        .chunks_exact(size)
        .map(|b| match ty {
            GL_BYTE => b[0] as i8 as u32,
            GL_UNSIGNED_BYTE => b[0] as u32,
            GL_SHORT => i16::from_ne_bytes([b[0], b[1]]) as u32,
            GL_UNSIGNED_SHORT => u16::from_ne_bytes([b[0], b[1]]) as u32,
            GL_INT | GL_UNSIGNED_INT => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
            GL_FLOAT => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as u32,
            // GL_2_BYTES.. : big-endian byte sequences, as the spec defines them.
            _ => b.iter().fold(0u32, |acc, &x| (acc << 8) | x as u32),
        })
        .collect())
}

/// # Safety
/// `lists` is NULL or points to `n` values of `type_`.
#[no_mangle]
pub unsafe extern "C" fn glCallLists(n: GLsizei, type_: GLenum, lists: *const GLvoid) {
    // SAFETY: forwarded caller contract.
    match unsafe { read_names(n, type_, lists) } {
        Ok(names) => gl_cmd("glCallLists", move |c| c.call_lists(&names)),
        Err(error) => gl("glCallLists", |_| Err::<(), _>(error)),
    }
}
