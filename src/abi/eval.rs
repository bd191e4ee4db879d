//! Evaluator entry points: glMap1/2, glMapGrid1/2, glEvalCoord1/2, glEvalPoint1/2,
//! glEvalMesh1/2 and glGetMap. glMap* copies the control points here, at call time,
//! packed as Mesa packs them (so a display list keeps its own copy); the GL errors the
//! arguments raise are raised when the command executes, as for any recorded command.

use super::{gl, gl_cmd, read_array, write_array, Component};
use crate::state::eval::{check_map, components, MapPoints};
use crate::types::*;

/// One parametric axis of a map as glMap gives it: the range, the distance between
/// control points (in values) and their count.
#[derive(Clone, Copy)]
struct Axis {
    range: [f32; 2],
    stride: GLint,
    order: GLint,
}

/// The v axis of a 1D map.
const NO_AXIS: Axis = Axis {
    range: [0.0, 1.0],
    stride: 0,
    order: 0,
};

/// Copies the `u.order` (× `v.order` for a 2D map, `two`) control points of `target`
/// from `points`; the error when the arguments are invalid (the core raises it).
///
/// # Safety
/// `points` is NULL or holds the points the strides and orders describe.
unsafe fn copy_points<T: Component>(
    two: bool,
    target: GLenum,
    u: Axis,
    v: Axis,
    points: *const T,
) -> Result<MapPoints, crate::state::GlError> {
    let (ustride, uorder, vstride, vorder) = (u.stride, u.order, v.stride, v.order);
    let (u, v) = (u.range, v.range);
    let vs = two.then_some((v, vstride, vorder));
    check_map(target, u, ustride, uorder, vs, !points.is_null())?;
    let k = components(target).expect("checked");
    let (us, vs) = (ustride as usize, vstride.max(0) as usize);
    let mut packed = Vec::with_capacity(uorder as usize * vorder.max(1) as usize * k);
    for i in 0..uorder as usize {
        for j in 0..vorder.max(1) as usize {
            let base = i * us + if two { j * vs } else { 0 };
            for c in 0..k {
                // SAFETY: within the points the caller's strides and orders describe.
                packed.push(unsafe { points.add(base + c).read_unaligned() }.value());
            }
        }
    }
    Ok(MapPoints {
        target,
        u,
        uorder,
        v,
        vorder: if two { vorder } else { 0 },
        points: Some(packed),
    })
}

/// Records glMap1/glMap2 with its copied points, or the error its arguments raise.
fn map(name: &'static str, points: Result<MapPoints, crate::state::GlError>) {
    match points {
        Ok(m) => gl_cmd(name, move |c| c.map(&m)),
        Err(e) => gl_cmd(name, move |c| {
            c.outside_begin_end()?;
            Err(e.clone())
        }),
    }
}

/// # Safety
/// `points` is NULL or holds `order` points `stride` floats apart.
#[no_mangle]
pub unsafe extern "C" fn glMap1f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    stride: GLint,
    order: GLint,
    points: *const GLfloat,
) {
    let u = Axis {
        range: [u1, u2],
        stride,
        order,
    };
    // SAFETY: forwarded caller contract.
    let m = unsafe { copy_points(false, target, u, NO_AXIS, points) };
    map("glMap1f", m)
}

/// # Safety
/// `points` is NULL or holds `order` points `stride` doubles apart.
#[no_mangle]
pub unsafe extern "C" fn glMap1d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    stride: GLint,
    order: GLint,
    points: *const GLdouble,
) {
    let u = Axis {
        range: [u1 as f32, u2 as f32],
        stride,
        order,
    };
    // SAFETY: forwarded caller contract.
    let m = unsafe { copy_points(false, target, u, NO_AXIS, points) };
    map("glMap1d", m)
}

/// # Safety
/// `points` is NULL or holds `uorder` × `vorder` points `ustride` / `vstride` floats apart.
#[no_mangle]
pub unsafe extern "C" fn glMap2f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    ustride: GLint,
    uorder: GLint,
    v1: GLfloat,
    v2: GLfloat,
    vstride: GLint,
    vorder: GLint,
    points: *const GLfloat,
) {
    let u = Axis {
        range: [u1, u2],
        stride: ustride,
        order: uorder,
    };
    let v = Axis {
        range: [v1, v2],
        stride: vstride,
        order: vorder,
    };
    // SAFETY: forwarded caller contract.
    let m = unsafe { copy_points(true, target, u, v, points) };
    map("glMap2f", m)
}

/// # Safety
/// `points` is NULL or holds `uorder` × `vorder` points `ustride` / `vstride` doubles apart.
#[no_mangle]
pub unsafe extern "C" fn glMap2d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    ustride: GLint,
    uorder: GLint,
    v1: GLdouble,
    v2: GLdouble,
    vstride: GLint,
    vorder: GLint,
    points: *const GLdouble,
) {
    let u = Axis {
        range: [u1 as f32, u2 as f32],
        stride: ustride,
        order: uorder,
    };
    let v = Axis {
        range: [v1 as f32, v2 as f32],
        stride: vstride,
        order: vorder,
    };
    // SAFETY: forwarded caller contract.
    let m = unsafe { copy_points(true, target, u, v, points) };
    map("glMap2d", m)
}

#[no_mangle]
pub extern "C" fn glMapGrid1f(un: GLint, u1: GLfloat, u2: GLfloat) {
    gl_cmd("glMapGrid1f", move |c| c.map_grid(un, [u1, u2], None))
}

