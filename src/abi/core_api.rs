//! GL entry points other than the immediate-mode attributes: state, matrices, clears,
//! queries, readback. Each converts C arguments and calls one Context method.

use super::{gl, gl_cmd, gl_cmd_as, gl_or, read_array, read_components, read_values, write_array};
use crate::enums::*;
use crate::state::lists::Call;
use crate::state::matrix::{from_column_major, frustum, ortho, rotation};
use crate::state::query::StateValue;
use crate::state::{invalid_value, Context, GlResult};
use crate::types::*;
use glam::{Mat4, Vec3};

fn boolean(b: GLboolean) -> bool {
    b != GL_FALSE
}

#[no_mangle]
pub extern "C" fn glBegin(mode: GLenum) {
    gl_cmd_as("glBegin", Call::Begin(mode), move |c| c.begin(mode))
}

#[no_mangle]
pub extern "C" fn glEnd() {
    gl_cmd_as("glEnd", Call::End, move |c| c.end())
}

#[no_mangle]
pub extern "C" fn glEdgeFlag(flag: GLboolean) {
    gl_cmd("glEdgeFlag", move |c| {
        c.edge_flag(boolean(flag));
        Ok(())
    })
}

/// # Safety
/// `flag` is NULL or points to one GLboolean.
#[no_mangle]
pub unsafe extern "C" fn glEdgeFlagv(flag: *const GLboolean) {
    // SAFETY: the caller passes NULL or one readable value.
    if let Some([f]) = unsafe { read_array::<_, 1>(flag) } {
        glEdgeFlag(f)
    }
}

#[no_mangle]
pub extern "C" fn glMatrixMode(mode: GLenum) {
    gl_cmd("glMatrixMode", move |c| c.matrix_mode(mode))
}

#[no_mangle]
pub extern "C" fn glLoadIdentity() {
    gl_cmd("glLoadIdentity", move |c| c.load_matrix(Mat4::IDENTITY))
}

/// # Safety
/// `m` is NULL or points to 16 values.
#[no_mangle]
pub unsafe extern "C" fn glLoadMatrixf(m: *const GLfloat) {
    // SAFETY: the caller passes NULL or 16 readable values.
    let m = unsafe { read_array::<_, 16>(m) };
    gl_cmd("glLoadMatrixf", move |c| {
        matrix_arg(m).and_then(|m| c.load_matrix(m))
    })
}

/// # Safety
/// `m` is NULL or points to 16 values.
#[no_mangle]
pub unsafe extern "C" fn glLoadMatrixd(m: *const GLdouble) {
    // SAFETY: the caller passes NULL or 16 readable values.
    let m = unsafe { read_array::<_, 16>(m) }.map(|m| m.map(|v| v as f32));
    gl_cmd("glLoadMatrixd", move |c| {
        matrix_arg(m).and_then(|m| c.load_matrix(m))
    })
}

/// # Safety
/// `m` is NULL or points to 16 values.
#[no_mangle]
pub unsafe extern "C" fn glMultMatrixf(m: *const GLfloat) {
    // SAFETY: the caller passes NULL or 16 readable values.
    let m = unsafe { read_array::<_, 16>(m) };
    gl_cmd("glMultMatrixf", move |c| {
        matrix_arg(m).and_then(|m| c.mult_matrix(m))
    })
}

/// # Safety
/// `m` is NULL or points to 16 values.
#[no_mangle]
pub unsafe extern "C" fn glMultMatrixd(m: *const GLdouble) {
    // SAFETY: the caller passes NULL or 16 readable values.
    let m = unsafe { read_array::<_, 16>(m) }.map(|m| m.map(|v| v as f32));
    gl_cmd("glMultMatrixd", move |c| {
        matrix_arg(m).and_then(|m| c.mult_matrix(m))
    })
}

/// # Safety
/// `m` is NULL or points to 16 values, row after row.
#[no_mangle]
pub unsafe extern "C" fn glLoadTransposeMatrixf(m: *const GLfloat) {
    // SAFETY: the caller passes NULL or 16 readable values.
    let m = unsafe { read_array::<_, 16>(m) };
    gl_cmd("glLoadTransposeMatrixf", move |c| {
        matrix_arg(m).and_then(|m| c.load_matrix(m.transpose()))
    })
}

