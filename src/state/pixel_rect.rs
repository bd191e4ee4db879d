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
//!   moment: overlapping bits of one batch count once (visible under blending,
//!   stencil counting or an occlusion query: two 8x8 bitmaps at one place count 64),
//!   and a state change between a glBitmap and that moment changes how the bitmap is
//!   drawn. softgl draws each bitmap at once, with its call's state;
//! - the glDrawPixels cache: Mesa reuses its texture of an earlier call with the same
//!   pointer, size, format and type whose first `w·h·bpp` bytes still match, whatever
//!   the unpack alignment meanwhile. softgl unpacks every call.
//!
//! Texturing applies (Mesa draws these fragments with the current fragment program):
//! the raster position's texture coordinates give one texel for the whole rectangle,
//! combined by the texture environment with each fragment's colour. Fog does not apply
//! (yet).

use super::readback::pack_error;
use super::{invalid_enum, invalid_operation, invalid_value, Context, GlResult};
use crate::enums::{
    GL_ALPHA_TEST, GL_BLEND, GL_COLOR, GL_COLOR_LOGIC_OP, GL_COLOR_SUM, GL_COPY, GL_DEPTH,
    GL_DEPTH_COMPONENT, GL_DEPTH_STENCIL_EXT, GL_DEPTH_TEST, GL_FLOAT, GL_FOG, GL_LIGHTING,
    GL_RENDER, GL_RGBA, GL_STENCIL, GL_STENCIL_INDEX, GL_STENCIL_TEST, GL_UNSIGNED_BYTE,
};
use crate::fragment::{to_unorm8, Fragments};
use crate::framebuffer::quantize_fragment_depth;
use crate::memory::{self, OutOfMemory};
use crate::pixels::format::{Basic, Format, Packed, Type};
use crate::pixels::transfer::unorm8_texel;
use crate::pixels::unpack::{self, Image, Kind};
use crate::pixels::PixelStore;
use crate::raster::pixel_rect::{
    clip_rect, depth_texel, overlap, quad_depth, shift, Coverage, Run,
};
use crate::raster::ClipRect;
use crate::types::GLenum;

impl Context {
    /// The texturing of a pixel rectangle: the environments applied to a fragment colour
    /// with each unit's texel (None when not texturing). A bitmap's units (`every_unit`)
    /// sample at their raster texture coordinates; glDrawPixels' and glCopyPixels' unit
    /// 0 at its own and the units past it at (0, 0, 0), whatever theirs: Mesa's image
    /// quads carry unit 0's coordinates only (measured, Mesa 22.3: a glDrawPixels
    /// textured by unit 1 alone takes texel (0, 0) of a NEAREST texture and the four
    /// corner texels of a LINEAR one, for any raster coordinates; a glBitmap the texel
    /// at unit 1's).
    fn raster_texturing(&self, every_unit: bool) -> Option<impl Fn([f32; 4]) -> [f32; 4]> {
        let texturing = self.texturing()?;
        let texels: Vec<[f32; 4]> = texturing
            .iter()
            .map(|stage| {
                let st = match stage.unit() {
                    unit if unit == 0 || every_unit => {
                        let tc = self.state.raster.tex_coords[unit];
                        let rq = 1.0 / tc[3];
                        [tc[0] * rq, tc[1] * rq, tc[2] * rq]
                    }
                    _ => [0.0; 3],
                };
                stage.sample(st, Some(&[st; 3]))
            })
            .collect();
        Some(move |c: [f32; 4]| texturing.apply_envs(c, &texels))
    }

    /// The pixel-store state and byte count glDrawPixels reads for these arguments; None
    /// when it reads no image: invalid arguments (the error is raised when the command
    /// executes), an empty one, or, outside list compilation, an invalid raster position
    /// or feedback/selection mode (as Mesa, which checks a pixel buffer only then).
    pub fn draw_pixels_source(
        &self,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
    ) -> (PixelStore, Option<usize>) {
        let store = self.state.unpack;
        let size = self
            .image_read(width, height)
            .and_then(|(w, h)| unpack::image_size(w, h, format, ty, &store).ok());
        (store, size)
    }

