//! glReadPixels, glFlush and glFinish: the commands that hand the framebuffer's contents
//! out, to the program's memory or to the window system.

use super::{invalid_enum, invalid_operation, invalid_value, Context, GlError, GlResult};
use crate::enums::{GL_DEPTH_COMPONENT, GL_DEPTH_STENCIL, GL_STENCIL_INDEX};
use crate::framebuffer::{ColorBuffer, Framebuffer};
use crate::pixels::{self, PackError, ReadSource};
use crate::types::GLenum;

/// Framebuffer values after the pixel transfer operations (see `Context::transferred`).
enum Transferred {
    Color(Vec<[f32; 4]>),
    /// Depth values with their bits, stencil indices: each None when read unchanged.
    DepthStencil(Option<(Vec<u32>, u32)>, Option<Vec<u8>>),
}

pub(crate) fn pack_error(e: PackError) -> GlError {
    match e {
        PackError::InvalidEnum(why) => invalid_enum(why),
        PackError::InvalidValue(why) => invalid_value(why),
        PackError::InvalidOperation(why) => invalid_operation(why),
    }
}

/// What glReadPixels reads: `fb` with its colour buffer `read`.
fn read_source(fb: &Framebuffer, read: ColorBuffer) -> ReadSource<'_> {
    ReadSource {
        width: fb.width,
        height: fb.height,
        color: fb.color_buffer(read),
        depth: fb.depth.as_ref().map(|d| (&d.values[..], d.bits)),
        stencil: fb.stencil.as_deref(),
        texture_depth: false,
    }
}

impl Context {
    /// The bytes glReadPixels will write for these arguments (validating them).
    pub fn read_pixels_size(
        &mut self,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
    ) -> GlResult<usize> {
        self.outside_begin_end()?;
        self.with_pixel_read_framebuffer("glReadPixels", |c| {
            if crate::pixels::transfer::is_color_format(format) {
                c.check_read_color("glReadPixels")?;
            }
            let read = c.read_color_buffer();
            let src = read_source(c.renderer.framebuffer(), read);
            pixels::packed_size(width, height, format, ty, &c.state.pack, &src).map_err(pack_error)
        })
    }

    /// The width and height of glReadPixels' `region` (x, y, width, height) inside the
    /// read framebuffer (Mesa's `_mesa_clip_readpixels`); 0 when none of it is.
    pub fn read_pixels_clipped(&mut self, region: [i32; 4]) -> GlResult<[i32; 2]> {
        self.with_pixel_read_framebuffer("glReadPixels", |c| {
            let fb = c.renderer.framebuffer();
            let side = |start: i32, len: i32, limit: usize| {
                let end = (i64::from(start) + i64::from(len)).min(limit as i64);
                (end - i64::from(start.max(0))).max(0) as i32
            };
            Ok([
                side(region[0], region[2], fb.width),
                side(region[1], region[3], fb.height),
            ])
        })
    }

    /// glReadPixels of `region` (x, y, width, height) in `format` and `ty` into `dst`.
    pub fn read_pixels(
        &mut self,
        region: [i32; 4],
        format: GLenum,
        ty: GLenum,
        dst: &mut [u8],
    ) -> GlResult {
        self.outside_begin_end()?;
        self.with_pixel_read_framebuffer("glReadPixels", |c| {
            c.read_bound_pixels(region, (format, ty), dst)
        })
    }

    /// [`Context::read_pixels`] from the renderer's framebuffer.
    fn read_bound_pixels(
        &mut self,
        region: [i32; 4],
        (format, ty): (GLenum, GLenum),
        dst: &mut [u8],
    ) -> GlResult {
        let rebased = self.rebased_read_color()?;
        let transferred = self.transferred(format, rebased.as_deref())?;
        let read = self.read_color_buffer();
        let mut src = read_source(self.renderer.framebuffer(), read);
        if let Some(color) = rebased.as_deref() {
            src.color = color;
        }
        let store = &self.state.pack;
        match &transferred {
            Some(Transferred::Color(c)) => {
                return pixels::pack::pack_float_color(region, (format, ty), store, &src, c, dst)
                    .map_err(pack_error)
            }
            Some(Transferred::DepthStencil(depth, stencil)) => {
                if let Some((d, bits)) = depth {
                    src.depth = Some((&d[..], *bits));
                }
                if let Some(s) = stencil {
                    src.stencil = Some(s);
                }
            }
            None => {}
        }
        pixels::pack(region, (format, ty), store, &src, dst).map_err(pack_error)
    }

