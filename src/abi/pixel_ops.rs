//! Raster-position and pixel-rectangle entry points: glRasterPos*, glWindowPos*,
//! glPixelZoom, glBitmap, glDrawPixels, glPolygonStipple, glGetPolygonStipple. All but
//! the getter are recorded by display lists; while a list is compiled, the image is
//! copied at call time (as the spec says), with the unpack pixel-store state it was laid
//! out by. Otherwise the core reads the program's memory (or the unpack buffer) in
//! place (`pixel_buffers`).

use super::pixel_buffers::{datum_access, pack_into, unpack_command, unpacked};
use super::{gl, gl_cmd, gl_or, read_array, Component};
use crate::pixels::PixelStore;
use crate::state::buffers::PixelAccess;
use crate::types::*;

fn raster_pos(name: &'static str, p: [f32; 4]) {
    gl_cmd(name, move |c| {
        c.raster_pos(p)?;
        c.raster_pos_hit();
        Ok(())
    })
}

fn window_pos(name: &'static str, x: f32, y: f32, z: f32) {
    gl_cmd(name, move |c| {
        c.window_pos(x, y, z)?;
        c.raster_pos_hit();
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glRasterPos2s(x: GLshort, y: GLshort) {
    raster_pos("glRasterPos2s", [x.value(), y.value(), 0.0, 1.0])
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos2sv(v: *const GLshort) {
    // SAFETY: the caller passes NULL or 2 readable values.
    if let Some([x, y]) = unsafe { read_array::<_, 2>(v) } {
        glRasterPos2s(x, y);
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos2i(x: GLint, y: GLint) {
    raster_pos("glRasterPos2i", [x.value(), y.value(), 0.0, 1.0])
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos2iv(v: *const GLint) {
    // SAFETY: the caller passes NULL or 2 readable values.
    if let Some([x, y]) = unsafe { read_array::<_, 2>(v) } {
        glRasterPos2i(x, y);
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos2f(x: GLfloat, y: GLfloat) {
    raster_pos("glRasterPos2f", [x.value(), y.value(), 0.0, 1.0])
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos2fv(v: *const GLfloat) {
    // SAFETY: the caller passes NULL or 2 readable values.
    if let Some([x, y]) = unsafe { read_array::<_, 2>(v) } {
        glRasterPos2f(x, y);
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos2d(x: GLdouble, y: GLdouble) {
    raster_pos("glRasterPos2d", [x.value(), y.value(), 0.0, 1.0])
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos2dv(v: *const GLdouble) {
    // SAFETY: the caller passes NULL or 2 readable values.
    if let Some([x, y]) = unsafe { read_array::<_, 2>(v) } {
        glRasterPos2d(x, y);
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos3s(x: GLshort, y: GLshort, z: GLshort) {
    raster_pos("glRasterPos3s", [x.value(), y.value(), z.value(), 1.0])
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos3sv(v: *const GLshort) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some([x, y, z]) = unsafe { read_array::<_, 3>(v) } {
        glRasterPos3s(x, y, z);
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos3i(x: GLint, y: GLint, z: GLint) {
    raster_pos("glRasterPos3i", [x.value(), y.value(), z.value(), 1.0])
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos3iv(v: *const GLint) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some([x, y, z]) = unsafe { read_array::<_, 3>(v) } {
        glRasterPos3i(x, y, z);
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    raster_pos("glRasterPos3f", [x.value(), y.value(), z.value(), 1.0])
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos3fv(v: *const GLfloat) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some([x, y, z]) = unsafe { read_array::<_, 3>(v) } {
        glRasterPos3f(x, y, z);
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    raster_pos("glRasterPos3d", [x.value(), y.value(), z.value(), 1.0])
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos3dv(v: *const GLdouble) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some([x, y, z]) = unsafe { read_array::<_, 3>(v) } {
        glRasterPos3d(x, y, z);
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    raster_pos(
        "glRasterPos4s",
        [x.value(), y.value(), z.value(), w.value()],
    )
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos4sv(v: *const GLshort) {
    // SAFETY: the caller passes NULL or 4 readable values.
    if let Some([x, y, z, w]) = unsafe { read_array::<_, 4>(v) } {
        glRasterPos4s(x, y, z, w);
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos4i(x: GLint, y: GLint, z: GLint, w: GLint) {
    raster_pos(
        "glRasterPos4i",
        [x.value(), y.value(), z.value(), w.value()],
    )
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos4iv(v: *const GLint) {
    // SAFETY: the caller passes NULL or 4 readable values.
    if let Some([x, y, z, w]) = unsafe { read_array::<_, 4>(v) } {
        glRasterPos4i(x, y, z, w);
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    raster_pos(
        "glRasterPos4f",
        [x.value(), y.value(), z.value(), w.value()],
    )
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos4fv(v: *const GLfloat) {
    // SAFETY: the caller passes NULL or 4 readable values.
    if let Some([x, y, z, w]) = unsafe { read_array::<_, 4>(v) } {
        glRasterPos4f(x, y, z, w);
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    raster_pos(
        "glRasterPos4d",
        [x.value(), y.value(), z.value(), w.value()],
    )
}

/// # Safety
/// `v` is NULL or points to 4 values.
#[no_mangle]
pub unsafe extern "C" fn glRasterPos4dv(v: *const GLdouble) {
    // SAFETY: the caller passes NULL or 4 readable values.
    if let Some([x, y, z, w]) = unsafe { read_array::<_, 4>(v) } {
        glRasterPos4d(x, y, z, w);
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos2s(x: GLshort, y: GLshort) {
    window_pos("glWindowPos2s", x.value(), y.value(), 0.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos2sv(v: *const GLshort) {
    // SAFETY: the caller passes NULL or 2 readable values.
    if let Some([x, y]) = unsafe { read_array::<_, 2>(v) } {
        glWindowPos2s(x, y);
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos2i(x: GLint, y: GLint) {
    window_pos("glWindowPos2i", x.value(), y.value(), 0.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos2iv(v: *const GLint) {
    // SAFETY: the caller passes NULL or 2 readable values.
    if let Some([x, y]) = unsafe { read_array::<_, 2>(v) } {
        glWindowPos2i(x, y);
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos2f(x: GLfloat, y: GLfloat) {
    window_pos("glWindowPos2f", x.value(), y.value(), 0.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos2fv(v: *const GLfloat) {
    // SAFETY: the caller passes NULL or 2 readable values.
    if let Some([x, y]) = unsafe { read_array::<_, 2>(v) } {
        glWindowPos2f(x, y);
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos2d(x: GLdouble, y: GLdouble) {
    window_pos("glWindowPos2d", x.value(), y.value(), 0.0)
}

/// # Safety
/// `v` is NULL or points to 2 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos2dv(v: *const GLdouble) {
    // SAFETY: the caller passes NULL or 2 readable values.
    if let Some([x, y]) = unsafe { read_array::<_, 2>(v) } {
        glWindowPos2d(x, y);
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos3s(x: GLshort, y: GLshort, z: GLshort) {
    window_pos("glWindowPos3s", x.value(), y.value(), z.value())
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos3sv(v: *const GLshort) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some([x, y, z]) = unsafe { read_array::<_, 3>(v) } {
        glWindowPos3s(x, y, z);
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos3i(x: GLint, y: GLint, z: GLint) {
    window_pos("glWindowPos3i", x.value(), y.value(), z.value())
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos3iv(v: *const GLint) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some([x, y, z]) = unsafe { read_array::<_, 3>(v) } {
        glWindowPos3i(x, y, z);
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    window_pos("glWindowPos3f", x.value(), y.value(), z.value())
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos3fv(v: *const GLfloat) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some([x, y, z]) = unsafe { read_array::<_, 3>(v) } {
        glWindowPos3f(x, y, z);
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    window_pos("glWindowPos3d", x.value(), y.value(), z.value())
}

/// # Safety
/// `v` is NULL or points to 3 values.
#[no_mangle]
pub unsafe extern "C" fn glWindowPos3dv(v: *const GLdouble) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some([x, y, z]) = unsafe { read_array::<_, 3>(v) } {
        glWindowPos3d(x, y, z);
    }
}

#[no_mangle]
pub extern "C" fn glPixelZoom(xfactor: GLfloat, yfactor: GLfloat) {
    gl_cmd("glPixelZoom", move |c| c.pixel_zoom(xfactor, yfactor))
}

/// The unpack store and the bytes a command's image covers; None without a current
/// context.
fn source(
    name: &'static str,
    f: impl FnOnce(&crate::state::Context) -> (PixelStore, Option<usize>),
) -> Option<(PixelStore, Option<usize>)> {
    gl_or(name, None, |c| Ok(Some(f(c))))
}

/// # Safety
/// `bitmap` is NULL or points to the `width` x `height` bits that the unpack
/// pixel-store parameters lay out (GL 1.5 §3.6.4), or is an offset into the buffer
/// bound to GL_PIXEL_UNPACK_BUFFER.
#[no_mangle]
pub unsafe extern "C" fn glBitmap(
    width: GLsizei,
    height: GLsizei,
    xorig: GLfloat,
    yorig: GLfloat,
    xmove: GLfloat,
    ymove: GLfloat,
    bitmap: *const GLubyte,
) {
    let Some((store, size)) = source("glBitmap", |c| c.bitmap_source(width, height)) else {
        return;
    };
    let (origin, step) = ([xorig, yorig], [xmove, ymove]);
    // SAFETY: the caller provides the image the unpack rules give `size` bytes for, for
    // the duration of this call (or a buffer offset).
    unsafe {
        unpack_command(
            "glBitmap",
            bitmap.cast(),
            size,
            PixelAccess::aligned(1),
            true,
            move |c, data| {
                c.bitmap_feedback(width, height, step)
                    .unwrap_or_else(|| c.bitmap(width, height, origin, step, data, &store))
            },
        )
    }
}

/// # Safety
/// `pixels` is NULL or points to the `width` x `height` image of `format` and `type_`
/// that the unpack pixel-store parameters lay out (GL 1.5 §3.6.4), or is an offset into
/// the buffer bound to GL_PIXEL_UNPACK_BUFFER.
#[no_mangle]
pub unsafe extern "C" fn glDrawPixels(
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    let Some((store, size)) = source("glDrawPixels", |c| {
        c.draw_pixels_source(width, height, format, type_)
    }) else {
        return;
    };
    let access = datum_access(type_);
    // SAFETY: the caller provides the image the unpack rules give `size` bytes for, for
    // the duration of this call (or a buffer offset).
    unsafe {
        unpack_command(
            "glDrawPixels",
            pixels,
            size,
            access,
            true,
            move |c, data| {
                c.draw_pixels_feedback(width, height, format, type_)
                    .unwrap_or_else(|| c.draw_pixels(width, height, format, type_, &store, data))
            },
        )
    }
}

/// # Safety
/// `mask` is NULL or points to the 32×32 bitmap the unpack pixel-store parameters lay
/// out, or is an offset into the buffer bound to GL_PIXEL_UNPACK_BUFFER.
#[no_mangle]
pub unsafe extern "C" fn glPolygonStipple(mask: *const GLubyte) {
    let Some((store, compiling)) = gl_or("glPolygonStipple", None, |c| {
        Ok(Some((c.state.unpack, c.lists.is_compiling())))
    }) else {
        return;
    };
    // A list compiled from a pixel buffer reads it also while mapped, as Mesa's does.
    let access = match compiling {
        true => PixelAccess::aligned(1).while_mapped(),
        false => PixelAccess::aligned(1),
    };
    let Ok(size) = crate::pixels::unpack::bitmap_size(32, 32, &store) else {
        return;
    };
    let rows = |data: Option<&[u8]>| {
        let bitmap = crate::pixels::unpack::Image::bitmap(32, 32, &store, data?).ok()?;
        Some(std::array::from_fn(|j| {
            (0..32).fold(0u32, |row, i| {
                row | (u32::from(bitmap.bit(i, j)) << (31 - i))
            })
        }))
    };
    // SAFETY: the caller provides the bitmap the unpack rules give `size` bytes for (or
    // a buffer offset).
    let Some(Some(rows)) =
        (unsafe { unpacked("glPolygonStipple", mask.cast(), size, access, rows) })
    else {
        return;
    };
    let rows: [u32; 32] = rows;
    gl_cmd("glPolygonStipple", move |c| c.polygon_stipple(rows))
}

/// # Safety
/// `mask` is NULL or has room for the 32×32 bitmap the pack pixel-store parameters lay
/// out, or is an offset into the buffer bound to GL_PIXEL_PACK_BUFFER.
#[no_mangle]
pub unsafe extern "C" fn glGetPolygonStipple(mask: *mut GLubyte) {
    gl("glGetPolygonStipple", |c| {
        c.outside_begin_end()?;
        let (rows, store) = (c.state.polygon_stipple, c.state.pack);
        let size = crate::pixels::unpack::bitmap_size(32, 32, &store)
            .map_err(|e| crate::state::GlError::new(e.code(), e.reason()))?;
        // Bit layout per GL 1.5 §4.3.2 for GL_BITMAP: rows of row_length (or 32) bits,
        // padded to the alignment, after skip_rows rows and skip_pixels bits.
        let row_bits = if store.row_length > 0 {
            store.row_length as usize
        } else {
            32
        };
        let align_bits = 8 * store.alignment.max(1) as usize;
        let stride = row_bits.div_ceil(align_bits) * align_bits;
        let write = |_: &mut crate::state::Context, dst: &mut [u8]| {
            for (j, row) in rows.iter().enumerate() {
                for i in 0..32 {
                    let bit =
                        (store.skip_rows as usize + j) * stride + store.skip_pixels as usize + i;
                    let shift = if store.lsb_first {
                        bit % 8
                    } else {
                        7 - bit % 8
                    };
                    let Some(byte) = dst.get_mut(bit / 8) else {
                        continue;
                    };
                    if row & (1 << (31 - i)) != 0 {
                        *byte |= 1 << shift;
                    } else {
                        *byte &= !(1 << shift);
                    }
                }
            }
            Ok(())
        };
        // SAFETY: the caller's buffer holds the packed bitmap, `size` bytes (or a buffer
        // offset).
        unsafe {
            pack_into(
                c,
                "glGetPolygonStipple",
                mask.cast(),
                size,
                PixelAccess::aligned(1),
                write,
            )
        }
    })
}
