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
use crate::framebuffer::{DepthBuffer, Framebuffer, SamplePlane};
use crate::memory;
use crate::types::{GLbitfield, GLenum};

/// What glBlitFramebuffer copies out of the read framebuffer before it writes.
struct Source {
    width: usize,
    height: usize,
    /// The colour (a multisample buffer's resolved: its samples' mean).
    color: Option<Vec<[u8; 4]>>,
    /// Depth and stencil (a multisample buffer's first sample's).
    depth: Option<DepthBuffer>,
    stencil: Option<Vec<u8>>,
    /// A multisample source blitted into a multisample draw framebuffer: every
    /// sample's colour, depth and stencil, copied sample to sample.
    planes: Vec<SamplePlane>,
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
        let same_size = (src[2] - src[0]).abs() == (dst[2] - dst[0]).abs()
            && (src[3] - src[1]).abs() == (dst[3] - dst[1]).abs();
        let want_color = mask & GL_COLOR_BUFFER_BIT != 0 && !self.state.draw_buffers.none();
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
            // GL 3.0 §4.3.3: a multisample source is resolved or copied sample to
            // sample, never scaled, and only into as many samples.
            let samples = fb.sample_count();
            if samples > 0 && !same_size {
                return Err(invalid_operation(
                    "a multisample framebuffer is blitted without scaling",
                ));
            }
            if samples > 0 && layout.samples > 0 && samples != layout.samples {
                return Err(invalid_operation(
                    "the read and draw framebuffers' sample counts differ",
                ));
            }
            let planes = match layout.samples > 0 && samples > 0 {
                true => fb.more_samples.clone(),
                false => Vec::new(),
            };
            Ok(Source {
                width: fb.width,
                height: fb.height,
                color: match want_color && has_color {
                    true if samples > 0 && layout.samples == 0 => {
                        Some(fb.resolved(read)?.into_owned())
                    }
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
                planes,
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
        let buffers = self.draw_color_buffers();
        let copy = Copy {
            rect: (x0, x1, y0, y1),
            axes: (sx, sy),
            linear: filter == GL_LINEAR,
            alpha: self.draw_has_alpha(),
        };
        let size = (source.width, source.height);
        let fb = self.renderer.framebuffer();
        // A multisample source into a multisample draw framebuffer: sample k to sample k
        // (the first through `draw_into` below, which then draws only it).
        let to_samples = !source.planes.is_empty();
        for (from, to) in source.planes.iter().zip(fb.more_samples.iter_mut()) {
            let from = (
                from.color.as_slice(),
                from.depth.as_ref(),
                from.stencil.as_deref(),
            );
            let to = (
                &mut to.color[..],
                to.depth.as_mut(),
                to.stencil.as_deref_mut(),
            );
            copy.write(from, size, to, fb.width);
        }
        let from = (
            source.color.as_deref().unwrap_or_default(),
            source.depth.as_ref(),
            source.stencil.as_deref(),
        );
        let from_color = source.color.is_some();
        let mut copy = copy;
        let alpha = copy.alpha;
        fb.draw_into(buffers, |fb: &mut Framebuffer| {
            if to_samples && fb.sample.is_some_and(|k| k != 0) {
                return;
            }
            copy.alpha = alpha && !fb.keeps_alpha();
            let color: &mut [[u8; 4]] = if from_color { &mut fb.color } else { &mut [] };
            let to = (color, fb.depth.as_mut(), fb.stencil.as_deref_mut());
            copy.write(from, size, to, fb.width);
            // Into a wide window buffer at 8 bits (its precision is not kept here yet).
            if from_color {
                fb.widen_rect((x0 as usize, x1 as usize, y0 as usize, y1 as usize));
            }
        })?;
        Ok(())
    }
}

/// One glBlitFramebuffer's mapping: the destination rectangle (x0, x1, y0, y1, clipped),
/// where each destination pixel's centre lands in the source, the filter, and whether
/// the destination keeps alpha.
struct Copy {
    rect: (i32, i32, i32, i32),
    axes: (Axis, Axis),
    linear: bool,
    alpha: bool,
}

/// A source's or destination's colour (empty: none), depth and stencil.
type Buffers<'a> = (&'a [[u8; 4]], Option<&'a DepthBuffer>, Option<&'a [u8]>);
type BuffersMut<'a> = (
    &'a mut [[u8; 4]],
    Option<&'a mut DepthBuffer>,
    Option<&'a mut [u8]>,
);

impl Copy {
    /// Writes the destination rectangle of `to` (a buffer `width` wide) from `from` (of
    /// `size`): each buffer both have; pixels whose point falls outside the source stay.
    fn write(&self, from: Buffers, (sw, sh): (usize, usize), to: BuffersMut, width: usize) {
        let (x0, x1, y0, y1) = self.rect;
        let (sx, sy) = self.axes;
        let texel = |s: f64, len: usize| -> Option<usize> {
            let i = s.floor();
            (i >= 0.0 && i < len as f64).then_some(i as usize)
        };
        let (color, mut depth, mut stencil) = to;
        let (src_color, src_depth, src_stencil) = from;
        let with_color = !color.is_empty() && !src_color.is_empty();
        for y in y0..y1 {
            let v = sy.at(y);
            let Some(ty) = texel(v, sh) else { continue };
            for x in x0..x1 {
                let u = sx.at(x);
                let Some(tx) = texel(u, sw) else { continue };
                let d = y as usize * width + x as usize;
                let s = ty * sw + tx;
                if with_color {
                    let mut c = if self.linear {
                        bilinear(src_color, (sw, sh), u, v)
                    } else {
                        src_color[s]
                    };
                    if !self.alpha {
                        c[3] = 255;
                    }
                    color[d] = c;
                }
                if let (Some(f), Some(t)) = (src_depth, depth.as_mut()) {
                    t.values[d] = f.values[s];
                }
                if let (Some(f), Some(t)) = (src_stencil, stencil.as_mut()) {
                    t[d] = f[s];
                }
            }
        }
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
