//! Texture images (GL 1.1 §3.8.1–3.8.3): glTexImage, glTexSubImage, glCopyTexImage,
//! glCopyTexSubImage and glGetTexImage, the checks of their sizes and levels, and the
//! client images they unpack. How each internal format is stored follows Mesa (see
//! `state::texture`).

use super::readback::pack_error;
use super::texture::{TextureObject, MAX_LEVELS, MAX_TEXTURE_SIZE};
use super::{bad_enum, invalid_operation, invalid_value, Context, GlResult};
use crate::enums::*;
use crate::memory;
use crate::pixels::transfer::PixelTransfer;
use crate::pixels::unpack::Image;
use crate::pixels::PixelStore;
use crate::texture::{Base, Dim, InternalFormat, TexImage};
use crate::types::GLenum;
use std::sync::Arc;

/// Floor of log2 of n > 0.
fn log2(n: usize) -> usize {
    (usize::BITS - 1 - n.leading_zeros()) as usize
}

/// Checks an image size with `border` against the limits of `level`: INVALID_VALUE
/// (the caller turns it into an empty proxy for proxy targets).
fn check_size(dim: Dim, level: i32, width: i32, height: i32, border: i32) -> GlResult {
    if border != 0 && border != 1 {
        return Err(invalid_value(format!("border {border} is not 0 or 1")));
    }
    let max = MAX_TEXTURE_SIZE >> level;
    let ok = |n: i32| n >= 2 * border && n - 2 * border <= max;
    if !ok(width) || (dim == Dim::Two && !ok(height)) {
        return Err(invalid_value(format!(
            "size {width}x{height} with border {border} is outside 0..={max} at level {level}"
        )));
    }
    Ok(())
}

pub(super) fn check_level(level: i32) -> GlResult<usize> {
    if !(0..MAX_LEVELS as i32).contains(&level) {
        return Err(invalid_value(format!("level {level} is outside 0..15")));
    }
    Ok(level as usize)
}

/// An image read back: width, height and RGBA texels, bottom row first.
pub type ImageData = (usize, usize, Vec<[u8; 4]>);

/// A client image for glTexImage / glTexSubImage: size, format, type, layout and bytes.
pub struct ClientImage<'a> {
    pub width: i32,
    pub height: i32,
    pub format: GLenum,
    pub ty: GLenum,
    pub store: PixelStore,
    pub data: Option<&'a [u8]>,
}

impl ClientImage<'_> {
    /// The RGBA bytes of the image, row by row from the bottom (None for a NULL image),
    /// after the pixel transfer operations (GL 1.5 §3.8.1): colour indices through the
    /// index shift and offset and the I→RGBA maps, colours through scale, bias and (with
    /// GL_MAP_COLOR) the colour maps.
    fn rgba8(&self, transfer: &PixelTransfer) -> GlResult<Option<Vec<[u8; 4]>>> {
        let (w, h) = (self.width.max(0) as usize, self.height.max(0) as usize);
        // Depth and stencil images are no colour.
        if matches!(self.format, GL_STENCIL_INDEX | GL_DEPTH_COMPONENT) {
            crate::pixels::unpack::parse(self.format, self.ty).map_err(pack_error)?;
            return Err(invalid_operation(
                "colour-index, stencil and depth images do not make colour textures",
            ));
        }
        let Some(data) = self.data else {
            crate::pixels::unpack::parse(self.format, self.ty).map_err(pack_error)?;
            return Ok(None);
        };
        let image =
            Image::new(w, h, self.format, self.ty, &self.store, data).map_err(pack_error)?;
        let mut out = memory::filled(w * h, [0u8; 4])?;
        let mut floats = vec![[0f32; 4]; w];
        let mut bytes = vec![[0u8; 4]; w];
        let mut indices = vec![0u8; w];
        let mut indices32 = vec![0u32; w];
        let index = self.format == GL_COLOR_INDEX;
        let identity = transfer.color_is_identity();
        for (row, dst) in out.chunks_exact_mut(w.max(1)).enumerate().take(h) {
            if index {
                image.index_row(row, &mut indices);
                for (wide, &i) in indices32.iter_mut().zip(&indices) {
                    *wide = u32::from(i);
                }
                transfer.index_to_rgba(&indices32, &mut floats, true);
            } else if identity {
                if image.color_row_unorm8(row, dst) {
                    continue;
                }
                image.color_row(row, &mut floats);
            } else {
                // 8-bit colours enter the transfer as the texels Mesa's unpack makes.
                if image.color_row_unorm8(row, &mut bytes) {
                    for (f, b) in floats.iter_mut().zip(&bytes) {
                        *f = b.map(crate::pixels::transfer::unorm8_texel);
                    }
                } else {
                    image.color_row(row, &mut floats);
                }
                transfer.rgba(&mut floats);
            }
            for (d, f) in dst.iter_mut().zip(&floats) {
                *d = f.map(crate::fragment::to_unorm8);
            }
        }
        Ok(Some(out))
    }
}

