//! Feedback and selection entry points: glRenderMode, glFeedbackBuffer, glSelectBuffer,
//! glPassThrough and the name stack. glRenderMode copies the values gathered in the mode
//! it leaves into the program's buffer (the core never writes through C pointers).
//! The name-stack commands and glPassThrough are recorded by display lists; the others
//! execute at once, as the spec says.

use super::{gl, gl_cmd, write_array};
use crate::state::feedback::Written;
use crate::types::*;

/// The buffers given to glFeedbackBuffer / glSelectBuffer must still be valid for the
/// size given there (the spec requires it until glRenderMode leaves the mode).
#[no_mangle]
pub extern "C" fn glRenderMode(mode: GLenum) -> GLint {
    gl("glRenderMode", |c| {
        let (result, written) = c.render_mode(mode)?;
        match written {
            // SAFETY: at most `size` values for the buffer glFeedbackBuffer /
            // glSelectBuffer was given with room for `size` (caller contract).
            Written::Feedback { address, values } => unsafe {
                write_array(address as *mut GLfloat, values)
            },
            // SAFETY: as above.
            Written::Select { address, values } => unsafe {
                write_array(address as *mut GLuint, values)
            },
            Written::Nothing => {}
        }
        Ok(result)
    })
}

#[no_mangle]
pub extern "C" fn glFeedbackBuffer(size: GLsizei, type_: GLenum, buffer: *mut GLfloat) {
    gl("glFeedbackBuffer", |c| {
        c.feedback_buffer(size, type_, buffer as usize)
    })
}

#[no_mangle]
pub extern "C" fn glSelectBuffer(size: GLsizei, buffer: *mut GLuint) {
    gl("glSelectBuffer", |c| c.select_buffer(size, buffer as usize))
}

#[no_mangle]
pub extern "C" fn glPassThrough(token: GLfloat) {
    gl_cmd("glPassThrough", move |c| c.pass_through(token))
}

#[no_mangle]
pub extern "C" fn glInitNames() {
    gl_cmd("glInitNames", |c| c.init_names())
}

#[no_mangle]
pub extern "C" fn glLoadName(name: GLuint) {
    gl_cmd("glLoadName", move |c| c.name_stack(Some(name), false))
}

#[no_mangle]
pub extern "C" fn glPushName(name: GLuint) {
    gl_cmd("glPushName", move |c| c.name_stack(Some(name), true))
}

#[no_mangle]
pub extern "C" fn glPopName() {
    gl_cmd("glPopName", |c| c.name_stack(None, false))
}