/// # Safety
/// `m` is NULL or points to 16 values, row after row.
#[no_mangle]
pub unsafe extern "C" fn glLoadTransposeMatrixd(m: *const GLdouble) {
    // SAFETY: the caller passes NULL or 16 readable values.
    let m = unsafe { read_array::<_, 16>(m) }.map(|m| m.map(|v| v as f32));
    gl_cmd("glLoadTransposeMatrixd", move |c| {
        matrix_arg(m).and_then(|m| c.load_matrix(m.transpose()))
    })
}

/// # Safety
/// `m` is NULL or points to 16 values, row after row.
#[no_mangle]
pub unsafe extern "C" fn glMultTransposeMatrixf(m: *const GLfloat) {
    // SAFETY: the caller passes NULL or 16 readable values.
    let m = unsafe { read_array::<_, 16>(m) };
    gl_cmd("glMultTransposeMatrixf", move |c| {
        matrix_arg(m).and_then(|m| c.mult_matrix(m.transpose()))
    })
}

/// # Safety
/// `m` is NULL or points to 16 values, row after row.
#[no_mangle]
pub unsafe extern "C" fn glMultTransposeMatrixd(m: *const GLdouble) {
    // SAFETY: the caller passes NULL or 16 readable values.
    let m = unsafe { read_array::<_, 16>(m) }.map(|m| m.map(|v| v as f32));
    gl_cmd("glMultTransposeMatrixd", move |c| {
        matrix_arg(m).and_then(|m| c.mult_matrix(m.transpose()))
    })
}

/// A matrix argument; NULL is GL_INVALID_VALUE (softgl's choice; the spec has no NULL).
fn matrix_arg(m: Option<[f32; 16]>) -> GlResult<Mat4> {
    m.map(|m| from_column_major(&m))
        .ok_or_else(|| invalid_value("the matrix pointer is NULL"))
}

#[no_mangle]
pub extern "C" fn glRotatef(angle: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) {
    gl_cmd("glRotatef", move |c| {
        c.mult_matrix(rotation(angle, x, y, z))
    })
}

#[no_mangle]
pub extern "C" fn glRotated(angle: GLdouble, x: GLdouble, y: GLdouble, z: GLdouble) {
    gl_cmd("glRotated", move |c| {
        c.mult_matrix(rotation(angle as f32, x as f32, y as f32, z as f32))
    })
}

#[no_mangle]
pub extern "C" fn glTranslatef(x: GLfloat, y: GLfloat, z: GLfloat) {
    gl_cmd("glTranslatef", move |c| {
        c.mult_matrix(Mat4::from_translation(Vec3::new(x, y, z)))
    })
}

#[no_mangle]
pub extern "C" fn glTranslated(x: GLdouble, y: GLdouble, z: GLdouble) {
    glTranslatef(x as f32, y as f32, z as f32)
}

#[no_mangle]
pub extern "C" fn glScalef(x: GLfloat, y: GLfloat, z: GLfloat) {
    gl_cmd("glScalef", move |c| {
        c.mult_matrix(Mat4::from_scale(Vec3::new(x, y, z)))
    })
}

#[no_mangle]
pub extern "C" fn glScaled(x: GLdouble, y: GLdouble, z: GLdouble) {
    glScalef(x as f32, y as f32, z as f32)
}

#[no_mangle]
pub extern "C" fn glFrustum(
    left: GLdouble,
    right: GLdouble,
    bottom: GLdouble,
    top: GLdouble,
    near_val: GLdouble,
    far_val: GLdouble,
) {
    gl_cmd("glFrustum", move |c| {
        c.mult_checked(frustum(left, right, bottom, top, near_val, far_val))
    })
}

#[no_mangle]
pub extern "C" fn glOrtho(
    left: GLdouble,
    right: GLdouble,
    bottom: GLdouble,
    top: GLdouble,
    near_val: GLdouble,
    far_val: GLdouble,
) {
    gl_cmd("glOrtho", move |c| {
        c.mult_checked(ortho(left, right, bottom, top, near_val, far_val))
    })
}

#[no_mangle]
pub extern "C" fn glPushMatrix() {
    gl_cmd("glPushMatrix", Context::push_matrix)
}

#[no_mangle]
pub extern "C" fn glPopMatrix() {
    gl_cmd("glPopMatrix", Context::pop_matrix)
}

#[no_mangle]
pub extern "C" fn glViewport(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    gl_cmd("glViewport", move |c| c.viewport(x, y, width, height))
}

