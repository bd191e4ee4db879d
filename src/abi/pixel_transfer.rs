//! Entry points of the accumulation buffer (glClearAccum, glAccum), line stipple
//! (glLineStipple), pixel transfer and maps (glPixelTransfer*, glPixelMap*,
//! glGetPixelMap*) and glCopyPixels. All but the getters are recorded by display lists;
//! glPixelMap copies its table at call time. Table values convert as Mesa's `pixel.c`
//! converts them (`UINT_TO_FLOAT`, `USHORT_TO_FLOAT`, `FLOAT_TO_UINT`, and for
//! glGetPixelMapusv round-half-even; index maps keep integers).

use super::{gl, gl_cmd, read_values, write_array};
use crate::pixels::transfer::{is_index_map, MAX_PIXEL_MAP_TABLE};
use crate::types::*;

#[no_mangle]
pub extern "C" fn glClearAccum(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) {
    gl_cmd("glClearAccum", move |c| {
        c.clear_accum([red, green, blue, alpha])
    })
}

#[no_mangle]
pub extern "C" fn glAccum(op: GLenum, value: GLfloat) {
    gl_cmd("glAccum", move |c| c.accum(op, value))
}

#[no_mangle]
pub extern "C" fn glLineStipple(factor: GLint, pattern: GLushort) {
    gl_cmd("glLineStipple", move |c| c.line_stipple(factor, pattern))
}

#[no_mangle]
pub extern "C" fn glPixelTransferf(pname: GLenum, param: GLfloat) {
    gl_cmd("glPixelTransferf", move |c| c.pixel_transfer(pname, param))
}

#[no_mangle]
pub extern "C" fn glPixelTransferi(pname: GLenum, param: GLint) {
    gl_cmd("glPixelTransferi", move |c| {
        c.pixel_transfer(pname, param as GLfloat)
    })
}

/// Reads a glPixelMap table of `mapsize` values converted by `convert`; an invalid size
/// gives an empty table (the core raises the error), NULL gives None.
///
/// # Safety
/// `values` is NULL or points to `mapsize` readable values when 1 ≤ mapsize ≤ 256.
unsafe fn read_map<T: Copy>(
    mapsize: GLsizei,
    values: *const T,
    convert: impl Fn(T) -> f32,
) -> Option<Vec<f32>> {
    let size = usize::try_from(mapsize).unwrap_or(0);
    if !(1..=MAX_PIXEL_MAP_TABLE).contains(&size) {
        return Some(Vec::new());
    }
    if values.is_null() {
        return None;
    }
    // SAFETY: non-NULL with `size` readable values per this function's contract.
    let table = unsafe { read_values(values, size) };
    Some(table.into_iter().map(convert).collect())
}

fn pixel_map(name: &'static str, map: GLenum, table: Option<Vec<f32>>) {
    // A NULL table: nothing to store (Mesa would read through the pointer).
    if let Some(table) = table {
        gl_cmd(name, move |c| c.pixel_map(map, &table))
    }
}

/// # Safety
/// `values` is NULL or points to `mapsize` values.
#[no_mangle]
pub unsafe extern "C" fn glPixelMapfv(map: GLenum, mapsize: GLsizei, values: *const GLfloat) {
    // SAFETY: the caller passes NULL or `mapsize` readable values.
    let table = unsafe { read_map(mapsize, values, |v| v) };
    pixel_map("glPixelMapfv", map, table)
}

/// # Safety
/// `values` is NULL or points to `mapsize` values.
#[no_mangle]
pub unsafe extern "C" fn glPixelMapuiv(map: GLenum, mapsize: GLsizei, values: *const GLuint) {
    let index = is_index_map(map);
    // SAFETY: the caller passes NULL or `mapsize` readable values.
    let table = unsafe {
        read_map(mapsize, values, |v| {
            if index {
                v as f32
            } else {
                (f64::from(v) * (1.0 / 4294967295.0)) as f32
            }
        })
    };
    pixel_map("glPixelMapuiv", map, table)
}

/// # Safety
/// `values` is NULL or points to `mapsize` values.
#[no_mangle]
pub unsafe extern "C" fn glPixelMapusv(map: GLenum, mapsize: GLsizei, values: *const GLushort) {
    let index = is_index_map(map);
    // SAFETY: the caller passes NULL or `mapsize` readable values.
    let table = unsafe {
        read_map(mapsize, values, |v| {
            if index {
                f32::from(v)
            } else {
                f32::from(v) * (1.0 / 65535.0)
            }
        })
    };
    pixel_map("glPixelMapusv", map, table)
}

fn get_map(name: &'static str, map: GLenum) -> Vec<f32> {
    gl(name, |c| c.get_pixel_map(map))
}

/// # Safety
/// `values` is NULL or has room for the map's GL_PIXEL_MAP_*_SIZE values.
#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapfv(map: GLenum, values: *mut GLfloat) {
    let table = get_map("glGetPixelMapfv", map);
    // SAFETY: the caller's array has room for the map (caller contract).
    unsafe { write_array(values, table) }
}

/// # Safety
/// `values` is NULL or has room for the map's GL_PIXEL_MAP_*_SIZE values.
#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapuiv(map: GLenum, values: *mut GLuint) {
    let index = is_index_map(map);
    let table = get_map("glGetPixelMapuiv", map);
    let convert = move |v: f32| {
        if index {
            v as GLuint
        } else {
            (f64::from(v) * 4294967295.0) as GLuint
        }
    };
    // SAFETY: the caller's array has room for the map (caller contract).
    unsafe { write_array(values, table.into_iter().map(convert)) }
}

/// # Safety
/// `values` is NULL or has room for the map's GL_PIXEL_MAP_*_SIZE values.
#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapusv(map: GLenum, values: *mut GLushort) {
    let index = is_index_map(map);
    let table = get_map("glGetPixelMapusv", map);
    let convert = move |v: f32| {
        if index {
            v as GLushort
        } else {
            // CLAMPED_FLOAT_TO_USHORT: round half to even (measured: 0.5 reads 32768).
            (v.clamp(0.0, 1.0) * 65535.0).round_ties_even() as GLushort
        }
    };
    // SAFETY: the caller's array has room for the map (caller contract).
    unsafe { write_array(values, table.into_iter().map(convert)) }
}

#[no_mangle]
pub extern "C" fn glCopyPixels(x: GLint, y: GLint, width: GLsizei, height: GLsizei, ty: GLenum) {
    gl_cmd("glCopyPixels", move |c| {
        c.copy_pixels(x, y, width, height, ty)
    })
}