    /// [`Context::draw_pixels_source`] for glBitmap.
    pub fn bitmap_source(&self, width: i32, height: i32) -> (PixelStore, Option<usize>) {
        let store = self.state.unpack;
        let size = (self.image_read(width, height))
            .and_then(|(w, h)| unpack::bitmap_size(w, h, &store).ok());
        (store, size)
    }

    /// The sides of the image glDrawPixels or glBitmap reads, if it reads one.
    fn image_read(&self, width: i32, height: i32) -> Option<(usize, usize)> {
        let draws = self.state.raster.valid && self.render.mode == GL_RENDER;
        let w = usize::try_from(width).ok().filter(|&w| w > 0)?;
        let h = usize::try_from(height).ok().filter(|&h| h > 0)?;
        (draws || self.lists.is_compiling()).then_some((w, h))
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
        self.check_pixel_framebuffer("glBitmap")?;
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
            if let Some(texture) = self.raster_texturing(true) {
                color = texture(color);
            }
            let draw = self.draw_state();
            // Unlit under GL_COLOR_SUM, Mesa's bitmaps add the *current* secondary colour
            // (clamped) after texturing, not the raster one; lit, nothing (measured;
            // glDrawPixels' fragments add none).
            let s = &self.state;
            if s.caps.on(GL_COLOR_SUM) && !s.caps.on(GL_LIGHTING) {
                let secondary = s.current.secondary_color.map(|c| c.clamp(0.0, 1.0));
                for (c, s) in color.iter_mut().zip(secondary).take(3) {
                    *c = (*c + s).min(1.0);
                }
            }
            let clip = draw.clip_rect;
            let columns = Run::new(corner(0), false, image.width, clip.x0, clip.x1);
            let rows = Run::new(corner(1), false, image.height, clip.y0, clip.y1);
            let ops = draw.ops;
            let buffers = self.draw_color_buffers();
            self.renderer.framebuffer().draw_into(buffers, |fb| {
                let mut target = fb.target();
                let mut fragments = Fragments::new(&ops, &mut target);
                for (y, j) in rows.pixels() {
                    for (x, i) in columns.pixels() {
                        if image.bit(i, j) {
                            fragments.write(x, y, z, &color);
                        }
                    }
                }
            })?;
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
        self.check_pixel_framebuffer("glDrawPixels")?;
        match kind {
            Kind::Depth if self.renderer.layout().depth_bits == 0 => {
                return Err(invalid_operation("there is no depth buffer to draw into"))
            }
            Kind::Stencil if self.renderer.layout().stencil_bits == 0 => {
                return Err(invalid_operation("there is no stencil buffer to draw into"))
            }
            Kind::DepthStencil
                if self.renderer.layout().depth_bits == 0
                    || self.renderer.layout().stencil_bits == 0 =>
            {
                return Err(invalid_operation(
                    "GL_DEPTH_STENCIL draws into a depth and a stencil buffer",
                ))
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
        // A depth-stencil image draws as depth with its stencil beside it, as
        // glCopyPixels(GL_DEPTH_STENCIL) does (Mesa's `draw_textured_quad` for both).
        let stencil = match kind {
            Kind::DepthStencil => {
                let mut s = memory::filled(w * h, 0u8)?;
                for (j, row) in s.chunks_exact_mut(w).enumerate() {
                    image.index_row(j, row);
                }
                Some(s)
            }
            _ => None,
        };
        let options = DrawOptions {
            transfer: stencil.is_none(),
            depth_color: self.state.raster.fragment_color(),
            top_down: false,
            stencil: stencil.as_deref(),
        };
        let kind = match kind {
            Kind::DepthStencil => Kind::Depth,
            k => k,
        };
        self.draw_image(&image, kind, options)
    }

    /// Draws an unpacked image at the raster position (valid), through pixel zoom, the
    /// pixel transfer operations (when `options.transfer`) and the fragment operations.
    /// GL_OUT_OF_MEMORY when its working copy does not fit (nothing is drawn then).
    fn draw_image(&mut self, image: &Image, kind: Kind, options: DrawOptions) -> GlResult {
        let (w, h) = (image.width, image.height);
        if kind == Kind::ColorIndex {
            // Mesa stores colour indices as an RGBA8 texture, looked up in the I→R, I→G,
            // I→B, I→A maps on the way, and draws it with no other transfer: no index
            // shift or offset, scale, bias or colour maps (measured).
            let transfer = &self.state.pixel_transfer;
            let mut indices = vec![0u8; w];
            let mut index32 = vec![0u32; w];
            let mut rgba = vec![[0.0; 4]; w];
            let mut bytes = memory::with_capacity(w * h * 4)?;
            for j in 0..h {
                image.index_row(j, &mut indices);
                for (wide, &i) in index32.iter_mut().zip(&indices) {
                    *wide = u32::from(i);
                }
                transfer.index_to_rgba(&index32, &mut rgba, false);
                bytes.extend(rgba.iter().flat_map(|c| c.map(to_unorm8)));
            }
            let store = PixelStore {
                alignment: 1,
                ..PixelStore::default()
            };
            if let Ok(rgba) = Image::new(w, h, GL_RGBA, GL_UNSIGNED_BYTE, &store, &bytes) {
                let options = DrawOptions {
                    transfer: false,
                    ..options
                };
                self.draw_image(&rgba, Kind::Color(Format::Rgba), options)?;
            }
            return Ok(());
        }
        let texture = self.raster_texturing(false);
        let r = &self.state.raster;
        // lroundf into a GLint.
        let origin = [r.position[0].round() as i32, r.position[1].round() as i32];
        let draw = self.draw_state();
        let ops = draw.ops;
        let clip = draw.clip_rect;
        let layout = self.renderer.layout();
        let size = [w, h];
        let axis = self.y_axis();
        let coverage = Coverage::new(
            (layout.width, axis),
            origin,
            r.zoom,
            size,
            r.position[2],
            &clip,
            options.top_down,
        );
        let transfer = &self.state.pixel_transfer;
        let color_transfer = options.transfer && !transfer.color_is_identity();
        let write_mask = self.state.stencil.write_mask;
        let depth_mask = self.state.depth_mask;
        let buffers = self.draw_color_buffers();
        // The colour maps look into the image itself (see `pixels::transfer`): a copy of
        // the whole image, made before anything is drawn.
        let colors = matches!(kind, Kind::Color(_) | Kind::ColorIndex);
        let mut whole = match colors && color_transfer && transfer.map_color {
            true => memory::filled(w * h, [0.0f32; 4])?,
            false => Vec::new(),
        };
        self.renderer.framebuffer().draw_into(buffers, |fb| {
            let mut target = fb.target();
            let mut fragments = Fragments::new(&ops, &mut target);
            match kind {
                Kind::Color(_) | Kind::ColorIndex
                    if ops.plain_color()
                        && !color_transfer
                        && texture.is_none()
                        && !fragments.target.precision.is_wide() =>
                {
                    // No alpha test, blending or logic op, an 8-bit buffer: the colour
                    // lands as the fragment rounding gives it, so rows are converted to
                    // bytes once.
                    let z = quad_depth(r.position[2]);
                    let mut floats = vec![[0.0f32; 4]; w];
                    let fill = |j, out: &mut [[u8; 4]]| {
                        if !image.color_row_unorm8(j, out) {
                            image.color_row(j, &mut floats);
                            for (o, c) in out.iter_mut().zip(&floats) {
                                *o = c.map(to_unorm8);
                            }
                        }
                    };
                    coverage.draw(&clip, layout.height, size, fill, |x, y, c| {
                        fragments.write_bytes(x, y, z, c)
                    });
                }
                Kind::Color(_) | Kind::ColorIndex => {
                    let z = quad_depth(r.position[2]);
                    // Transferred colour starts from the texel Mesa's shader samples: 8-bit
                    // images as `unorm8_texel`, others as unpacked.
                    let unorm8 = matches!(
                        image.ty,
                        Type::Basic(Basic::UnsignedByte) | Type::Packed(Packed { bytes: 1, .. })
                    );
                    let mut bytes = vec![[0u8; 4]; w];
                    let mut texels = |j: usize, out: &mut [[f32; 4]]| {
                        if color_transfer && unorm8 && image.color_row_unorm8(j, &mut bytes) {
                            for (o, b) in out.iter_mut().zip(&bytes) {
                                *o = b.map(unorm8_texel);
                            }
                        } else {
                            image.color_row(j, out);
                        }
                    };
                    for (j, row) in whole.chunks_exact_mut(w.max(1)).enumerate() {
                        texels(j, row);
                    }
                    let whole = &whole;
                    let fill = |j, out: &mut [[f32; 4]]| {
                        texels(j, out);
                        if color_transfer {
                            transfer.draw_rgba(out, whole, w, options.top_down);
                        }
                    };
                    coverage.draw(&clip, layout.height, size, fill, |x, y, c| {
                        let c = texture.as_ref().map_or(*c, |t| t(*c));
                        fragments.write(x, y, z, &c);
                    });
                }
                Kind::Depth if options.stencil.is_some() => {
                    let stencil = options.stencil.unwrap_or_default();
                    let mut depth = vec![0.0; w];
                    let fill = |j: usize, out: &mut [(f32, u8)]| {
                        image.depth_row(j, &mut depth);
                        let row = stencil.get(j * w..(j + 1) * w).unwrap_or_default();
                        for ((o, &z), &s) in out.iter_mut().zip(&depth).zip(row) {
                            *o = (z, s);
                        }
                    };
                    let width = target.width;
                    let mut passed = 0;
                    coverage.draw(&clip, layout.height, size, fill, |x, y, &(z, s)| {
                        let index = y as usize * width + x as usize;
                        if let Some((values, bits)) = target.depth.as_mut().filter(|_| depth_mask) {
                            values[index] = quantize_fragment_depth(z, *bits);
                        }
                        if let Some(stored) = target.stencil.as_deref_mut().map(|b| &mut b[index]) {
                            *stored = (*stored & !write_mask) | (s & write_mask);
                        }
                        passed += 1;
                    });
                    if ops.count {
                        target.samples += passed;
                    }
                }
                Kind::Depth => {
                    let color = options.depth_color;
                    let color = texture.as_ref().map_or(color, |t| t(color));
                    let depth_transfer = options.transfer && !transfer.depth_is_identity();
                    let fill = |j, out: &mut [f32]| {
                        image.depth_row(j, out);
                        if depth_transfer {
                            transfer.depth(out);
                        }
                    };
                    coverage.draw(&clip, layout.height, size, fill, |x, y, &z| {
                        fragments.write(x, y, z, &color)
                    });
                }
                // Drawn as depth with `options.stencil` (see `draw_pixels`).
                Kind::DepthStencil => {}
                Kind::Stencil => {
                    let mask = write_mask;
                    let width = target.width;
                    // Mesa 22.3 applies no index shift, offset or S→S map to stencil images
                    // (measured; its texture upload turns them off).
                    // Every pixel written passes (Mesa's shader exports the stencil with
                    // the tests replaced), so each is counted.
                    let mut passed = 0;
                    if let Some(stencil) = target.stencil.as_deref_mut() {
                        let fill = |j, out: &mut [u8]| image.index_row(j, out);
                        coverage.draw(&clip, layout.height, size, fill, |x, y, &s| {
                            let stored = &mut stencil[y as usize * width + x as usize];
                            *stored = (*stored & !mask) | (s & mask);
                            passed += 1;
                        });
                    }
                    if ops.count {
                        target.samples += passed;
                    }
                }
            }
        })?;
        Ok(())
    }

    /// glCopyPixels: the `width`×`height` rectangle at (x, y) of the read buffer, copied
    /// first (so overlapping regions work), then drawn at the raster position like
    /// glDrawPixels. What Mesa 22.3 (`st_CopyPixels`) does, reproduced:
    ///
    /// - for GL_COLOR with pixel zoom exactly 1, source and destination (each clipped,
    ///   the destination also by the scissor box) not overlapping, and no pixel
    ///   transfer, blending, alpha test, logic op other than GL_COPY, depth test (other
    ///   than GL_ALWAYS without depth writes), fog or stencil operation other than
    ///   GL_KEEP on, Mesa blits: colours are copied as they are, past the colour mask;
    /// - otherwise it draws the copy as a glDrawPixels image: colour with the colour
    ///   transfer of glDrawPixels; depth without depth scale and bias, coloured with the
    ///   current colour; stencil without any transfer, under the stencil write mask.
    ///
    /// Pixels of the source outside the read buffer are not copied by the blit and read
    /// as 0 otherwise (Mesa draws what its fresh texture holds there). Copies wider or
    /// taller than 16384 draw nothing without the blit (Mesa cannot make the texture).
    ///
    /// Depth reaches the fragments as Mesa's copy through a depth texture gives it: a
    /// stored z sampled as `z · (1/(2^bits − 1))` in f32, stored again as a fragment's
    /// depth, sampled again (two trips; measured on all 576 values of a 24-bit ramp).
    ///
    /// EXT_packed_depth_stencil's GL_DEPTH_STENCIL_EXT (which Mesa takes without the
    /// extension named) needs both buffers and copies both at once, in one trip, as
    /// Mesa's `draw_textured_quad` writes them: the stencil replaced under the write
    /// mask, the depth under the depth mask, both tests passing, no colour written.
    pub fn copy_pixels(&mut self, x: i32, y: i32, width: i32, height: i32, ty: GLenum) -> GlResult {
        self.outside_begin_end()?;
        if width < 0 || height < 0 {
            return Err(invalid_value(format!("negative size {width}x{height}")));
        }
        let kind = match ty {
            GL_COLOR => CopyKind::Color,
            GL_DEPTH => CopyKind::Depth,
            GL_STENCIL => CopyKind::Stencil,
            GL_DEPTH_STENCIL_EXT => CopyKind::DepthStencil,
            _ => return Err(invalid_enum(format!("copy type 0x{ty:04X}"))),
        };
        self.check_pixel_framebuffer("glCopyPixels")?;
        let layout = self.renderer.layout();
        let read_layout =
            self.with_pixel_read_framebuffer("glCopyPixels", |c| Ok(c.renderer.layout()))?;
        if kind == CopyKind::Color {
            self.check_read_color("glCopyPixels")?;
        }
        let depth = matches!(kind, CopyKind::Depth | CopyKind::DepthStencil);
        let stencil = matches!(kind, CopyKind::Stencil | CopyKind::DepthStencil);
        if depth && (layout.depth_bits == 0 || read_layout.depth_bits == 0) {
            return Err(invalid_operation("there is no depth buffer to copy"));
        }
        if stencil && (layout.stencil_bits == 0 || read_layout.stencil_bits == 0) {
            return Err(invalid_operation("there is no stencil buffer to copy"));
        }
        // GL_FEEDBACK writes a GL_COPY_PIXEL_TOKEN; neither it nor GL_SELECT draws.
        if self.copy_pixel_token() {
            return Ok(());
        }
        if !self.state.raster.valid || width == 0 || height == 0 {
            return Ok(());
        }
        let s = &self.state;
        let r = &s.raster;
        let dest = [r.position[0].round() as i32, r.position[1].round() as i32];
        let draw = self.draw_state();
        let fb_rect = ClipRect {
            x0: 0,
            y0: 0,
            x1: read_layout.width as i32,
            y1: read_layout.height as i32,
        };
        // A source wholly outside the read buffer copies nothing (`_mesa_clip_readpixels`).
        let Some(src) = clip_rect(x, y, width, height, &fb_rect) else {
            return Ok(());
        };
        // Depth and stencil never blit: llvmpipe cannot render to their formats, which
        // `blit_copy_pixels` asks for (measured: a GL_NEVER depth test stops the copy).
        let reads_drawn = self
            .fbos
            .reads_drawn(self.state.read_buffer, &self.state.draw_buffers);
        if r.zoom == [1.0, 1.0]
            && kind == CopyKind::Color
            && reads_drawn
            && self.color_copy_may_blit()
        {
            // Source pixel (x + i, y + j) lands on (dest + i, dest + j).
            let (dx, dy) = (
                i64::from(dest[0]) - i64::from(x),
                i64::from(dest[1]) - i64::from(y),
            );
            let dst = shift(&src, dx, dy).intersect(draw.clip_rect);
            if dst.is_empty() {
                return Ok(());
            }
            if !overlap(&shift(&dst, -dx, -dy), &dst) {
                return Ok(self.blit(&dst, dx, dy)?);
            }
        }
        // Mesa copies through a texture, which cannot be larger than llvmpipe's limit:
        // larger copies draw nothing.
        if width > MAX_COPY_SIZE || height > MAX_COPY_SIZE {
            return Ok(());
        }
        let (w, h) = (width as usize, height as usize);
        let source = self.with_pixel_read_framebuffer("glCopyPixels", |c| {
            Ok(c.read_copy_source(kind, (x, y), (w, h))?)
        })?;
        let store = PixelStore {
            alignment: 1,
            ..PixelStore::default()
        };
        let (bytes, format, ty, image_kind) = (source.bytes, source.format, source.ty, source.kind);
        let copied_stencil = source.stencil;
        let image = Image::new(w, h, format, ty, &store, &bytes).map_err(pack_error)?;
        let current = self.state.current.color.map(|c| c.clamp(0.0, 1.0));
        let options = DrawOptions {
            transfer: kind == CopyKind::Color,
            depth_color: current,
            // Mesa's window framebuffers are stored top row first, its framebuffer
            // objects bottom row first: the copy's texture is one or the other.
            top_down: self.fbos.read == 0,
            stencil: copied_stencil.as_deref(),
        };
        self.draw_image(&image, image_kind, options)
    }

    /// What glCopyPixels copies from the renderer's framebuffer: the `size` rectangle
    /// at `at`, as the image [`Context::draw_image`] draws.
    fn read_copy_source(
        &mut self,
        kind: CopyKind,
        (x, y): (i32, i32),
        (w, h): (usize, usize),
    ) -> Result<CopySource, OutOfMemory> {
        let read = self.read_color_buffer();
        let fb = &*self.renderer.framebuffer();
        let pixel = |i: usize, j: usize| -> Option<usize> {
            let (px, py) = (i64::from(x) + i as i64, i64::from(y) + j as i64);
            (px >= 0 && py >= 0 && (px as usize) < fb.width && (py as usize) < fb.height)
                .then(|| py as usize * fb.width + px as usize)
        };
        // A multisample window's read buffer resolved (Mesa copies it to a texture).
        let source = fb.resolved(read)?;
        let stencil_bytes = || -> Result<Vec<u8>, OutOfMemory> {
            let stencil = fb.stencil.as_ref().expect("checked above");
            let mut bytes = memory::with_capacity(w * h)?;
            for j in 0..h {
                for i in 0..w {
                    bytes.push(pixel(i, j).map_or(0, |p| stencil[p]));
                }
            }
            Ok(bytes)
        };
        // The depth as Mesa's depth texture gives it, after `trips` trips through it.
        let depth_floats = |trips: usize| -> Result<Vec<u8>, OutOfMemory> {
            let depth = fb.depth.as_ref().expect("checked above");
            let mut bytes = memory::with_capacity(w * h * 4)?;
            for j in 0..h {
                for i in 0..w {
                    let mut z = pixel(i, j).map_or(0, |p| depth.values[p]);
                    for _ in 1..trips {
                        z = quantize_fragment_depth(depth_texel(z, depth.bits), depth.bits);
                    }
                    bytes.extend(depth_texel(z, depth.bits).to_ne_bytes());
                }
            }
            Ok(bytes)
        };
        let mut copied_stencil = None;
        let (bytes, format, ty, image_kind) = match kind {
            // A wide colour buffer's values, as Mesa unpacks them into its copy.
            CopyKind::Color if fb.precision.is_wide() && !fb.double_buffered() => {
                let mut bytes = memory::with_capacity(w * h * 16)?;
                for j in 0..h {
                    for i in 0..w {
                        let c = pixel(i, j).map_or([0.0; 4], |p| fb.precision.unpack(&fb.wide[p]));
                        bytes.extend(c.iter().flat_map(|c| c.to_ne_bytes()));
                    }
                }
                (bytes, GL_RGBA, GL_FLOAT, Kind::Color(Format::Rgba))
            }
            CopyKind::Color => {
                let mut bytes = memory::with_capacity(w * h * 4)?;
                for j in 0..h {
                    for i in 0..w {
                        bytes.extend(pixel(i, j).map_or([0; 4], |p| source[p]));
                    }
                }
                (bytes, GL_RGBA, GL_UNSIGNED_BYTE, Kind::Color(Format::Rgba))
            }
            CopyKind::Depth => (depth_floats(2)?, GL_DEPTH_COMPONENT, GL_FLOAT, Kind::Depth),
            CopyKind::Stencil => (
                stencil_bytes()?,
                GL_STENCIL_INDEX,
                GL_UNSIGNED_BYTE,
                Kind::Stencil,
            ),
            CopyKind::DepthStencil => {
                copied_stencil = Some(stencil_bytes()?);
                (depth_floats(1)?, GL_DEPTH_COMPONENT, GL_FLOAT, Kind::Depth)
            }
        };
        Ok(CopySource {
            bytes,
            stencil: copied_stencil,
            format,
            ty,
            kind: image_kind,
        })
    }

    /// Whether Mesa's blit may copy colour: no fragment operation that would change it.
    fn color_copy_may_blit(&self) -> bool {
        let s = &self.state;
        let on = |cap| s.caps.on(cap);
        let st = &s.stencil;
        !s.draw_buffers.none()
            // Mesa draws the copy as a quad while an occlusion query counts.
            && !self.queries.counting()
            && s.pixel_transfer.color_is_identity()
            && !on(GL_BLEND)
            && !on(GL_ALPHA_TEST)
            && (!on(GL_COLOR_LOGIC_OP) || s.color_ops.logic_op == GL_COPY)
            && (!on(GL_DEPTH_TEST)
                || (s.depth_func == crate::fragment::CompareFunc::Always && !s.depth_mask))
            && !on(GL_FOG)
            && (!on(GL_STENCIL_TEST)
                || [st.fail, st.depth_fail, st.depth_pass]
                    .iter()
                    .all(|op| *op == crate::fragment::StencilOp::Keep))
    }

    /// Mesa's blit of glCopyPixels(GL_COLOR): the destination pixels `dst` take the
    /// colours of the pixels (−dx, −dy) from them, unchanged.
    /// The read buffer is copied first unless it is the one buffer drawn to.
    fn blit(&mut self, dst: &ClipRect, dx: i64, dy: i64) -> Result<(), OutOfMemory> {
        let read = self.read_color_buffer();
        let buffers = self.draw_color_buffers();
        let fb = self.renderer.framebuffer();
        let source = match buffers != [read] {
            true => Some(memory::copied(fb.color_buffer(read))?),
            false => None,
        };
        // A wide colour buffer is single-buffered: its values copy within it.
        let width = fb.width;
        fb.draw_into(buffers, |fb| {
            for y in dst.y0..dst.y1 {
                let sy = (i64::from(y) - dy) as usize;
                let (d0, s0) = (
                    y as usize * width + dst.x0 as usize,
                    sy * width + (i64::from(dst.x0) - dx) as usize,
                );
                let n = (dst.x1 - dst.x0) as usize;
                match &source {
                    Some(source) => fb.color[d0..d0 + n].copy_from_slice(&source[s0..s0 + n]),
                    None => fb.color.copy_within(s0..s0 + n, d0),
                }
                if fb.precision.is_wide() {
                    fb.wide.copy_within(s0..s0 + n, d0);
                }
            }
        })
    }
}

/// llvmpipe's largest 2D texture (`LP_MAX_TEXTURE_2D_LEVELS` 15: 16384 texels).
const MAX_COPY_SIZE: i32 = 16384;

/// What glCopyPixels copies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum CopyKind {
    Color,
    Depth,
    Stencil,
    DepthStencil,
}

/// What glCopyPixels read, to draw: the image's bytes in `format` and `ty`, and the
/// stencil drawn with a depth-stencil copy's depth.
struct CopySource {
    bytes: Vec<u8>,
    stencil: Option<Vec<u8>>,
    format: GLenum,
    ty: GLenum,
    kind: Kind,
}

/// How [`Context::draw_image`] treats an image.
#[derive(Clone, Copy, Debug)]
struct DrawOptions<'a> {
    /// Apply the pixel transfer operations.
    transfer: bool,
    /// The colour of depth images' fragments.
    depth_color: [f32; 4],
    /// Mesa's texture holds the image top-down (glCopyPixels): texel rows are sampled
    /// from the top.
    top_down: bool,
    /// A depth image's stencil, row by row as its depth: drawn as Mesa draws depth and
    /// stencil together (`draw_textured_quad` with both written): the stencil replaced
    /// under the write mask, the depth under the depth mask, both tests passing, no
    /// colour written.
    stencil: Option<&'a [u8]>,
}