#[no_mangle]
pub extern "C" fn glScissor(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    gl_cmd("glScissor", move |c| c.scissor(x, y, width, height))
}

#[no_mangle]
pub extern "C" fn glDepthRange(near_val: GLclampd, far_val: GLclampd) {
    gl_cmd("glDepthRange", move |c| c.depth_range(near_val, far_val))
}

#[no_mangle]
pub extern "C" fn glClear(mask: GLbitfield) {
    gl_cmd("glClear", move |c| c.clear(mask))
}

/// glSampleCoverage (GL 1.3): kept for queries and glPushAttrib; a single-sample
/// framebuffer performs no multisample operation.
#[no_mangle]
pub extern "C" fn glSampleCoverage(value: GLclampf, invert: GLboolean) {
    gl_cmd("glSampleCoverage", move |c| {
        c.sample_coverage(value, invert != 0)
    })
}

#[no_mangle]
pub extern "C" fn glClearColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    gl_cmd("glClearColor", move |c| {
        c.clear_color([red, green, blue, alpha])
    })
}

#[no_mangle]
pub extern "C" fn glClearDepth(depth: GLclampd) {
    gl_cmd("glClearDepth", move |c| c.clear_depth(depth))
}

#[no_mangle]
pub extern "C" fn glClearIndex(c: GLfloat) {
    gl_cmd("glClearIndex", move |ctx| ctx.clear_index(c))
}

#[no_mangle]
pub extern "C" fn glIndexMask(mask: GLuint) {
    gl_cmd("glIndexMask", move |c| c.index_mask(mask))
}

#[no_mangle]
pub extern "C" fn glClearStencil(s: GLint) {
    gl_cmd("glClearStencil", move |c| c.clear_stencil(s))
}

#[no_mangle]
pub extern "C" fn glEnable(cap: GLenum) {
    gl_cmd("glEnable", move |c| c.enable(cap, true))
}

#[no_mangle]
pub extern "C" fn glDisable(cap: GLenum) {
    gl_cmd("glDisable", move |c| c.enable(cap, false))
}

#[no_mangle]
pub extern "C" fn glIsEnabled(cap: GLenum) -> GLboolean {
    gl("glIsEnabled", |c| c.is_enabled(cap).map(GLboolean::from))
}

#[no_mangle]
pub extern "C" fn glDepthFunc(func: GLenum) {
    gl_cmd("glDepthFunc", move |c| c.depth_func(func))
}

#[no_mangle]
pub extern "C" fn glDepthMask(flag: GLboolean) {
    gl_cmd("glDepthMask", move |c| c.depth_mask(boolean(flag)))
}

#[no_mangle]
pub extern "C" fn glColorMask(red: GLboolean, green: GLboolean, blue: GLboolean, alpha: GLboolean) {
    gl_cmd("glColorMask", move |c| {
        c.color_mask([red, green, blue, alpha].map(boolean))
    })
}

#[no_mangle]
pub extern "C" fn glStencilFunc(func: GLenum, ref_: GLint, mask: GLuint) {
    gl_cmd("glStencilFunc", move |c| c.stencil_func(func, ref_, mask))
}

#[no_mangle]
pub extern "C" fn glStencilOp(fail: GLenum, zfail: GLenum, zpass: GLenum) {
    gl_cmd("glStencilOp", move |c| c.stencil_op(fail, zfail, zpass))
}

#[no_mangle]
pub extern "C" fn glStencilMask(mask: GLuint) {
    gl_cmd("glStencilMask", move |c| c.stencil_mask(mask))
}

#[no_mangle]
pub extern "C" fn glPushAttrib(mask: GLbitfield) {
    gl_cmd("glPushAttrib", move |c| c.push_attrib(mask))
}

#[no_mangle]
pub extern "C" fn glPopAttrib() {
    gl_cmd("glPopAttrib", Context::pop_attrib)
}

#[no_mangle]
pub extern "C" fn glDrawBuffer(mode: GLenum) {
    gl_cmd("glDrawBuffer", move |c| c.draw_buffer(mode))
}

#[no_mangle]
pub extern "C" fn glReadBuffer(mode: GLenum) {
    gl_cmd("glReadBuffer", move |c| c.read_buffer(mode))
}