impl Context {
    /// glTexImage1D / glTexImage2D (`dims` says which was called).
    pub fn tex_image(
        &mut self,
        dims: Dim,
        target: GLenum,
        level: i32,
        internal_format: i32,
        border: i32,
        image: &ClientImage,
    ) -> GlResult {
        self.outside_begin_end()?;
        let (dim, proxy) = match Dim::from_target(target) {
            Some((d, p)) if d == dims => (d, p),
            _ => return bad_enum("texture target", target),
        };
        let level = check_level(level)?;
        let Some(format) = InternalFormat::from_gl(internal_format as GLenum) else {
            return Err(invalid_value(format!(
                "internal format 0x{internal_format:04X} is not accepted"
            )));
        };
        let height = if dim == Dim::One {
            1 + 2 * border
        } else {
            image.height
        };
        let sized = check_size(dim, level as i32, image.width, height, border);
        if proxy {
            crate::pixels::unpack::parse(image.format, image.ty).map_err(pack_error)?;
            let object = self.bound_texture_mut(dim, true);
            set_level(
                object,
                level,
                // Mesa keeps a proxy's size and border as given.
                sized.is_ok().then(|| TexImage {
                    width: image.width as usize,
                    height: if dim == Dim::One { 1 } else { height as usize },
                    internal_format: internal_format as GLenum,
                    format,
                    texels: Arc::new(Vec::new()),
                    border: border as u8,
                }),
            );
            return Ok(());
        }
        sized?;
        let full = ClientImage { height, ..*image };
        let rgba = full.rgba8(&self.state.pixel_transfer)?;
        let (w, h) = (image.width as usize, height as usize);
        let b = border as usize;
        let (iw, ih) = (w - 2 * b, h - 2 * b);
        let mut texels = memory::with_capacity(iw * ih)?;
        for j in 0..ih {
            for i in 0..iw {
                let c = rgba
                    .as_ref()
                    .map_or([0, 0, 0, 0], |px| px[(j + b) * w + i + b]);
                texels.push(format.texel(c));
            }
        }
        self.store_image(
            dim,
            level,
            (internal_format as GLenum, format),
            (iw, ih),
            texels,
        );
        Ok(())
    }

    /// Puts an image of `size` texels (its border stripped) at `level` of the texture
    /// bound to `dim`'s target; `formats`: the internal format as given and as stored.
    fn store_image(
        &mut self,
        dim: Dim,
        level: usize,
        (internal_format, format): (GLenum, InternalFormat),
        (width, height): (usize, usize),
        texels: Vec<[u8; 4]>,
    ) {
        let image = TexImage {
            width,
            height,
            internal_format,
            format,
            texels: Arc::new(texels),
            border: 0,
        };
        set_level(self.bound_texture_mut(dim, false), level, Some(image));
    }

    /// The image at `level` of the texture bound to `target` for a sub-image update.
    fn sub_image_target(&self, dims: Dim, target: GLenum, level: i32) -> GlResult<usize> {
        match Dim::from_target(target) {
            Some((d, false)) if d == dims => {}
            _ => return bad_enum("texture target", target),
        }
        let level = check_level(level)?;
        if self.bound_texture(dims).level(level).is_none() {
            return Err(invalid_operation(format!("level {level} has no image")));
        }
        Ok(level)
    }

