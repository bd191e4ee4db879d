//! Pixel rectangles: the fragments of glBitmap and glDrawPixels (GL 1.5 §3.6.5, §3.7),
//! placed at the current raster position and sent through the per-fragment operations
//! (scissor, alpha, stencil, depth, blending, masks) like any primitive's. The viewport
//! does not clip them; nothing is drawn while the raster position is invalid.
//!
//! Placement is Mesa 22.3's (`_mesa_Bitmap`, `_mesa_DrawPixels`, `st_cb_drawpixels.c`):
//!
//! - glBitmap draws bit (i, j) at (⌊x_r + 10⁻⁴ − x_orig⌋ + i, ⌊y_r + 10⁻⁴ − y_orig⌋ + j)
//!   with the raster colour and z, then moves the raster position by (x_move, y_move),
//!   also for an empty or NULL bitmap;
//! - glDrawPixels starts at the raster position rounded half away from zero (`lroundf`);
//!   with glPixelZoom, image pixel (i, j) covers the window pixels whose centres lie in
//!   the rectangle from (x + i·zx, y + j·zy) to (x + (i+1)·zx, y + (j+1)·zy), its left and
//!   bottom edges included (negative factors mirror the image) — for factors ±1 exactly
//!   so; for others, centres on a boundary go where llvmpipe's arithmetic sends them,
//!   which the `quad` submodule reproduces;
//! - colour images carry the raster z, depth images the raster colour; stencil images
//!   bypass the fragment tests (Mesa draws them with stencil test ALWAYS / REPLACE under
//!   the stencil write mask, scissored, no colour or depth);
//! - the z of a bitmap or colour image went through Mesa's quad, `(2z − 1)·½ + ½` in f32.
//!
//! Not reproduced, both Mesa caches with visible side effects:
//!
//! - the bitmap cache (`st_cb_bitmap.c`): Mesa gathers consecutive glBitmap calls of one
//!   raster colour and z inside a 512x32 area and draws their union later (at the next
//!   glBitmap that does not fit, or a draw, clear, read or flush) with the state of that
//!   moment: overlapping bits of one batch count once (visible under blending or
//!   stencil counting), and a state change between a glBitmap and that moment changes
//!   how the bitmap is drawn. softgl draws each bitmap at once, with its call's state;
//! - the glDrawPixels cache: Mesa reuses its texture of an earlier call with the same
//!   pointer, size, format and type whose first `w·h·bpp` bytes still match, whatever
//!   the unpack alignment meanwhile. softgl unpacks every call.
//!
//! Texturing applies (Mesa draws these fragments with the current fragment program):
//! the raster position's texture coordinates give one texel for the whole rectangle,
//! combined by the texture environment with each fragment's colour. Fog does not apply
//! (yet).

mod quad;

use crate::fragment::to_unorm8;
use crate::framebuffer::Framebuffer;
use crate::pixels::unpack::{self, Image, Kind};
use crate::pixels::{PackError, PixelStore};
use crate::raster::ClipRect;
use crate::state::{invalid_enum, invalid_operation, invalid_value, Context, GlError, GlResult};
use crate::types::GLenum;

fn pack_error(e: PackError) -> GlError {
    match e {
        PackError::InvalidEnum(why) => invalid_enum(why),
        PackError::InvalidValue(why) => invalid_value(why),
        PackError::InvalidOperation(why) => invalid_operation(why),
    }
}

/// The raster z after Mesa's round trip through clip space and its quad's viewport.
fn quad_depth(z: f32) -> f32 {
    (z * 2.0 - 1.0) * 0.5 + 0.5
}

/// The window pixels along one axis that an image of `count` pixels at integer `origin`
/// covers at a factor of +1 or −1 (`mirror`), clipped to `lo..hi`: pixel p shows image
/// index `p − origin`, or `origin − 1 − p` mirrored.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Run {
    first: i64,
    end: i64,
    origin: i64,
    mirror: bool,
}

impl Run {
    fn new(origin: i64, mirror: bool, count: usize, lo: i32, hi: i32) -> Run {
        let count = i64::try_from(count).unwrap_or(i64::MAX);
        let (a, b) = if mirror {
            (origin.saturating_sub(count), origin)
        } else {
            (origin, origin.saturating_add(count))
        };
        Run {
            first: a.max(lo.into()),
            end: b.min(hi.into()),
            origin,
            mirror,
        }
    }