/// # Safety
/// `equation` is NULL or points to 4 doubles.
#[no_mangle]
pub unsafe extern "C" fn glClipPlane(plane: GLenum, equation: *const GLdouble) {
    // SAFETY: the caller passes NULL or 4 readable values.
    let Some(equation) = (unsafe { read_array::<_, 4>(equation) }) else {
        return gl("glClipPlane", |_| {
            Err(invalid_value("the equation pointer is NULL"))
        });
    };
    gl_cmd("glClipPlane", move |c| c.clip_plane(plane, equation))
}

/// # Safety
/// `equation` is NULL or has room for 4 doubles.
#[no_mangle]
pub unsafe extern "C" fn glGetClipPlane(plane: GLenum, equation: *mut GLdouble) {
    let values = gl_or("glGetClipPlane", None, |c| {
        c.get_clip_plane(plane).map(Some)
    });
    if let Some(values) = values {
        // SAFETY: NULL or room for 4 doubles (caller contract).
        unsafe { write_array(equation, values) };
    }
}

#[no_mangle]
pub extern "C" fn glFogf(pname: GLenum, param: GLfloat) {
    // A vector parameter (GL_FOG_COLOR) becomes {param, 0, 0, 0}, as in Mesa.
    gl_cmd("glFogf", move |c| c.fog(pname, &[param, 0.0, 0.0, 0.0]))
}

#[no_mangle]
pub extern "C" fn glFogi(pname: GLenum, param: GLint) {
    gl_cmd("glFogi", move |c| {
        c.fog(pname, &[param as f32, 0.0, 0.0, 0.0])
    })
}

/// The number of values glFog*v reads for `pname`.
fn fog_count(pname: GLenum) -> usize {
    if pname == GL_FOG_COLOR {
        4
    } else {
        1
    }
}

/// # Safety
/// `params` is NULL or points to the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glFogfv(pname: GLenum, params: *const GLfloat) {
    // SAFETY: the values `pname` has are readable (caller contract).
    let v = unsafe { read_values(params, fog_count(pname)) };
    gl_cmd("glFogfv", move |c| c.fog(pname, &v))
}

/// # Safety
/// `params` is NULL or points to the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glFogiv(pname: GLenum, params: *const GLint) {
    // SAFETY: the values `pname` has are readable (caller contract).
    let v = unsafe { read_components(params, fog_count(pname), pname == GL_FOG_COLOR) };
    gl_cmd("glFogiv", move |c| c.fog(pname, &v))
}

#[no_mangle]
pub extern "C" fn glPolygonMode(face: GLenum, mode: GLenum) {
    gl_cmd("glPolygonMode", move |c| c.polygon_mode(face, mode))
}

#[no_mangle]
pub extern "C" fn glPolygonOffset(factor: GLfloat, units: GLfloat) {
    gl_cmd("glPolygonOffset", move |c| c.polygon_offset(factor, units))
}

#[no_mangle]
pub extern "C" fn glAlphaFunc(func: GLenum, ref_: GLclampf) {
    gl_cmd("glAlphaFunc", move |c| c.alpha_func(func, ref_))
}

#[no_mangle]
pub extern "C" fn glBlendFunc(sfactor: GLenum, dfactor: GLenum) {
    gl_cmd("glBlendFunc", move |c| {
        c.blend_func(sfactor, dfactor, sfactor, dfactor)
    })
}

#[no_mangle]
pub extern "C" fn glBlendFuncSeparate(
    sfactor_rgb: GLenum,
    dfactor_rgb: GLenum,
    sfactor_alpha: GLenum,
    dfactor_alpha: GLenum,
) {
    gl_cmd("glBlendFuncSeparate", move |c| {
        c.blend_func(sfactor_rgb, dfactor_rgb, sfactor_alpha, dfactor_alpha)
    })
}

#[no_mangle]
pub extern "C" fn glBlendEquation(mode: GLenum) {
    gl_cmd("glBlendEquation", move |c| c.blend_equation(mode))
}

#[no_mangle]
pub extern "C" fn glBlendColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    gl_cmd("glBlendColor", move |c| {
        c.blend_color([red, green, blue, alpha])
    })
}

#[no_mangle]
pub extern "C" fn glLogicOp(opcode: GLenum) {
    gl_cmd("glLogicOp", move |c| c.logic_op(opcode))
}