    /// Checks that the rectangle (x, y, w, h) lies inside `level` of the bound texture
    /// (before any image is read or allocated).
    fn check_sub_rect(
        &self,
        dim: Dim,
        level: usize,
        (x, y, w, h): (i32, i32, i32, i32),
    ) -> GlResult {
        let image = self
            .bound_texture(dim)
            .level(level)
            .expect("checked by the caller");
        let (iw, ih) = (image.width as i64, image.height as i64);
        let (x, y, w, h) = (x as i64, y as i64, w as i64, h as i64);
        if w < 0 || h < 0 || x < 0 || y < 0 || x + w > iw || y + h > ih {
            return Err(invalid_value(format!(
                "rectangle {x},{y} {w}x{h} is outside the {iw}x{ih} image"
            )));
        }
        Ok(())
    }

    /// Writes `rgba` (w×h, bottom row first) at (x, y) of `level` of the bound texture;
    /// the rectangle was checked by [`Self::check_sub_rect`].
    fn write_sub_image(
        &mut self,
        dim: Dim,
        level: usize,
        (x, y, w, h): (i32, i32, i32, i32),
        rgba: Option<Vec<[u8; 4]>>,
    ) -> GlResult {
        let object = self.bound_texture_mut(dim, false);
        let image = object.levels[level]
            .as_mut()
            .expect("checked by the caller");
        let iw = image.width as i64;
        let (x, y, w, h) = (x as i64, y as i64, w as i64, h as i64);
        let Some(rgba) = rgba else {
            return Ok(());
        };
        let format = image.format;
        if Arc::get_mut(&mut image.texels).is_none() {
            // Shared with a draw still holding it: written into a copy.
            image.texels = Arc::new(memory::copied(&image.texels)?);
        }
        let texels = Arc::make_mut(&mut image.texels);
        for j in 0..h as usize {
            for i in 0..w as usize {
                texels[(y as usize + j) * iw as usize + x as usize + i] =
                    format.texel(rgba[j * w as usize + i]);
            }
        }
        Ok(())
    }

    /// glTexSubImage1D / 2D.
    pub fn tex_sub_image(
        &mut self,
        dims: Dim,
        target: GLenum,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        image: &ClientImage,
    ) -> GlResult {
        self.outside_begin_end()?;
        let level = self.sub_image_target(dims, target, level)?;
        let height = if dims == Dim::One { 1 } else { image.height };
        let rect = (xoffset, yoffset, image.width, height);
        self.check_sub_rect(dims, level, rect)?;
        let full = ClientImage { height, ..*image };
        let rgba = full.rgba8(&self.state.pixel_transfer)?;
        self.write_sub_image(dims, level, rect, rgba)
    }

    /// The read buffer's rectangle (x, y, w, h) as RGBA bytes, bottom row first; pixels
    /// outside the framebuffer read as 0. (glCopyTexImage's colours should go through
    /// pixel transfer too, GL 1.5 §3.8.2; not done yet.)
    fn read_rect(&mut self, x: i32, y: i32, w: usize, h: usize) -> GlResult<Vec<[u8; 4]>> {
        let read = self.read_color_buffer();
        let fb = self.renderer.framebuffer();
        let source = fb.color_buffer(read);
        let mut out = memory::filled(w * h, [0u8; 4])?;
        for j in 0..h {
            for i in 0..w {
                let (fx, fy) = (x as i64 + i as i64, y as i64 + j as i64);
                if fx >= 0 && fy >= 0 && (fx as usize) < fb.width && (fy as usize) < fb.height {
                    out[j * w + i] = source[fy as usize * fb.width + fx as usize];
                }
            }
        }
        Ok(out)
    }