    #[inline]
    fn index(&self, p: i64) -> usize {
        (if self.mirror {
            self.origin - 1 - p
        } else {
            p - self.origin
        }) as usize
    }

    fn pixels(&self) -> impl Iterator<Item = (i32, usize)> + '_ {
        (self.first..self.end).map(|p| (p as i32, self.index(p)))
    }
}

/// Where an image's pixels land in the window.
enum Coverage {
    /// Factors ±1: one run per axis.
    Grid { columns: Run, rows: Run },
    /// Other factors: llvmpipe's triangles.
    Quad(Vec<quad::Triangle>),
}

impl Coverage {
    fn new(
        fb: &Framebuffer,
        origin: [i32; 2],
        zoom: [f32; 2],
        size: [usize; 2],
        z: f32,
        clip: &ClipRect,
    ) -> Self {
        if zoom[0].abs() == 1.0 && zoom[1].abs() == 1.0 {
            Coverage::Grid {
                columns: Run::new(origin[0].into(), zoom[0] < 0.0, size[0], clip.x0, clip.x1),
                rows: Run::new(origin[1].into(), zoom[1] < 0.0, size[1], clip.y0, clip.y1),
            }
        } else {
            let triangles = quad::triangles(
                (fb.width, fb.height),
                (origin[0], origin[1]),
                zoom,
                (size[0], size[1]),
                z,
            );
            Coverage::Quad(triangles)
        }
    }

    /// Hands `emit(x, y, value)` each covered window pixel with the value of the image
    /// pixel it shows, `fill(j, row)` unpacking image rows on demand.
    fn draw<T: Clone + Default>(
        &self,
        clip: &ClipRect,
        height: usize,
        size: [usize; 2],
        mut fill: impl FnMut(usize, &mut [T]),
        mut emit: impl FnMut(i32, i32, &T),
    ) {
        match self {
            Coverage::Grid { columns, rows } => {
                let mut row = vec![T::default(); size[0]];
                for (y, j) in rows.pixels() {
                    fill(j, &mut row);
                    for (x, i) in columns.pixels() {
                        emit(x, y, &row[i]);
                    }
                }
            }
            Coverage::Quad(triangles) => {
                let mut cache = RowCache::new(size[0]);
                let dims = (size[0], size[1]);
                for t in triangles {
                    t.for_each_span(clip, height, dims, |span| {
                        if let (Some(columns), Some(j)) = (span.columns, span.row) {
                            let row = cache.get(j, &mut fill);
                            for (x, &i) in (span.x0..=span.x1).zip(columns) {
                                emit(x, span.y, &row[i]);
                            }
                        } else {
                            for x in span.x0..=span.x1 {
                                let (i, j) = span.texel(x, dims);
                                emit(x, span.y, &cache.get(j, &mut fill)[i]);
                            }
                        }
                    });
                }
            }
        }
    }
}

/// The last two image rows unpacked: zoomed images visit rows in runs, and a window row
/// may alternate between two image rows where llvmpipe's triangles meet.
struct RowCache<T> {
    rows: [(Option<usize>, Vec<T>); 2],
    next: usize,
}

impl<T: Clone + Default> RowCache<T> {
    fn new(width: usize) -> Self {
        RowCache {
            rows: std::array::from_fn(|_| (None, vec![T::default(); width])),
            next: 0,
        }
    }

    fn get(&mut self, j: usize, fill: &mut impl FnMut(usize, &mut [T])) -> &[T] {
        let slot = match self.rows.iter().position(|(row, _)| *row == Some(j)) {
            Some(slot) => slot,
            None => {
                let slot = self.next;
                self.next ^= 1;
                fill(j, &mut self.rows[slot].1);
                self.rows[slot].0 = Some(j);
                slot
            }
        };
        &self.rows[slot].1
    }
}

impl Context {
    /// The texturing of a pixel rectangle: the environment applied to a fragment colour
    /// with the texel at the raster texture coordinates (None when not texturing).
    fn raster_texturing(&self) -> Option<impl Fn([f32; 4]) -> [f32; 4]> {
        let texturing = self.texturing()?;
        let tc = self.state.raster.tex_coord;
        let rq = 1.0 / tc[3];
        let st = [tc[0] * rq, tc[1] * rq];
        let texel = texturing.sample(st, Some(&[st; 3]));
        Some(move |c: [f32; 4]| texturing.apply_env(c, texel))
    }

