//! glBlitFramebuffer (ARB_framebuffer_object, EXT_framebuffer_blit): a rectangle of the
//! read framebuffer copied, scaled or mirrored, into a rectangle of the draw framebuffer,
//! past every fragment operation but the scissor test, with Mesa 22.3's errors.
//!
//! Sampling is llvmpipe's blitter's: each destination pixel takes the source at the
//! point its centre maps to, `src0 + (d + ½ − dst0)·(src extent / dst extent)`;
//! GL_NEAREST the texel containing it, GL_LINEAR the four around it, weighted in float,
//! clamped to the read buffer's edges. A destination pixel whose point falls outside the
//! read buffer is left as it was (Mesa clips both rectangles). Depth, stencil and
//! colour are copied as they are. The colour mask does not apply (measured).

use super::{bad_enum, invalid_operation, invalid_value, Context, GlResult};
use crate::enums::*;
use crate::framebuffer::{DepthBuffer, Framebuffer};
use crate::memory;
use crate::types::{GLbitfield, GLenum};

/// What glBlitFramebuffer copies out of the read framebuffer before it writes.
struct Source {
    width: usize,
    height: usize,
    color: Option<Vec<[u8; 4]>>,
    depth: Option<DepthBuffer>,
    stencil: Option<Vec<u8>>,
}

/// The source coordinate a destination pixel's centre maps to, along one axis.
#[derive(Clone, Copy)]
struct Axis {
    src0: f64,
    dst0: f64,
    scale: f64,
}

impl Axis {
    fn new(src: (i32, i32), dst: (i32, i32)) -> Axis {
        let (s0, s1) = (f64::from(src.0), f64::from(src.1));
        let (d0, d1) = (f64::from(dst.0), f64::from(dst.1));
        Axis {
            src0: s0,
            dst0: d0,
            scale: (s1 - s0) / (d1 - d0),
        }
    }

    fn at(&self, d: i32) -> f64 {
        self.src0 + (f64::from(d) + 0.5 - self.dst0) * self.scale
    }
}

