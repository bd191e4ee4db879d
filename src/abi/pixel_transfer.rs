//! Entry points of the accumulation buffer (glClearAccum, glAccum), line stipple
//! (glLineStipple), pixel transfer and maps (glPixelTransfer*, glPixelMap*,
//! glGetPixelMap*) and glCopyPixels. All but the getters are recorded by display lists;
//! glPixelMap copies its table at call time (from the unpack buffer when one is bound),
//! and glGetPixelMap writes into the pack buffer when one is bound. Table values convert
//! as Mesa's `pixel.c` converts them (`UINT_TO_FLOAT`, `USHORT_TO_FLOAT`, `FLOAT_TO_UINT`,
//! and for glGetPixelMapusv round-half-even; index maps keep integers, but in
//! glGetPixelMapuiv).

use super::pixel_buffers::{pack_into, unpacked};
use super::{gl, gl_cmd};
use crate::pixels::transfer::{is_index_map, MAX_PIXEL_MAP_TABLE};
use crate::state::buffers::PixelAccess;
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

/// A value of a glPixelMap table as it lies in memory.
trait MapValue: Copy {
    const SIZE: usize;
    fn from_bytes(b: &[u8]) -> Self;
    fn to_bytes(self, out: &mut [u8]);
}

macro_rules! map_value {
    ($t:ty) => {
        impl MapValue for $t {
            const SIZE: usize = std::mem::size_of::<$t>();
            fn from_bytes(b: &[u8]) -> Self {
                <$t>::from_ne_bytes(b.try_into().expect("one value's bytes"))
            }
            fn to_bytes(self, out: &mut [u8]) {
                out.copy_from_slice(&self.to_ne_bytes());
            }
        }
    };
}
map_value!(f32);
map_value!(u32);
map_value!(u16);

/// glPixelMap*: reads the table of `mapsize` values (from client memory, or the unpack
/// buffer at offset `values`), converts each by `convert` and sets the map. An invalid
/// size gives an empty table (the core raises the error); NULL stores nothing (Mesa
/// would read through the pointer).
///
/// # Safety
/// With no unpack buffer bound, `values` is NULL or points to `mapsize` readable values
/// when 1 ≤ mapsize ≤ 256.
unsafe fn pixel_map<T: MapValue>(
    name: &'static str,
    map: GLenum,
    mapsize: GLsizei,
    values: *const T,
    convert: impl Fn(T) -> f32,
) {
    let size = usize::try_from(mapsize).unwrap_or(0);
    let table = if (1..=MAX_PIXEL_MAP_TABLE).contains(&size) {
        let read = |bytes: Option<&[u8]>| {
            let bytes = bytes?;
            let table = bytes
                .chunks_exact(T::SIZE)
                .map(|b| convert(T::from_bytes(b)));
            Some(table.collect::<Vec<f32>>())
        };
        // Mesa maps the buffer for itself here: a program's mapping does not matter.
        let access = PixelAccess::aligned(T::SIZE).while_mapped();
        // SAFETY: forwarded caller contract.
        let read = unsafe { unpacked(name, values.cast(), size * T::SIZE, access, read) };
        let Some(Some(table)) = read else {
            return;
        };
        table
    } else {
        Vec::new()
    };
    gl_cmd(name, move |c| c.pixel_map(map, &table))
}

/// # Safety
/// `values` is NULL or points to `mapsize` values (or is an unpack buffer offset).
#[no_mangle]
pub unsafe extern "C" fn glPixelMapfv(map: GLenum, mapsize: GLsizei, values: *const GLfloat) {
    // SAFETY: the caller passes NULL or `mapsize` readable values.
    unsafe { pixel_map("glPixelMapfv", map, mapsize, values, |v| v) }
}

/// # Safety
/// `values` is NULL or points to `mapsize` values (or is an unpack buffer offset).
#[no_mangle]
pub unsafe extern "C" fn glPixelMapuiv(map: GLenum, mapsize: GLsizei, values: *const GLuint) {
    let index = is_index_map(map);
    let convert = move |v: GLuint| {
        if index {
            v as f32
        } else {
            (f64::from(v) * (1.0 / 4294967295.0)) as f32
        }
    };
    // SAFETY: the caller passes NULL or `mapsize` readable values.
    unsafe { pixel_map("glPixelMapuiv", map, mapsize, values, convert) }
}