#[no_mangle]
pub extern "C" fn glCullFace(mode: GLenum) {
    gl_cmd("glCullFace", move |c| c.cull_face(mode))
}

#[no_mangle]
pub extern "C" fn glFrontFace(mode: GLenum) {
    gl_cmd("glFrontFace", move |c| c.front_face(mode))
}

#[no_mangle]
pub extern "C" fn glShadeModel(mode: GLenum) {
    gl_cmd("glShadeModel", move |c| c.shade_model(mode))
}

#[no_mangle]
pub extern "C" fn glProvokingVertex(mode: GLenum) {
    gl_cmd("glProvokingVertex", move |c| c.provoking_vertex(mode))
}

#[no_mangle]
pub extern "C" fn glPointSize(size: GLfloat) {
    gl_cmd("glPointSize", move |c| c.point_size(size))
}

/// The values glPointParameter{f,i}v reads for `pname`: three for
/// GL_POINT_DISTANCE_ATTENUATION, else one (the others zero, as Mesa passes them on);
/// None for NULL.
///
/// # Safety
/// `params` is NULL or points to the values the spec gives `pname`.
unsafe fn point_params<T: Copy + Into<f64>>(pname: GLenum, params: *const T) -> Option<[f32; 3]> {
    let n = if pname == GL_POINT_DISTANCE_ATTENUATION {
        3
    } else {
        1
    };
    // SAFETY: NULL or n readable values (caller contract).
    let values = unsafe { read_values(params, n) };
    let first = values.first()?;
    let mut out = [(*first).into() as f32, 0.0, 0.0];
    for (o, v) in out.iter_mut().zip(&values).skip(1) {
        *o = (*v).into() as f32;
    }
    Some(out)
}

#[no_mangle]
pub extern "C" fn glPointParameterf(pname: GLenum, param: GLfloat) {
    gl_cmd("glPointParameterf", move |c| {
        c.point_parameter(pname, [param, 0.0, 0.0])
    })
}

/// # Safety
/// `params` is NULL or points to the values the spec gives `pname`.
#[no_mangle]
pub unsafe extern "C" fn glPointParameterfv(pname: GLenum, params: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    if let Some(values) = unsafe { point_params(pname, params) } {
        gl_cmd("glPointParameterfv", move |c| {
            c.point_parameter(pname, values)
        })
    }
}

#[no_mangle]
pub extern "C" fn glPointParameteri(pname: GLenum, param: GLint) {
    gl_cmd("glPointParameteri", move |c| {
        c.point_parameter(pname, [param as f32, 0.0, 0.0])
    })
}

/// # Safety
/// `params` is NULL or points to the values the spec gives `pname`.
#[no_mangle]
pub unsafe extern "C" fn glPointParameteriv(pname: GLenum, params: *const GLint) {
    // SAFETY: forwarded caller contract.
    let Some(values) = (unsafe { point_params(pname, params) }) else {
        return;
    };
    gl("glPointParameteriv", |c| {
        // Mesa's list compiler keeps only the first value (`save_PointParameteriv`),
        // also for GL_COMPILE_AND_EXECUTE (measured: (4, 5, 6) compiles as (4, 0, 0)).
        let values = match c.lists.is_compiling() {
            true => [values[0], 0.0, 0.0],
            false => values,
        };
        super::command(c, "glPointParameteriv", Call::Other, move |c| {
            c.point_parameter(pname, values)
        })
    })
}

#[no_mangle]
pub extern "C" fn glLineWidth(width: GLfloat) {
    gl_cmd("glLineWidth", move |c| c.line_width(width))
}

#[no_mangle]
pub extern "C" fn glHint(target: GLenum, mode: GLenum) {
    gl_cmd("glHint", move |c| c.hint(target, mode))
}

#[no_mangle]
pub extern "C" fn glFlush() {
    gl("glFlush", Context::flush)
}

#[no_mangle]
pub extern "C" fn glFinish() {
    gl("glFinish", Context::finish)
}

#[no_mangle]
pub extern "C" fn glGetError() -> GLenum {
    gl_or("glGetError", GL_NO_ERROR, |c| {
        if c.immediate.is_open() {
            // The spec: GL_INVALID_OPERATION inside glBegin/glEnd, returning 0.
            c.outside_begin_end().map(|_| 0)
        } else {
            Ok(c.take_error())
        }
    })
}