impl Context {
    /// glBlitFramebuffer.
    pub fn blit_framebuffer(
        &mut self,
        src: [i32; 4],
        dst: [i32; 4],
        mask: GLbitfield,
        filter: GLenum,
    ) -> GlResult {
        self.outside_begin_end()?;
        let known = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT;
        if mask & !known != 0 {
            return Err(invalid_value(format!("mask 0x{mask:X} has unknown bits")));
        }
        if filter != GL_NEAREST && filter != GL_LINEAR {
            return bad_enum("blit filter", filter);
        }
        let depth_stencil = GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT;
        if filter == GL_LINEAR && mask & depth_stencil != 0 {
            return Err(invalid_operation(
                "depth and stencil are blitted with GL_NEAREST only",
            ));
        }
        self.check_draw_framebuffer("glBlitFramebuffer")?;
        let layout = self.renderer.layout();
        let want_color = mask & GL_COLOR_BUFFER_BIT != 0 && self.state.draw_buffer != GL_NONE;
        let source = self.with_read_framebuffer("glBlitFramebuffer", |c| {
            let has_color =
                c.check_read_color("glBlitFramebuffer").is_ok() && c.state.read_buffer != GL_NONE;
            let read = c.read_color_buffer();
            let fb = c.renderer.framebuffer();
            let depth = (mask & GL_DEPTH_BUFFER_BIT != 0 && layout.depth_bits > 0)
                .then_some(fb.depth.as_ref())
                .flatten();
            let stencil = (mask & GL_STENCIL_BUFFER_BIT != 0 && layout.stencil_bits > 0)
                .then_some(fb.stencil.as_ref())
                .flatten();
            // Mesa: depth and stencil formats must match to be blitted.
            if depth.is_some_and(|d| d.bits != layout.depth_bits) {
                return Err(invalid_operation(
                    "the read and draw framebuffers' depth formats differ",
                ));
            }
            Ok(Source {
                width: fb.width,
                height: fb.height,
                color: match want_color && has_color {
                    true => Some(memory::copied(fb.color_buffer(read))?),
                    false => None,
                },
                depth: match depth {
                    Some(d) => Some(DepthBuffer {
                        bits: d.bits,
                        values: memory::copied(&d.values)?,
                    }),
                    None => None,
                },
                stencil: match stencil {
                    Some(s) => Some(memory::copied(s)?),
                    None => None,
                },
            })
        })?;
        let (sx, sy) = (
            Axis::new((src[0], src[2]), (dst[0], dst[2])),
            Axis::new((src[1], src[3]), (dst[1], dst[3])),
        );
        if dst[0] == dst[2] || dst[1] == dst[3] || src[0] == src[2] || src[1] == src[3] {
            return Ok(());
        }
        let clip = self.draw_state().clip_rect;
        let (x0, x1) = (
            dst[0].min(dst[2]).max(clip.x0),
            dst[0].max(dst[2]).min(clip.x1),
        );
        let (y0, y1) = (
            dst[1].min(dst[3]).max(clip.y0),
            dst[1].max(dst[3]).min(clip.y1),
        );
        if x0 >= x1 || y0 >= y1 {
            return Ok(());
        }
        let alpha = self.draw_has_alpha();
        let buffers = self.draw_color_buffers();
        let linear = filter == GL_LINEAR;
        let texel = |s: f64, len: usize| -> Option<usize> {
            let i = s.floor();
            (i >= 0.0 && i < len as f64).then_some(i as usize)
        };
        let (sw, sh) = (source.width, source.height);
        self.renderer
            .framebuffer()
            .draw_into(buffers, |fb: &mut Framebuffer| {
                let width = fb.width;
                for y in y0..y1 {
                    let v = sy.at(y);
                    let Some(ty) = texel(v, sh) else { continue };
                    for x in x0..x1 {
                        let u = sx.at(x);
                        let Some(tx) = texel(u, sw) else { continue };
                        let d = y as usize * width + x as usize;
                        if let Some(color) = source.color.as_ref() {
                            let mut c = if linear {
                                bilinear(color, (sw, sh), u, v)
                            } else {
                                color[ty * sw + tx]
                            };
                            if !alpha {
                                c[3] = 255;
                            }
                            fb.color[d] = c;
                        }
                        if let (Some(s), Some(t)) = (source.depth.as_ref(), fb.depth.as_mut()) {
                            t.values[d] = s.values[ty * sw + tx];
                        }
                        if let (Some(s), Some(t)) = (source.stencil.as_ref(), fb.stencil.as_mut()) {
                            t[d] = s[ty * sw + tx];
                        }
                    }
                }
            })?;
        Ok(())
    }
}

/// The bilinear sample at (u, v) (texel units, centres at +½) of an RGBA8 image,
/// clamped to its edges, rounded back to 8 bits.
fn bilinear(image: &[[u8; 4]], (w, h): (usize, usize), u: f64, v: f64) -> [u8; 4] {
    let (fu, fv) = (u - 0.5, v - 0.5);
    let (i0, j0) = (fu.floor(), fv.floor());
    let (a, b) = ((fu - i0) as f32, (fv - j0) as f32);
    let clamp = |i: f64, len: usize| i.clamp(0.0, len as f64 - 1.0) as usize;
    let (i0u, i1u) = (clamp(i0, w), clamp(i0 + 1.0, w));
    let (j0u, j1u) = (clamp(j0, h), clamp(j0 + 1.0, h));
    let at = |i: usize, j: usize, k: usize| f32::from(image[j * w + i][k]) / 255.0;
    let mut out = [0u8; 4];
    for (k, o) in out.iter_mut().enumerate() {
        let top = at(i0u, j0u, k) + a * (at(i1u, j0u, k) - at(i0u, j0u, k));
        let bottom = at(i0u, j1u, k) + a * (at(i1u, j1u, k) - at(i0u, j1u, k));
        *o = crate::fragment::to_unorm8(top + b * (bottom - top));
    }
    out
}