    /// glCopyTexImage1D / 2D: the image from the framebuffer (`height` 1 for 1D).
    pub fn copy_tex_image(
        &mut self,
        dims: Dim,
        target: GLenum,
        level: i32,
        internal_format: GLenum,
        (x, y, width, height): (i32, i32, i32, i32),
        border: i32,
    ) -> GlResult {
        self.outside_begin_end()?;
        match Dim::from_target(target) {
            Some((d, false)) if d == dims => {}
            _ => return bad_enum("texture target", target),
        }
        let level = check_level(level)?;
        let Some(format) = InternalFormat::from_gl(internal_format) else {
            // glCopyTexImage's error differs from glTexImage's (Mesa).
            return bad_enum("internal format", internal_format);
        };
        let height = if dims == Dim::One {
            1 + 2 * border
        } else {
            height
        };
        check_size(dims, level as i32, width, height, border)?;
        let b = border as usize;
        let (w, h) = (width as usize, height as usize);
        let rgba = self.read_rect(x, y, w, h)?;
        let (iw, ih) = (w - 2 * b, h - 2 * b);
        let mut texels = memory::with_capacity(iw * ih)?;
        texels.extend(
            (0..ih)
                .flat_map(|j| (0..iw).map(move |i| (i, j)))
                .map(|(i, j)| format.texel(rgba[(j + b) * w + i + b])),
        );
        self.store_image(dims, level, (internal_format, format), (iw, ih), texels);
        Ok(())
    }

    /// glCopyTexSubImage1D / 2D.
    pub fn copy_tex_sub_image(
        &mut self,
        dims: Dim,
        target: GLenum,
        level: i32,
        (xoffset, yoffset): (i32, i32),
        (x, y, width, height): (i32, i32, i32, i32),
    ) -> GlResult {
        self.outside_begin_end()?;
        let level = self.sub_image_target(dims, target, level)?;
        let height = if dims == Dim::One { 1 } else { height };
        let rect = (xoffset, yoffset, width, height);
        self.check_sub_rect(dims, level, rect)?;
        let rgba = self.read_rect(x, y, width as usize, height as usize)?;
        self.write_sub_image(dims, level, rect, Some(rgba))
    }

    /// glGetTexImage: checks the arguments and returns the image (w, h, RGBA as the
    /// base format reads: GL 1.5 §6.1.4, luminance in R, intensity in R, G, B, A).
    pub fn get_tex_image(
        &self,
        target: GLenum,
        level: i32,
        format: GLenum,
        ty: GLenum,
    ) -> GlResult<Option<ImageData>> {
        self.outside_begin_end()?;
        let dim = match target {
            GL_TEXTURE_1D => Dim::One,
            GL_TEXTURE_2D => Dim::Two,
            _ => return bad_enum("texture target", target),
        };
        let level = check_level(level)?;
        match format {
            // Mesa accepts colour indices and returns nothing for a colour texture.
            GL_COLOR_INDEX => {
                crate::pixels::unpack::parse(format, ty).map_err(pack_error)?;
                return Ok(None);
            }
            GL_STENCIL_INDEX | GL_DEPTH_COMPONENT => {
                crate::pixels::unpack::parse(format, ty).map_err(pack_error)?;
                return Err(invalid_operation("the texture has no depth or stencil"));
            }
            _ => {}
        }
        crate::pixels::format::parse(format, ty).map_err(pack_error)?;
        let Some(image) = self.bound_texture(dim).level(level) else {
            return Ok(None);
        };
        // Luminance is R alone (Mesa rebases; glReadPixels would sum R, G and B).
        let luminance = matches!(format, GL_LUMINANCE | GL_LUMINANCE_ALPHA);
        let mut texels = memory::with_capacity(image.texels.len())?;
        texels.extend(
            image
                .texels
                .iter()
                .map(|&[r, g, b, a]| match image.format.base {
                    Base::Intensity if luminance => [r, 0, 0, 255],
                    _ if luminance => [r, 0, 0, a],
                    Base::Alpha => [0, 0, 0, a],
                    Base::Luminance => [r, 0, 0, 255],
                    Base::LuminanceAlpha => [r, 0, 0, a],
                    Base::Intensity => [r, 0, 0, 255],
                    Base::Rgb => [r, g, b, 255],
                    Base::Rgba => [r, g, b, a],
                }),
        );
        Ok(Some((image.width, image.height, texels)))
    }
}

/// Stores `image` (or clears, for None) at `level`, growing the level list as needed.
fn set_level(object: &mut TextureObject, level: usize, image: Option<TexImage>) {
    if object.levels.len() <= level {
        object.levels.resize(level + 1, None);
    }
    object.levels[level] = image;
}

/// log2 helper for the sampler (levels of a w×h texture).
pub fn level_count(w: usize, h: usize) -> usize {
    log2(w.max(h).max(1)) + 1
}