/// # Safety
/// `values` is NULL or points to `mapsize` values (or is an unpack buffer offset).
#[no_mangle]
pub unsafe extern "C" fn glPixelMapusv(map: GLenum, mapsize: GLsizei, values: *const GLushort) {
    let index = is_index_map(map);
    let convert = move |v: GLushort| {
        if index {
            f32::from(v)
        } else {
            f32::from(v) * (1.0 / 65535.0)
        }
    };
    // SAFETY: the caller passes NULL or `mapsize` readable values.
    unsafe { pixel_map("glPixelMapusv", map, mapsize, values, convert) }
}

/// glGetPixelMap*: writes the map's values, each converted by `convert`, to client
/// memory at `values` or the pack buffer at that offset.
///
/// # Safety
/// With no pack buffer bound, `values` is NULL or has room for the map's
/// GL_PIXEL_MAP_*_SIZE values.
unsafe fn get_map<T: MapValue>(
    name: &'static str,
    map: GLenum,
    values: *mut T,
    convert: impl Fn(f32) -> T,
) {
    gl(name, |c| {
        let table = c.get_pixel_map(map)?;
        let write = |_: &mut crate::state::Context, dst: &mut [u8]| {
            for (out, &v) in dst.chunks_exact_mut(T::SIZE).zip(&table) {
                convert(v).to_bytes(out);
            }
            Ok(())
        };
        let size = table.len() * T::SIZE;
        let access = PixelAccess::aligned(T::SIZE).while_mapped();
        // SAFETY: forwarded caller contract.
        unsafe { pack_into(c, name, values.cast(), size, access, write) }
    })
}

/// # Safety
/// `values` is NULL or has room for the map's GL_PIXEL_MAP_*_SIZE values (or is a pack
/// buffer offset).
#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapfv(map: GLenum, values: *mut GLfloat) {
    // SAFETY: the caller's array has room for the map (caller contract).
    unsafe { get_map("glGetPixelMapfv", map, values, |v| v) }
}

/// # Safety
/// `values` is NULL or has room for the map's GL_PIXEL_MAP_*_SIZE values (or is a pack
/// buffer offset).
#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapuiv(map: GLenum, values: *mut GLuint) {
    // Mesa's: GL_PIXEL_MAP_S_TO_S copies its table's float bits (a memcpy of the floats);
    // every other map, GL_PIXEL_MAP_I_TO_I too, is FLOAT_TO_UINT, an unclamped (GLuint) of
    // a double that x86 converts through a 64-bit integer (0 outside its range): index
    // 3 reads 4294967293 (measured).
    let stencil = map == crate::enums::GL_PIXEL_MAP_S_TO_S;
    let convert = move |v: f32| {
        let x = f64::from(v) * 4294967295.0;
        match stencil {
            true => v.to_bits(),
            false if x.abs() < 9.223_372_036_854_776e18 => x as i64 as GLuint,
            false => 0,
        }
    };
    // SAFETY: the caller's array has room for the map (caller contract).
    unsafe { get_map("glGetPixelMapuiv", map, values, convert) }
}

/// # Safety
/// `values` is NULL or has room for the map's GL_PIXEL_MAP_*_SIZE values (or is a pack
/// buffer offset).
#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapusv(map: GLenum, values: *mut GLushort) {
    let index = is_index_map(map);
    let convert = move |v: f32| {
        if index {
            v as GLushort
        } else {
            // CLAMPED_FLOAT_TO_USHORT: round half to even (measured: 0.5 reads 32768).
            (v.clamp(0.0, 1.0) * 65535.0).round_ties_even() as GLushort
        }
    };
    // SAFETY: the caller's array has room for the map (caller contract).
    unsafe { get_map("glGetPixelMapusv", map, values, convert) }
}

#[no_mangle]
pub extern "C" fn glCopyPixels(x: GLint, y: GLint, width: GLsizei, height: GLsizei, ty: GLenum) {
    gl_cmd("glCopyPixels", move |c| {
        c.copy_pixels(x, y, width, height, ty)
    })
}