    /// The pixel-store state and byte count glDrawPixels reads for these arguments
    /// (0 when they are invalid: the error is raised when the command executes).
    pub fn draw_pixels_source(
        &self,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
    ) -> (PixelStore, usize) {
        let store = self.state.unpack;
        let size = match (usize::try_from(width), usize::try_from(height)) {
            (Ok(w), Ok(h)) => unpack::image_size(w, h, format, ty, &store).unwrap_or(0),
            _ => 0,
        };
        (store, size)
    }

    /// [`Context::draw_pixels_source`] for glBitmap.
    pub fn bitmap_source(&self, width: i32, height: i32) -> (PixelStore, usize) {
        let store = self.state.unpack;
        let size = match (usize::try_from(width), usize::try_from(height)) {
            (Ok(w), Ok(h)) => unpack::bitmap_size(w, h, &store).unwrap_or(0),
            _ => 0,
        };
        (store, size)
    }

    /// glBitmap with the image `data` (None: a NULL pointer) laid out by `store`.
    pub fn bitmap(
        &mut self,
        width: i32,
        height: i32,
        origin: [f32; 2],
        step: [f32; 2],
        data: Option<&[u8]>,
        store: &PixelStore,
    ) -> GlResult {
        self.outside_begin_end()?;
        if width < 0 || height < 0 {
            return Err(invalid_value(format!("negative size {width}x{height}")));
        }
        if !self.state.raster.valid {
            return Ok(());
        }
        if let (Some(data), true) = (data, width > 0 && height > 0) {
            let image =
                Image::bitmap(width as usize, height as usize, store, data).map_err(pack_error)?;
            let r = &self.state.raster;
            // Mesa's epsilon, "to satisfy conformance tests (matches SGI's OpenGL)".
            let corner = |axis: usize| (r.position[axis] + 1.0e-4 - origin[axis]).floor() as i64;
            let z = quad_depth(r.position[2]);
            let mut color = r.fragment_color();
            if let Some(texture) = self.raster_texturing() {
                color = texture(color);
            }
            let draw = self.draw_state();
            let clip = draw.clip_rect;
            let columns = Run::new(corner(0), false, image.width, clip.x0, clip.x1);
            let rows = Run::new(corner(1), false, image.height, clip.y0, clip.y1);
            let ops = draw.ops;
            let mut target = self.framebuffer.target();
            if ops.alpha_passes(&color) {
                for (y, j) in rows.pixels() {
                    for (x, i) in columns.pixels() {
                        if image.bit(i, j) {
                            let index = target.index(x as usize, y as usize);
                            if ops.depth_stencil(&mut target, index, z) {
                                ops.write_color(&mut target, index, &color);
                            }
                        }
                    }
                }
            }
        }
        self.advance_raster(step[0], step[1]);
        Ok(())
    }

