//! Occlusion-query entry points (GL 1.5). glBeginQuery and glEndQuery are compiled into
//! display lists (as Mesa does); the others run at once, as the spec says.

use super::texture::read_n;
use super::{gl, gl_cmd, write_array, write_generated_names};
use crate::types::*;

/// # Safety
/// `ids` is NULL or has room for `n` names.
#[no_mangle]
pub unsafe extern "C" fn glGenQueries(n: GLsizei, ids: *mut GLuint) {
    // SAFETY: NULL or room for n names (caller contract).
    unsafe { write_generated_names("glGenQueries", ids, |c| c.gen_queries(n)) }
}

/// # Safety
/// `ids` is NULL or points to `n` names.
#[no_mangle]
pub unsafe extern "C" fn glDeleteQueries(n: GLsizei, ids: *const GLuint) {
    // SAFETY: forwarded caller contract.
    let names = unsafe { read_n(ids, n) };
    gl("glDeleteQueries", |c| c.delete_queries(n, &names))
}

#[no_mangle]
pub extern "C" fn glIsQuery(id: GLuint) -> GLboolean {
    gl("glIsQuery", |c| Ok(GLboolean::from(c.is_query(id)?)))
}

#[no_mangle]
pub extern "C" fn glBeginQuery(target: GLenum, id: GLuint) {
    gl_cmd("glBeginQuery", move |c| c.begin_query(target, id))
}

#[no_mangle]
pub extern "C" fn glEndQuery(target: GLenum) {
    gl_cmd("glEndQuery", move |c| c.end_query(target))
}

/// # Safety
/// `params` is NULL or has room for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetQueryiv(target: GLenum, pname: GLenum, params: *mut GLint) {
    gl("glGetQueryiv", |c| {
        let value = c.get_query(target, pname)?;
        // SAFETY: NULL or room for one value (caller contract).
        unsafe { write_array(params, [value]) };
        Ok(())
    })
}

/// # Safety
/// `params` is NULL or has room for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectiv(id: GLuint, pname: GLenum, params: *mut GLint) {
    gl("glGetQueryObjectiv", |c| {
        // Mesa clamps a count beyond the type's range to its largest value.
        let value = c.get_query_object(id, pname)?.min(i32::MAX as u64) as GLint;
        // SAFETY: NULL or room for one value (caller contract).
        unsafe { write_array(params, [value]) };
        Ok(())
    })
}

/// # Safety
/// `params` is NULL or has room for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectuiv(id: GLuint, pname: GLenum, params: *mut GLuint) {
    gl("glGetQueryObjectuiv", |c| {
        let value = c.get_query_object(id, pname)?.min(u32::MAX as u64) as GLuint;
        // SAFETY: NULL or room for one value (caller contract).
        unsafe { write_array(params, [value]) };
        Ok(())
    })
}