#[no_mangle]
pub extern "C" fn glMapGrid1d(un: GLint, u1: GLdouble, u2: GLdouble) {
    let u = [u1 as f32, u2 as f32];
    gl_cmd("glMapGrid1d", move |c| c.map_grid(un, u, None))
}

#[no_mangle]
pub extern "C" fn glMapGrid2f(
    un: GLint,
    u1: GLfloat,
    u2: GLfloat,
    vn: GLint,
    v1: GLfloat,
    v2: GLfloat,
) {
    gl_cmd("glMapGrid2f", move |c| {
        c.map_grid(un, [u1, u2], Some((vn, [v1, v2])))
    })
}

#[no_mangle]
pub extern "C" fn glMapGrid2d(
    un: GLint,
    u1: GLdouble,
    u2: GLdouble,
    vn: GLint,
    v1: GLdouble,
    v2: GLdouble,
) {
    let (u, v) = ([u1 as f32, u2 as f32], [v1 as f32, v2 as f32]);
    gl_cmd("glMapGrid2d", move |c| c.map_grid(un, u, Some((vn, v))))
}

#[no_mangle]
pub extern "C" fn glEvalCoord1f(u: GLfloat) {
    gl_cmd("glEvalCoord1f", move |c| c.eval_coord1(u))
}

#[no_mangle]
pub extern "C" fn glEvalCoord1d(u: GLdouble) {
    glEvalCoord1f(u as f32)
}

/// # Safety
/// `u` is NULL or points to one value.
#[no_mangle]
pub unsafe extern "C" fn glEvalCoord1fv(u: *const GLfloat) {
    // SAFETY: the caller passes NULL or one readable value.
    if let Some([u]) = unsafe { read_array::<_, 1>(u) } {
        glEvalCoord1f(u)
    }
}

/// # Safety
/// `u` is NULL or points to one value.
#[no_mangle]
pub unsafe extern "C" fn glEvalCoord1dv(u: *const GLdouble) {
    // SAFETY: the caller passes NULL or one readable value.
    if let Some([u]) = unsafe { read_array::<_, 1>(u) } {
        glEvalCoord1f(u as f32)
    }
}

#[no_mangle]
pub extern "C" fn glEvalCoord2f(u: GLfloat, v: GLfloat) {
    gl_cmd("glEvalCoord2f", move |c| c.eval_coord2(u, v))
}

#[no_mangle]
pub extern "C" fn glEvalCoord2d(u: GLdouble, v: GLdouble) {
    glEvalCoord2f(u as f32, v as f32)
}

/// # Safety
/// `u` is NULL or points to two values.
#[no_mangle]
pub unsafe extern "C" fn glEvalCoord2fv(u: *const GLfloat) {
    // SAFETY: the caller passes NULL or two readable values.
    if let Some([u, v]) = unsafe { read_array::<_, 2>(u) } {
        glEvalCoord2f(u, v)
    }
}

/// # Safety
/// `u` is NULL or points to two values.
#[no_mangle]
pub unsafe extern "C" fn glEvalCoord2dv(u: *const GLdouble) {
    // SAFETY: the caller passes NULL or two readable values.
    if let Some([u, v]) = unsafe { read_array::<_, 2>(u) } {
        glEvalCoord2f(u as f32, v as f32)
    }
}

#[no_mangle]
pub extern "C" fn glEvalPoint1(i: GLint) {
    gl_cmd("glEvalPoint1", move |c| c.eval_point1(i))
}

#[no_mangle]
pub extern "C" fn glEvalPoint2(i: GLint, j: GLint) {
    gl_cmd("glEvalPoint2", move |c| c.eval_point2(i, j))
}

#[no_mangle]
pub extern "C" fn glEvalMesh1(mode: GLenum, i1: GLint, i2: GLint) {
    gl_cmd("glEvalMesh1", move |c| c.eval_mesh1(mode, i1, i2))
}

#[no_mangle]
pub extern "C" fn glEvalMesh2(mode: GLenum, i1: GLint, i2: GLint, j1: GLint, j2: GLint) {
    gl_cmd("glEvalMesh2", move |c| c.eval_mesh2(mode, i1, i2, j1, j2))
}

/// # Safety
/// `v` is NULL or has room for the values `query` returns for `target`.
#[no_mangle]
pub unsafe extern "C" fn glGetMapfv(target: GLenum, query: GLenum, v: *mut GLfloat) {
    let values = gl("glGetMapfv", |c| c.get_map(target, query));
    // SAFETY: the caller provides room for the query's values.
    unsafe { write_array(v, values) }
}

/// # Safety
/// `v` is NULL or has room for the values `query` returns for `target`.
#[no_mangle]
pub unsafe extern "C" fn glGetMapdv(target: GLenum, query: GLenum, v: *mut GLdouble) {
    let values = gl("glGetMapdv", |c| c.get_map(target, query));
    // SAFETY: the caller provides room for the query's values.
    unsafe { write_array(v, values.into_iter().map(f64::from)) }
}

/// # Safety
/// `v` is NULL or has room for the values `query` returns for `target`.
#[no_mangle]
pub unsafe extern "C" fn glGetMapiv(target: GLenum, query: GLenum, v: *mut GLint) {
    let values = gl("glGetMapiv", |c| c.get_map(target, query));
    // Mesa rounds coefficients and domains with lroundf.
    // SAFETY: the caller provides room for the query's values.
    unsafe { write_array(v, values.into_iter().map(|x| x.round() as GLint)) }
}