#[no_mangle]
pub extern "C" fn glGetString(name: GLenum) -> *const GLubyte {
    gl_or("glGetString", std::ptr::null(), |c| {
        c.string(name).map(|s| s.as_ptr() as *const GLubyte)
    })
}

/// Writes a queried value into `params` with `convert`.
///
/// # Safety
/// `params` is NULL or has room for every value of the queried pname.
unsafe fn write_values<T>(
    name: &'static str,
    pname: GLenum,
    params: *mut T,
    convert: impl Fn(&StateValue) -> Vec<T>,
) {
    gl(name, |c| {
        c.outside_begin_end()?;
        let value = c.query(pname)?;
        // SAFETY: NULL or room for the pname's values (caller contract).
        unsafe { write_array(params, convert(&value)) };
        Ok(())
    })
}

/// # Safety
/// `params` is NULL or has room for every value of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetBooleanv(pname: GLenum, params: *mut GLboolean) {
    // SAFETY: forwarded caller contract.
    unsafe {
        write_values("glGetBooleanv", pname, params, |v| {
            v.as_booleans().map(GLboolean::from).collect()
        })
    }
}

/// # Safety
/// `params` is NULL or has room for every value of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetIntegerv(pname: GLenum, params: *mut GLint) {
    // SAFETY: forwarded caller contract.
    unsafe {
        write_values("glGetIntegerv", pname, params, |v| {
            v.as_integers().collect()
        })
    }
}

/// # Safety
/// `params` is NULL or has room for every value of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetFloatv(pname: GLenum, params: *mut GLfloat) {
    // SAFETY: forwarded caller contract.
    unsafe {
        write_values("glGetFloatv", pname, params, |v| {
            v.values.iter().map(|&x| x as f32).collect()
        })
    }
}

/// # Safety
/// `params` is NULL or has room for every value of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetDoublev(pname: GLenum, params: *mut GLdouble) {
    // SAFETY: forwarded caller contract.
    unsafe { write_values("glGetDoublev", pname, params, |v| v.values.clone()) }
}

#[no_mangle]
pub extern "C" fn glPixelStorei(pname: GLenum, param: GLint) {
    gl("glPixelStorei", |c| c.pixel_store(pname, param.into()))
}

#[no_mangle]
pub extern "C" fn glPixelStoref(pname: GLenum, param: GLfloat) {
    gl("glPixelStoref", |c| c.pixel_store(pname, param.into()))
}

/// # Safety
/// `pixels` is NULL or has room for the packed image the pack state describes.
#[no_mangle]
pub unsafe extern "C" fn glReadPixels(
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *mut GLvoid,
) {
    gl("glReadPixels", |c| {
        let size = c.read_pixels_size(width, height, format, ty)?;
        if size == 0 {
            return Ok(());
        }
        let read =
            |c: &mut Context, dst: &mut [u8]| c.read_pixels([x, y, width, height], format, ty, dst);
        let mut access = super::pixel_buffers::datum_access(ty);
        if c.pixel_buffer(true) != 0 {
            // Mesa checks a pack buffer for the region clipped to the framebuffer, with
            // the unclipped pack state (readpix.c), and reads nothing outside it.
            let [w, h] = c.read_pixels_clipped([x, y, width, height])?;
            if w == 0 || h == 0 {
                return Ok(());
            }
            access = access.checking(c.read_pixels_size(w, h, format, ty)?);
        }
        // SAFETY: the caller provides `size` writable bytes, the size the spec's pack
        // rules give for these arguments (or a buffer offset).
        unsafe { super::pixel_buffers::pack_into(c, "glReadPixels", pixels, size, access, read) }
    })
}

/// glDrawBuffers (GL 2.0, GL_ARB_draw_buffers; compiled into lists, as Mesa's
/// `save_DrawBuffers`, with the buffers copied).
///
/// # Safety
/// `bufs` is NULL or points to `n` enums.
#[no_mangle]
pub unsafe extern "C" fn glDrawBuffers(n: GLsizei, bufs: *const GLenum) {
    let given = usize::try_from(n)
        .unwrap_or(0)
        .min(crate::state::MAX_DRAW_BUFFERS);
    // SAFETY: `given` ≤ n readable values (caller contract); NULL reads none.
    let buffers = unsafe { read_values(bufs, given) };
    gl_cmd("glDrawBuffers", move |c| c.draw_buffers(n, &buffers))
}