    /// glDrawPixels with the image `data` (None: a NULL pointer) laid out by `store`.
    pub fn draw_pixels(
        &mut self,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
        store: &PixelStore,
        data: Option<&[u8]>,
    ) -> GlResult {
        self.outside_begin_end()?;
        if width < 0 || height < 0 {
            return Err(invalid_value(format!("negative size {width}x{height}")));
        }
        let (kind, _) = unpack::parse(format, ty).map_err(pack_error)?;
        match kind {
            Kind::Depth if self.framebuffer.depth.is_none() => {
                return Err(invalid_operation("there is no depth buffer to draw into"))
            }
            Kind::Stencil if self.framebuffer.stencil.is_none() => {
                return Err(invalid_operation("there is no stencil buffer to draw into"))
            }
            _ => {}
        }
        // Mesa records GL_OUT_OF_MEMORY for a NULL image; softgl draws nothing.
        let Some(data) = data else {
            return Ok(());
        };
        if !self.state.raster.valid || width == 0 || height == 0 {
            return Ok(());
        }
        let (w, h) = (width as usize, height as usize);
        let image = Image::new(w, h, format, ty, store, data).map_err(pack_error)?;
        let texture = self.raster_texturing();
        let r = &self.state.raster;
        // lroundf into a GLint.
        let origin = [r.position[0].round() as i32, r.position[1].round() as i32];
        let draw = self.draw_state();
        let ops = draw.ops;
        let clip = draw.clip_rect;
        let height = self.framebuffer.height;
        let size = [w, h];
        let coverage = Coverage::new(
            &self.framebuffer,
            origin,
            r.zoom,
            size,
            r.position[2],
            &clip,
        );
        let mut target = self.framebuffer.target();
        match kind {
            Kind::Color(_) | Kind::ColorIndex if ops.plain_color() && texture.is_none() => {
                // No alpha test, blending or logic op: the colour lands as the fragment
                // rounding gives it, so rows are converted to bytes once.
                let z = quad_depth(r.position[2]);
                let masked = ops.color_mask != [true; 4];
                let mut floats = vec![[0.0f32; 4]; w];
                let fill = |j, out: &mut [[u8; 4]]| {
                    if !image.color_row_unorm8(j, out) {
                        image.color_row(j, &mut floats);
                        for (o, c) in out.iter_mut().zip(&floats) {
                            *o = c.map(to_unorm8);
                        }
                    }
                };
                coverage.draw(&clip, height, size, fill, |x, y, c| {
                    let index = target.index(x as usize, y as usize);
                    if ops.depth_test_fast(&mut target, index, z) {
                        if masked {
                            let pixel = &mut target.color[index];
                            for k in 0..4 {
                                if ops.color_mask[k] {
                                    pixel[k] = c[k];
                                }
                            }
                        } else {
                            target.color[index] = *c;
                        }
                    }
                });
            }
            Kind::Color(_) | Kind::ColorIndex => {
                let z = quad_depth(r.position[2]);
                let fill = |j, out: &mut [[f32; 4]]| image.color_row(j, out);
                coverage.draw(&clip, height, size, fill, |x, y, c| {
                    let c = texture.as_ref().map_or(*c, |t| t(*c));
                    let index = target.index(x as usize, y as usize);
                    if ops.alpha_passes(&c) && ops.depth_stencil(&mut target, index, z) {
                        ops.write_color(&mut target, index, &c);
                    }
                });
            }
            Kind::Depth => {
                let color = r.fragment_color();
                let color = texture.as_ref().map_or(color, |t| t(color));
                let fill = |j, out: &mut [f32]| image.depth_row(j, out);
                coverage.draw(&clip, height, size, fill, |x, y, &z| {
                    let index = target.index(x as usize, y as usize);
                    if ops.alpha_passes(&color) && ops.depth_stencil(&mut target, index, z) {
                        ops.write_color(&mut target, index, &color);
                    }
                });
            }
            Kind::Stencil => {
                let mask = self.state.stencil.write_mask;
                let width = target.width;
                if let Some(stencil) = target.stencil.as_deref_mut() {
                    let fill = |j, out: &mut [u8]| image.index_row(j, out);
                    coverage.draw(&clip, height, size, fill, |x, y, &s| {
                        let stored = &mut stencil[y as usize * width + x as usize];
                        *stored = (*stored & !mask) | (s & mask);
                    });
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(origin: i64, mirror: bool, count: usize, lo: i32, hi: i32) -> Vec<(i32, usize)> {
        Run::new(origin, mirror, count, lo, hi).pixels().collect()
    }

    #[test]
    fn runs_clip_and_mirror() {
        assert_eq!(run(3, false, 3, 0, 100), [(3, 0), (4, 1), (5, 2)]);
        assert_eq!(run(-1, false, 3, 0, 100), [(0, 1), (1, 2)]);
        assert!(run(5, false, 3, 0, 5).is_empty());
        assert_eq!(run(10, true, 2, 0, 100), [(8, 1), (9, 0)]);
        assert_eq!(run(1, true, 3, 0, 100), [(0, 0)]);
        assert!(run(i64::MAX, false, usize::MAX, 0, 10).is_empty());
    }

    #[test]
    fn raster_depth_round_trip() {
        assert_eq!(quad_depth(0.5), 0.5);
        assert_eq!(quad_depth(1.0), 1.0);
        assert_eq!(quad_depth(0.0), 0.0);
    }
}
