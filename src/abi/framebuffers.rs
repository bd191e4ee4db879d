//! Framebuffer- and renderbuffer-object entry points (ARB_framebuffer_object, GL 3.0):
//! none of these commands is compiled into display lists (they run at once, as in Mesa).

use super::texture::{negative, read_n};
use super::{gl, write_array, write_generated_names};
use crate::texture::Dim;
use crate::types::*;

/// # Safety
/// `renderbuffers` is NULL or has room for `n` names.
#[no_mangle]
pub unsafe extern "C" fn glGenRenderbuffers(n: GLsizei, renderbuffers: *mut GLuint) {
    // SAFETY: NULL or room for n names (caller contract).
    unsafe {
        write_generated_names("glGenRenderbuffers", renderbuffers, |c| {
            c.gen_renderbuffers(n)
        })
    }
}

/// # Safety
/// `renderbuffers` is NULL or points to `n` names.
#[no_mangle]
pub unsafe extern "C" fn glDeleteRenderbuffers(n: GLsizei, renderbuffers: *const GLuint) {
    // SAFETY: forwarded caller contract.
    let names = unsafe { read_n(renderbuffers, n) };
    gl("glDeleteRenderbuffers", |c| {
        negative(n)?;
        c.delete_renderbuffers(&names)
    })
}

#[no_mangle]
pub extern "C" fn glIsRenderbuffer(renderbuffer: GLuint) -> GLboolean {
    gl("glIsRenderbuffer", |c| {
        Ok(GLboolean::from(c.is_renderbuffer(renderbuffer)?))
    })
}

#[no_mangle]
pub extern "C" fn glBindRenderbuffer(target: GLenum, renderbuffer: GLuint) {
    gl("glBindRenderbuffer", |c| {
        c.bind_renderbuffer(target, renderbuffer)
    })
}

#[no_mangle]
pub extern "C" fn glRenderbufferStorage(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
) {
    gl("glRenderbufferStorage", |c| {
        c.renderbuffer_storage(target, 0, internalformat, width, height)
    })
}

#[no_mangle]
pub extern "C" fn glRenderbufferStorageMultisample(
    target: GLenum,
    samples: GLsizei,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
) {
    gl("glRenderbufferStorageMultisample", |c| {
        c.renderbuffer_storage(target, samples, internalformat, width, height)
    })
}

/// # Safety
/// `params` is NULL or has room for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetRenderbufferParameteriv(
    target: GLenum,
    pname: GLenum,
    params: *mut GLint,
) {
    gl("glGetRenderbufferParameteriv", |c| {
        let value = c.get_renderbuffer_parameter(target, pname)?;
        // SAFETY: NULL or room for one value (caller contract).
        unsafe { write_array(params, [value]) };
        Ok(())
    })
}

/// # Safety
/// `framebuffers` is NULL or has room for `n` names.
#[no_mangle]
pub unsafe extern "C" fn glGenFramebuffers(n: GLsizei, framebuffers: *mut GLuint) {
    // SAFETY: NULL or room for n names (caller contract).
    unsafe { write_generated_names("glGenFramebuffers", framebuffers, |c| c.gen_framebuffers(n)) }
}

/// # Safety
/// `framebuffers` is NULL or points to `n` names.
#[no_mangle]
pub unsafe extern "C" fn glDeleteFramebuffers(n: GLsizei, framebuffers: *const GLuint) {
    // SAFETY: forwarded caller contract.
    let names = unsafe { read_n(framebuffers, n) };
    gl("glDeleteFramebuffers", |c| {
        negative(n)?;
        c.delete_framebuffers(&names)
    })
}

#[no_mangle]
pub extern "C" fn glIsFramebuffer(framebuffer: GLuint) -> GLboolean {
    gl("glIsFramebuffer", |c| {
        Ok(GLboolean::from(c.is_framebuffer(framebuffer)?))
    })
}

#[no_mangle]
pub extern "C" fn glBindFramebuffer(target: GLenum, framebuffer: GLuint) {
    gl("glBindFramebuffer", |c| {
        c.bind_framebuffer(target, framebuffer)
    })
}

#[no_mangle]
pub extern "C" fn glCheckFramebufferStatus(target: GLenum) -> GLenum {
    gl("glCheckFramebufferStatus", |c| {
        c.check_framebuffer_status(target)
    })
}

#[no_mangle]
pub extern "C" fn glFramebufferRenderbuffer(
    target: GLenum,
    attachment: GLenum,
    renderbuffertarget: GLenum,
    renderbuffer: GLuint,
) {
    gl("glFramebufferRenderbuffer", |c| {
        c.framebuffer_renderbuffer(target, attachment, renderbuffertarget, renderbuffer)
    })
}

/// # Safety
/// `params` is NULL or has room for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetFramebufferAttachmentParameteriv(
    target: GLenum,
    attachment: GLenum,
    pname: GLenum,
    params: *mut GLint,
) {
    gl("glGetFramebufferAttachmentParameteriv", |c| {
        let value = c.get_framebuffer_attachment_parameter(target, attachment, pname)?;
        // SAFETY: NULL or room for one value (caller contract).
        unsafe { write_array(params, [value]) };
        Ok(())
    })
}

#[no_mangle]
#[allow(clippy::too_many_arguments)] // glBlitFramebuffer's C signature
pub extern "C" fn glBlitFramebuffer(
    src_x0: GLint,
    src_y0: GLint,
    src_x1: GLint,
    src_y1: GLint,
    dst_x0: GLint,
    dst_y0: GLint,
    dst_x1: GLint,
    dst_y1: GLint,
    mask: GLbitfield,
    filter: GLenum,
) {
    gl("glBlitFramebuffer", |c| {
        let src = [src_x0, src_y0, src_x1, src_y1];
        let dst = [dst_x0, dst_y0, dst_x1, dst_y1];
        c.blit_framebuffer(src, dst, mask, filter)
    })
}

#[no_mangle]
pub extern "C" fn glFramebufferTexture1D(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
) {
    gl("glFramebufferTexture1D", |c| {
        let points = (target, attachment);
        c.framebuffer_texture(points, (Dim::One, Some(textarget)), texture, level, 0)
    })
}

#[no_mangle]
pub extern "C" fn glFramebufferTexture2D(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
) {
    gl("glFramebufferTexture2D", |c| {
        let points = (target, attachment);
        c.framebuffer_texture(points, (Dim::Two, Some(textarget)), texture, level, 0)
    })
}

#[no_mangle]
pub extern "C" fn glFramebufferTexture3D(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
    zoffset: GLint,
) {
    gl("glFramebufferTexture3D", |c| {
        let points = (target, attachment);
        c.framebuffer_texture(
            points,
            (Dim::Three, Some(textarget)),
            texture,
            level,
            zoffset,
        )
    })
}

#[no_mangle]
pub extern "C" fn glFramebufferTextureLayer(
    target: GLenum,
    attachment: GLenum,
    texture: GLuint,
    level: GLint,
    layer: GLint,
) {
    gl("glFramebufferTextureLayer", |c| {
        let points = (target, attachment);
        c.framebuffer_texture(points, (Dim::Three, None), texture, level, layer)
    })
}

#[no_mangle]
pub extern "C" fn glGenerateMipmap(target: GLenum) {
    gl("glGenerateMipmap", |c| c.generate_mipmap(target))
}