    /// The framebuffer values glReadPixels of `format` reads after the pixel transfer
    /// operations, or None when they change nothing. Mesa's CPU path
    /// (`_mesa_readpixels`): colour bytes to floats (`unorm8_texel`), transfer, then
    /// packed from the floats (`pack_float_color`), as a colour buffer of another
    /// precision than 8 bits always is (`Framebuffer::wide`); depth `z / (2^bits − 1)` scaled, biased and clamped (then
    /// read as 32-bit depth);
    /// stencil shifted, offset and mapped in 8 bits.
    fn transferred(
        &mut self,
        format: GLenum,
        rebased: Option<&[[u8; 4]]>,
    ) -> Result<Option<Transferred>, crate::memory::OutOfMemory> {
        use crate::pixels::transfer::{is_color_format, unorm8_texel};
        let read = self.read_color_buffer();
        let t = &self.state.pixel_transfer;
        let fb = self.renderer.framebuffer();
        if matches!(
            format,
            GL_DEPTH_COMPONENT | GL_STENCIL_INDEX | GL_DEPTH_STENCIL
        ) {
            let wants_depth = format != GL_STENCIL_INDEX;
            let wants_stencil = format != GL_DEPTH_COMPONENT;
            let depth_changes = wants_depth && !t.depth_is_identity();
            let stencil_changes = wants_stencil && !t.index_is_identity(true);
            // GL_DEPTH_STENCIL leaves Mesa's row copy for its float path when anything
            // changes (`_mesa_pack_depth_stencil_span`): depth truncated to 24 bits.
            let packed = format == GL_DEPTH_STENCIL && (depth_changes || stencil_changes);
            let depth = match fb.depth.as_ref() {
                Some(depth) if depth_changes || packed => {
                    use crate::framebuffer::{depth_value, float_depth_key, FLOAT_DEPTH};
                    let mut values: Vec<f32> = depth
                        .values
                        .iter()
                        .map(|&z| depth_value(z, depth.bits) as f32)
                        .collect();
                    if depth_changes {
                        t.depth(&mut values);
                    }
                    Some(if depth.bits == FLOAT_DEPTH {
                        // A float buffer's values stay floats for every type.
                        (
                            values.iter().map(|&d| float_depth_key(d)).collect(),
                            FLOAT_DEPTH,
                        )
                    } else if packed {
                        let z24 = values.iter().map(|&d| (d * 16777215.0) as u32).collect();
                        (z24, 24)
                    } else {
                        // Handed on as 32-bit depth, truncated like Mesa's
                        // `FLOAT_TO_UINT`: exact for GL_UNSIGNED_INT, and every other
                        // type converts from the float again.
                        let z32 = values
                            .iter()
                            .map(|&d| (f64::from(d) * 4294967295.0) as u32)
                            .collect();
                        (z32, 32)
                    })
                }
                _ => None,
            };
            let stencil = match fb.stencil.as_ref() {
                Some(stencil) if stencil_changes => {
                    let mut values = stencil.clone();
                    t.stencil(&mut values);
                    Some(values)
                }
                _ => None,
            };
            if depth.is_none() && stencil.is_none() {
                return Ok(None);
            }
            return Ok(Some(Transferred::DepthStencil(depth, stencil)));
        }
        // A colour buffer of another precision than 8 bits reads its own values.
        let wide = fb.precision.is_wide() && rebased.is_none() && !fb.double_buffered();
        if !is_color_format(format) || (t.color_is_identity() && !wide) {
            return Ok(None);
        }
        let color = rebased.unwrap_or(fb.color_buffer(read));
        let mut rows = crate::memory::with_capacity(color.len())?;
        match wide {
            true => rows.extend(fb.wide.iter().map(|v| fb.precision.to_float(v))),
            false => rows.extend(color.iter().map(|c| c.map(unorm8_texel))),
        }
        if !t.color_is_identity() {
            t.rgba(&mut rows);
        }
        Ok(Some(Transferred::Color(rows)))
    }

    /// glFlush: deliver the frame to the window system.
    pub fn flush(&mut self) -> GlResult {
        self.outside_begin_end()?;
        self.present();
        Ok(())
    }

    /// glFinish: as glFlush, and for a single-buffered drawable (OSMesa's) the frame
    /// counts as presented for SOFTGL_DUMP; double-buffered ones present at swaps.
    pub fn finish(&mut self) -> GlResult {
        self.flush()?;
        let window = self.window_framebuffer();
        if !window.double_buffered() {
            crate::framebuffer::dump::dump_frame(window);
        }
        Ok(())
    }

    /// glXSwapBuffers: draws what is deferred, then the back buffer becomes the front's.
    pub fn swap_buffers(&mut self) {
        self.window_framebuffer().swap_buffers();
    }

    /// Hands the framebuffer to the presenter, if the window system installed one.
    pub fn present(&mut self) {
        let Some(mut presenter) = self.presenter.take() else {
            return;
        };
        presenter.present(self.window_framebuffer());
        self.presenter = Some(presenter);
    }
}
