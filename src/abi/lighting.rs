//! Lighting entry points: glLight*, glMaterial*, glLightModel*, glColorMaterial and the
//! getters. Vector forms read as many values as the parameter has (from `pname`).

use super::{gl, gl_cmd, read_components, write_array, Component};
use crate::state::lighting::{
    is_color_param, light_model_param_count, light_param_count, material_param_count,
};
use crate::state::{Context, GlResult};
use crate::types::*;

/// Reads a parameter vector of `count(pname)` values (none for an unknown pname, which
/// the core rejects), converting integers as the parameter asks.
///
/// # Safety
/// `params` is NULL or points to the parameter's values.
unsafe fn read_params<T: Component>(
    params: *const T,
    pname: GLenum,
    count: fn(GLenum) -> Option<usize>,
    integer: bool,
) -> Vec<f32> {
    let n = count(pname).unwrap_or(0);
    // SAFETY: n values are readable (caller contract, n from pname).
    unsafe { read_components(params, n, integer && is_color_param(pname)) }
}

/// Writes the getter's values converted by `convert`.
///
/// # Safety
/// `params` is NULL or has room for the parameter's values.
unsafe fn write_params<T>(
    name: &'static str,
    params: *mut T,
    get: impl FnOnce(&Context) -> GlResult<Vec<f32>>,
    convert: impl Fn(f32) -> T,
) {
    gl(name, |c| {
        let values = get(c)?;
        // SAFETY: NULL or room for every value (caller contract).
        unsafe { write_array(params, values.into_iter().map(&convert)) };
        Ok(())
    })
}

/// Mesa's FLOAT_TO_INT, for colours read as integers.
pub(super) fn float_to_int(v: f32) -> GLint {
    (v.clamp(-1.0, 1.0) as f64 * 2147483647.0) as GLint
}

#[no_mangle]
pub extern "C" fn glLightf(light: GLenum, pname: GLenum, param: GLfloat) {
    gl_cmd("glLightf", move |c| c.light(light, pname, &[param], true))
}

#[no_mangle]
pub extern "C" fn glLighti(light: GLenum, pname: GLenum, param: GLint) {
    gl_cmd("glLighti", move |c| {
        c.light(light, pname, &[param as f32], true)
    })
}

/// # Safety
/// `params` is NULL or points to the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glLightfv(light: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_params(params, pname, light_param_count, false) };
    gl_cmd("glLightfv", move |c| c.light(light, pname, &v, false))
}

/// # Safety
/// `params` is NULL or points to the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glLightiv(light: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_params(params, pname, light_param_count, true) };
    gl_cmd("glLightiv", move |c| c.light(light, pname, &v, false))
}

#[no_mangle]
pub extern "C" fn glMaterialf(face: GLenum, pname: GLenum, param: GLfloat) {
    gl_cmd("glMaterialf", move |c| {
        c.material(face, pname, &[param], true)
    })
}

#[no_mangle]
pub extern "C" fn glMateriali(face: GLenum, pname: GLenum, param: GLint) {
    gl_cmd("glMateriali", move |c| {
        c.material(face, pname, &[param as f32], true)
    })
}

/// # Safety
/// `params` is NULL or points to the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glMaterialfv(face: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_params(params, pname, material_param_count, false) };
    gl_cmd("glMaterialfv", move |c| c.material(face, pname, &v, false))
}

/// # Safety
/// `params` is NULL or points to the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glMaterialiv(face: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_params(params, pname, material_param_count, true) };
    gl_cmd("glMaterialiv", move |c| c.material(face, pname, &v, false))
}

#[no_mangle]
pub extern "C" fn glLightModelf(pname: GLenum, param: GLfloat) {
    gl_cmd("glLightModelf", move |c| {
        c.light_model(pname, &[param], true)
    })
}

#[no_mangle]
pub extern "C" fn glLightModeli(pname: GLenum, param: GLint) {
    gl_cmd("glLightModeli", move |c| {
        c.light_model(pname, &[param as f32], true)
    })
}

/// # Safety
/// `params` is NULL or points to the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glLightModelfv(pname: GLenum, params: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_params(params, pname, light_model_param_count, false) };
    gl_cmd("glLightModelfv", move |c| c.light_model(pname, &v, false))
}

/// # Safety
/// `params` is NULL or points to the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glLightModeliv(pname: GLenum, params: *const GLint) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_params(params, pname, light_model_param_count, true) };
    gl_cmd("glLightModeliv", move |c| c.light_model(pname, &v, false))
}

#[no_mangle]
pub extern "C" fn glColorMaterial(face: GLenum, mode: GLenum) {
    gl_cmd("glColorMaterial", move |c| c.color_material(face, mode))
}

/// # Safety
/// `params` is NULL or has room for the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glGetLightfv(light: GLenum, pname: GLenum, params: *mut GLfloat) {
    // SAFETY: forwarded caller contract.
    unsafe { write_params("glGetLightfv", params, |c| c.get_light(light, pname), |v| v) }
}

/// # Safety
/// `params` is NULL or has room for the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glGetLightiv(light: GLenum, pname: GLenum, params: *mut GLint) {
    let color = is_color_param(pname);
    let convert = move |v: f32| if color { float_to_int(v) } else { v as GLint };
    // SAFETY: forwarded caller contract.
    unsafe {
        write_params(
            "glGetLightiv",
            params,
            |c| c.get_light(light, pname),
            convert,
        )
    }
}

/// # Safety
/// `params` is NULL or has room for the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glGetMaterialfv(face: GLenum, pname: GLenum, params: *mut GLfloat) {
    // SAFETY: forwarded caller contract.
    unsafe {
        write_params(
            "glGetMaterialfv",
            params,
            |c| c.get_material(face, pname),
            |v| v,
        )
    }
}

/// # Safety
/// `params` is NULL or has room for the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glGetMaterialiv(face: GLenum, pname: GLenum, params: *mut GLint) {
    let color = is_color_param(pname);
    let convert = move |v: f32| {
        if color {
            float_to_int(v)
        } else {
            v.round() as GLint
        }
    };
    // SAFETY: forwarded caller contract.
    unsafe {
        write_params(
            "glGetMaterialiv",
            params,
            |c| c.get_material(face, pname),
            convert,
        )
    }
}
