//! Texture state (GL 1.1 §3.8): texture objects (their images and parameters are
//! `crate::texture`'s types), the texture units' bindings, environment (glTexEnv) and
//! coordinate generation (glTexGen, `vertex::texgen::TexGen`), and the commands that set
//! and query them. Sampling and the environment's arithmetic live in
//! `fragment::texture`; this module only keeps what the program set.
//!
//! Choices that follow Mesa 22.3 (llvmpipe), measured with glGetTexLevelParameter:
//!
//! - images are stored the way gallium stores the format Mesa picks for the internal
//!   format: 8 bits a channel, except the sized formats with fewer bits (GL_RGB5 keeps
//!   5 bits, GL_RGBA4 4, GL_R3_G3_B2 3/3/2, GL_LUMINANCE4_ALPHA4 4/4), which are
//!   narrowed with rounding (`_mesa_unorm_to_unorm`) and widened again by bit
//!   replication. Formats with more than 8 bits
//!   (GL_RGBA16, GL_LUMINANCE12, ...) report Mesa's sizes but keep 8 bits here;
//! - a border is stripped at glTexImage time (`StripTextureBorder`, as gallium has no
//!   texture borders): the image is stored without it and reports border 0; filtering
//!   at the edge uses GL_TEXTURE_BORDER_COLOR instead;
//! - non-power-of-two sizes are accepted (ARB_texture_non_power_of_two);
//!   GL_MAX_TEXTURE_SIZE is 16384 (15 levels).
//!
//! The state is an array of units (one now) so GL 1.3 multitexture can extend it.

use super::readback::pack_error;
use super::{bad_enum, invalid_operation, invalid_value, Context, GlResult};
use crate::enums::*;
use crate::memory;
use crate::pixels::transfer::PixelTransfer;
use crate::pixels::unpack::Image;
use crate::pixels::PixelStore;
pub use crate::texture::{Base, Dim, InternalFormat, TexImage, TexParams};
use crate::types::GLenum;
use crate::vertex::texgen::TexGen;
use std::collections::HashMap;
use std::sync::Arc;

/// GL_MAX_TEXTURE_SIZE, as llvmpipe's.
pub const MAX_TEXTURE_SIZE: i32 = 16384;
/// Mipmap levels of the largest texture (log2(MAX_TEXTURE_SIZE) + 1).
pub const MAX_LEVELS: usize = 15;
/// Texture units (GL_MAX_TEXTURE_UNITS would be this; GL 1.1 has one).
pub const UNITS: usize = 1;

/// A texture object: its target once bound, its levels and parameters.
#[derive(Clone, Debug, Default)]
pub struct TextureObject {
    pub dim: Option<Dim>,
    pub levels: Vec<Option<TexImage>>,
    pub params: TexParams,
}

impl TextureObject {
    fn level(&self, level: usize) -> Option<&TexImage> {
        self.levels.get(level).and_then(Option::as_ref)
    }

    /// Whether the texture can be sampled with its filters (GL 1.5 §3.8.10): a base
    /// image of non-zero size and, for a mipmap filter, every level down to 1×1 of the
    /// sizes and internal format the base implies. Returns the levels to sample.
    pub fn complete_levels(&self) -> Option<Vec<TexImage>> {
        let base = self.level(0)?;
        if base.width == 0 || base.height == 0 {
            return None;
        }
        let mipmapped = !matches!(self.params.min_filter, GL_NEAREST | GL_LINEAR);
        if !mipmapped {
            return Some(vec![base.clone()]);
        }
        let mut levels = vec![base.clone()];
        let (mut w, mut h) = (base.width, base.height);
        let mut i = 0;
        while w > 1 || h > 1 {
            i += 1;
            w = (w / 2).max(1);
            h = (h / 2).max(1);
            let image = self.level(i)?;
            // Mesa compares the internal formats as given (GL_RGBA and GL_RGBA8 differ).
            if image.width != w
                || image.height != h
                || image.internal_format != base.internal_format
            {
                return None;
            }
            levels.push(image.clone());
        }
        Some(levels)
    }
}

/// One texture unit's state (bindings, environment, coordinate generation); the
/// enables are capabilities and the texture matrix is `State::texture_matrix`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextureUnit {
    /// Names bound to GL_TEXTURE_1D and GL_TEXTURE_2D.
    pub bound: [u32; 2],
    pub env_mode: GLenum,
    pub env_color: [f32; 4],
    /// S, T, R, Q.
    pub gen: [TexGen; 4],
    /// glPushAttrib(GL_TEXTURE_BIT) keeps the bound objects' parameters here.
    pub saved_params: Option<[TexParams; 2]>,
}

impl Default for TextureUnit {
    fn default() -> Self {
        TextureUnit {
            bound: [0, 0],
            env_mode: GL_MODULATE,
            env_color: [0.0; 4],
            gen: TexGen::initial(),
            saved_params: None,
        }
    }
}

/// The texture state saved by glPushAttrib: the units.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TextureState {
    pub units: [TextureUnit; UNITS],
    /// The unit commands address (glActiveTexture later; always 0 now).
    pub active: usize,
}

/// The texture objects of a context (name 0 is each target's default object).
#[derive(Debug, Default)]
pub struct TextureObjects {
    objects: HashMap<u32, TextureObject>,
    defaults: [TextureObject; 2],
    /// Proxy images (GL_PROXY_TEXTURE_1D/2D): only their sizes are kept.
    proxies: [TextureObject; 2],
    next_name: u32,
}

impl TextureObjects {
    pub fn get(&self, name: u32, dim: Dim) -> Option<&TextureObject> {
        if name == 0 {
            Some(&self.defaults[dim as usize])
        } else {
            self.objects.get(&name)
        }
    }

    fn get_mut(&mut self, name: u32, dim: Dim) -> Option<&mut TextureObject> {
        if name == 0 {
            Some(&mut self.defaults[dim as usize])
        } else {
            self.objects.get_mut(&name)
        }
    }
}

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

fn check_level(level: i32) -> GlResult<usize> {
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
    fn unit(&self) -> &TextureUnit {
        &self.state.texture.units[self.state.texture.active]
    }

    fn unit_mut(&mut self) -> &mut TextureUnit {
        let active = self.state.texture.active;
        &mut self.state.texture.units[active]
    }

    /// The object bound to `dim` on the active unit.
    pub fn bound_texture(&self, dim: Dim) -> &TextureObject {
        let name = self.unit().bound[dim as usize];
        self.textures
            .get(name, dim)
            .unwrap_or(&self.textures.defaults[dim as usize])
    }

    fn bound_texture_mut(&mut self, dim: Dim, proxy: bool) -> &mut TextureObject {
        if proxy {
            return &mut self.textures.proxies[dim as usize];
        }
        let name = self.unit().bound[dim as usize];
        let objects = &mut self.textures;
        if name != 0 && objects.objects.contains_key(&name) {
            objects.objects.get_mut(&name).expect("checked")
        } else {
            &mut objects.defaults[dim as usize]
        }
    }

    pub fn gen_textures(&mut self, n: i32) -> GlResult<Vec<u32>> {
        self.outside_begin_end()?;
        if n < 0 {
            return Err(invalid_value(format!("n = {n} is negative")));
        }
        let mut names = Vec::with_capacity(n as usize);
        while names.len() < n as usize {
            self.textures.next_name = self.textures.next_name.wrapping_add(1).max(1);
            let name = self.textures.next_name;
            if let std::collections::hash_map::Entry::Vacant(e) = self.textures.objects.entry(name)
            {
                e.insert(TextureObject::default());
                names.push(name);
            }
        }
        Ok(names)
    }

    pub fn delete_textures(&mut self, names: &[u32]) -> GlResult {
        self.outside_begin_end()?;
        for &name in names {
            if name == 0 || self.textures.objects.remove(&name).is_none() {
                continue;
            }
            // A deleted bound texture reverts the binding to the default object.
            for unit in &mut self.state.texture.units {
                for b in &mut unit.bound {
                    if *b == name {
                        *b = 0;
                    }
                }
            }
        }
        Ok(())
    }

    pub fn bind_texture(&mut self, target: GLenum, name: u32) -> GlResult {
        self.outside_begin_end()?;
        let dim = match target {
            GL_TEXTURE_1D => Dim::One,
            GL_TEXTURE_2D => Dim::Two,
            _ => return bad_enum("texture target", target),
        };
        if name != 0 {
            let object = self.textures.objects.entry(name).or_default();
            match object.dim {
                Some(d) if d != dim => {
                    return Err(invalid_operation(format!(
                        "texture {name} was created with another target"
                    )))
                }
                Some(_) => {}
                None => object.dim = Some(dim),
            }
        }
        self.unit_mut().bound[dim as usize] = name;
        Ok(())
    }

    pub fn is_texture(&self, name: u32) -> GlResult<bool> {
        self.outside_begin_end()?;
        Ok(name != 0
            && self
                .textures
                .objects
                .get(&name)
                .is_some_and(|o| o.dim.is_some()))
    }

    /// glAreTexturesResident: every texture is resident in softgl; names that are no
    /// texture are GL_INVALID_VALUE.
    pub fn are_textures_resident(&self, names: &[u32]) -> GlResult<Vec<bool>> {
        self.outside_begin_end()?;
        for &name in names {
            if name == 0 || !self.textures.objects.contains_key(&name) {
                return Err(invalid_value(format!("{name} is not a texture")));
            }
        }
        Ok(vec![true; names.len()])
    }

    pub fn prioritize_textures(&mut self, names: &[u32], priorities: &[f32]) -> GlResult {
        self.outside_begin_end()?;
        for (&name, &p) in names.iter().zip(priorities) {
            if name == 0 {
                continue;
            }
            if let Some(o) = self.textures.objects.get_mut(&name) {
                o.params.priority = p.clamp(0.0, 1.0);
            }
        }
        Ok(())
    }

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
        let object = self.bound_texture_mut(dim, false);
        set_level(
            object,
            level,
            Some(TexImage {
                width: iw,
                height: ih,
                internal_format: internal_format as GLenum,
                format,
                texels: Arc::new(texels),
                border: 0,
            }),
        );
        Ok(())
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
        let object = self.bound_texture_mut(dims, false);
        set_level(
            object,
            level,
            Some(TexImage {
                width: iw,
                height: ih,
                internal_format,
                format,
                texels: Arc::new(texels),
                border: 0,
            }),
        );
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

    /// The dimensionality of a glTexParameter / glGetTexParameter target.
    fn param_target(target: GLenum) -> GlResult<Dim> {
        match target {
            GL_TEXTURE_1D => Ok(Dim::One),
            GL_TEXTURE_2D => Ok(Dim::Two),
            _ => bad_enum("texture target", target),
        }
    }

    /// glTexParameter*: `values` holds the parameter's values (4 for the border colour,
    /// already normalised from integers).
    pub fn tex_parameter(&mut self, target: GLenum, pname: GLenum, values: &[f32]) -> GlResult {
        self.outside_begin_end()?;
        let dim = Self::param_target(target)?;
        let Some(&v) = values.first() else {
            return Err(invalid_value("no value"));
        };
        let e = v as GLenum;
        let params = &mut self.bound_texture_mut(dim, false).params;
        match pname {
            GL_TEXTURE_MIN_FILTER => match e {
                GL_NEAREST
                | GL_LINEAR
                | GL_NEAREST_MIPMAP_NEAREST
                | GL_LINEAR_MIPMAP_NEAREST
                | GL_NEAREST_MIPMAP_LINEAR
                | GL_LINEAR_MIPMAP_LINEAR => params.min_filter = e,
                _ => return bad_enum("minification filter", e),
            },
            GL_TEXTURE_MAG_FILTER => match e {
                GL_NEAREST | GL_LINEAR => params.mag_filter = e,
                _ => return bad_enum("magnification filter", e),
            },
            GL_TEXTURE_WRAP_S | GL_TEXTURE_WRAP_T => {
                if !matches!(
                    e,
                    GL_REPEAT | GL_CLAMP | GL_CLAMP_TO_EDGE | GL_CLAMP_TO_BORDER
                ) {
                    return bad_enum("wrap mode", e);
                }
                if pname == GL_TEXTURE_WRAP_S {
                    params.wrap_s = e
                } else {
                    params.wrap_t = e
                }
            }
            GL_TEXTURE_BORDER_COLOR if values.len() >= 4 => {
                params.border_color = [values[0], values[1], values[2], values[3]]
            }
            GL_TEXTURE_PRIORITY => params.priority = v.clamp(0.0, 1.0),
            _ => return bad_enum("texture parameter", pname),
        }
        Ok(())
    }

    /// glGetTexParameter*: the values and whether they are a colour (normalised to
    /// integers) rather than enums/values.
    pub fn get_tex_parameter(&self, target: GLenum, pname: GLenum) -> GlResult<(Vec<f32>, bool)> {
        self.outside_begin_end()?;
        let dim = Self::param_target(target)?;
        let p = &self.bound_texture(dim).params;
        let e = |v: GLenum| (vec![v as f32], false);
        Ok(match pname {
            GL_TEXTURE_MIN_FILTER => e(p.min_filter),
            GL_TEXTURE_MAG_FILTER => e(p.mag_filter),
            GL_TEXTURE_WRAP_S => e(p.wrap_s),
            GL_TEXTURE_WRAP_T => e(p.wrap_t),
            GL_TEXTURE_BORDER_COLOR => (p.border_color.to_vec(), true),
            GL_TEXTURE_PRIORITY => (vec![p.priority], false),
            GL_TEXTURE_RESIDENT => e(1),
            _ => return bad_enum("texture parameter", pname),
        })
    }

    /// glGetTexLevelParameter*.
    pub fn get_tex_level_parameter(
        &self,
        target: GLenum,
        level: i32,
        pname: GLenum,
    ) -> GlResult<i32> {
        self.outside_begin_end()?;
        let Some((dim, proxy)) = Dim::from_target(target) else {
            return bad_enum("texture target", target);
        };
        let level = check_level(level)?;
        let object = if proxy {
            &self.textures.proxies[dim as usize]
        } else {
            self.bound_texture(dim)
        };
        let image = object.level(level);
        let bits = |k: usize| image.map_or(0, |i| i32::from(i.format.bits[k]));
        Ok(match pname {
            GL_TEXTURE_WIDTH => image.map_or(0, |i| i.width as i32),
            GL_TEXTURE_HEIGHT => image.map_or(0, |i| i.height as i32),
            GL_TEXTURE_BORDER => image.map_or(0, |i| i32::from(i.border)),
            // Mesa answers GL_RGBA for a level without an image (the spec: 1).
            GL_TEXTURE_INTERNAL_FORMAT => {
                image.map_or(GL_RGBA as i32, |i| i.internal_format as i32)
            }
            GL_TEXTURE_RED_SIZE => bits(0),
            GL_TEXTURE_GREEN_SIZE => bits(1),
            GL_TEXTURE_BLUE_SIZE => bits(2),
            GL_TEXTURE_ALPHA_SIZE => bits(3),
            GL_TEXTURE_LUMINANCE_SIZE => bits(4),
            GL_TEXTURE_INTENSITY_SIZE => bits(5),
            _ => return bad_enum("texture level parameter", pname),
        })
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

    /// glTexEnv*: `values` holds GL_TEXTURE_ENV_COLOR's 4 values or the mode.
    pub fn tex_env(&mut self, target: GLenum, pname: GLenum, values: &[f32]) -> GlResult {
        self.outside_begin_end()?;
        if target != GL_TEXTURE_ENV {
            return bad_enum("texture environment target", target);
        }
        let Some(&v) = values.first() else {
            return Err(invalid_value("no value"));
        };
        match pname {
            GL_TEXTURE_ENV_MODE => match v as GLenum {
                mode @ (GL_MODULATE | GL_DECAL | GL_BLEND | GL_REPLACE | GL_ADD) => {
                    self.unit_mut().env_mode = mode
                }
                other => return bad_enum("texture environment mode", other),
            },
            GL_TEXTURE_ENV_COLOR if values.len() >= 4 => {
                self.unit_mut().env_color =
                    [values[0], values[1], values[2], values[3]].map(|c| c.clamp(0.0, 1.0))
            }
            _ => return bad_enum("texture environment parameter", pname),
        }
        Ok(())
    }

    /// glGetTexEnv*: the values and whether they are a colour.
    pub fn get_tex_env(&self, target: GLenum, pname: GLenum) -> GlResult<(Vec<f32>, bool)> {
        self.outside_begin_end()?;
        if target != GL_TEXTURE_ENV {
            return bad_enum("texture environment target", target);
        }
        Ok(match pname {
            GL_TEXTURE_ENV_MODE => (vec![self.unit().env_mode as f32], false),
            GL_TEXTURE_ENV_COLOR => (self.unit().env_color.to_vec(), true),
            _ => return bad_enum("texture environment parameter", pname),
        })
    }

    /// glTexGen*: `values` holds the mode or the plane's 4 values.
    pub fn tex_gen(&mut self, coord: GLenum, pname: GLenum, values: &[f64]) -> GlResult {
        self.outside_begin_end()?;
        let index = gen_index(coord)?;
        let Some(&v) = values.first() else {
            return Err(invalid_value("no value"));
        };
        match pname {
            GL_TEXTURE_GEN_MODE => match v as GLenum {
                GL_SPHERE_MAP if index >= 2 => {
                    return bad_enum("texture generation mode for R and Q", GL_SPHERE_MAP)
                }
                mode @ (GL_OBJECT_LINEAR | GL_EYE_LINEAR | GL_SPHERE_MAP) => {
                    self.unit_mut().gen[index].mode = mode
                }
                other => return bad_enum("texture generation mode", other),
            },
            GL_OBJECT_PLANE if values.len() >= 4 => {
                self.unit_mut().gen[index].object_plane =
                    [values[0], values[1], values[2], values[3]]
            }
            GL_EYE_PLANE if values.len() >= 4 => {
                let plane = self.eye_plane([values[0], values[1], values[2], values[3]]);
                self.unit_mut().gen[index].eye_plane = plane;
            }
            _ => return bad_enum("texture generation parameter", pname),
        }
        Ok(())
    }

    /// glGetTexGen*: the values (the mode as a number, or a plane).
    pub fn get_tex_gen(&self, coord: GLenum, pname: GLenum) -> GlResult<Vec<f64>> {
        self.outside_begin_end()?;
        let index = gen_index(coord)?;
        let g = &self.unit().gen[index];
        Ok(match pname {
            GL_TEXTURE_GEN_MODE => vec![f64::from(g.mode)],
            GL_OBJECT_PLANE => g.object_plane.to_vec(),
            GL_EYE_PLANE => g.eye_plane.to_vec(),
            _ => return bad_enum("texture generation parameter", pname),
        })
    }

    /// The parameters of the objects bound on the active unit (glPushAttrib).
    pub fn bound_texture_params(&self) -> [TexParams; 2] {
        [Dim::One, Dim::Two].map(|d| self.bound_texture(d).params)
    }

    /// glPopAttrib(GL_TEXTURE_BIT): bindings back, then the saved parameters into the
    /// objects bound again (if they still exist).
    pub fn restore_texture_state(&mut self, saved: &TextureState) {
        self.state.texture = TextureState {
            units: saved.units.map(|u| TextureUnit {
                saved_params: None,
                ..u
            }),
            active: saved.active,
        };
        for (unit, saved_unit) in saved.units.iter().enumerate() {
            for dim in [Dim::One, Dim::Two] {
                let name = saved_unit.bound[dim as usize];
                match self.textures.get_mut(name, dim) {
                    Some(object) => {
                        if let Some(params) = saved_unit.saved_params {
                            object.params = params[dim as usize];
                        }
                    }
                    // Deleted since the push: the default object is bound instead.
                    None => self.state.texture.units[unit].bound[dim as usize] = 0,
                }
            }
        }
    }

    /// The texture the active unit samples, per the enables (2D wins over 1D), when it is
    /// complete; None turns texturing off for the unit, as the spec says.
    pub fn enabled_texture(&self) -> Option<(Dim, &TextureObject)> {
        let caps = &self.state.caps;
        let dim = if caps.on(GL_TEXTURE_2D) {
            Dim::Two
        } else if caps.on(GL_TEXTURE_1D) {
            Dim::One
        } else {
            return None;
        };
        Some((dim, self.bound_texture(dim)))
    }

    /// The active unit's texturing for a draw: None when no texture is enabled or the
    /// enabled one is incomplete.
    pub fn texturing(&self) -> Option<crate::fragment::texture::Texturing> {
        let (dim, object) = self.enabled_texture()?;
        let levels = object.complete_levels()?;
        let unit = self.unit();
        let env = crate::fragment::texture::Env {
            mode: unit.env_mode,
            color: unit.env_color,
        };
        crate::fragment::texture::Texturing::new(
            dim,
            levels,
            &object.params,
            env,
            self.renderer.layout().height,
        )
    }

    /// The texture the active unit's binding of `dim` names (for queries).
    pub fn texture_binding(&self, dim: Dim) -> u32 {
        self.unit().bound[dim as usize]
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

/// The texgen coordinate GL_S, GL_T, GL_R or GL_Q as an index 0–3.
fn gen_index(coord: GLenum) -> GlResult<usize> {
    Ok(match coord {
        GL_S => 0,
        GL_T => 1,
        GL_R => 2,
        GL_Q => 3,
        _ => return bad_enum("texture coordinate", coord),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::Visual;

    fn rgba_image(w: i32, h: i32, data: &[u8]) -> ClientImage<'_> {
        ClientImage {
            width: w,
            height: h,
            format: GL_RGBA,
            ty: GL_UNSIGNED_BYTE,
            store: PixelStore {
                alignment: 1,
                ..PixelStore::default()
            },
            data: Some(data),
        }
    }

    #[test]
    fn image_levels_and_completeness() {
        let mut c = Context::new(Visual::default());
        let px = [255u8; 16];
        c.tex_image(
            Dim::Two,
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            0,
            &rgba_image(2, 2, &px),
        )
        .unwrap();
        let t = c.bound_texture(Dim::Two);
        assert!(
            t.complete_levels().is_none(),
            "default min filter wants mipmaps"
        );
        c.tex_image(
            Dim::Two,
            GL_TEXTURE_2D,
            1,
            GL_RGBA as i32,
            0,
            &rgba_image(1, 1, &px),
        )
        .unwrap();
        assert_eq!(
            c.bound_texture(Dim::Two).complete_levels().unwrap().len(),
            2
        );
        assert_eq!(
            c.get_tex_level_parameter(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH)
                .unwrap(),
            1
        );
    }

    #[test]
    fn mipmaps_of_another_internal_format_are_incomplete() {
        let mut c = Context::new(Visual::default());
        let px = [255u8; 16];
        let image = rgba_image(2, 2, &px);
        c.tex_image(Dim::Two, GL_TEXTURE_2D, 0, GL_RGBA as i32, 0, &image)
            .unwrap();
        let one = rgba_image(1, 1, &px);
        c.tex_image(Dim::Two, GL_TEXTURE_2D, 1, GL_RGBA8 as i32, 0, &one)
            .unwrap();
        assert!(c.bound_texture(Dim::Two).complete_levels().is_none());
        c.enable(GL_TEXTURE_2D, true).unwrap();
        assert!(c.texturing().is_none(), "incomplete: texturing is off");
        c.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &[GL_LINEAR as f32])
            .unwrap();
        assert!(c.texturing().is_some(), "no mipmaps needed");
    }

    #[test]
    fn bind_checks_the_target_and_delete_unbinds() {
        let mut c = Context::new(Visual::default());
        let names = c.gen_textures(2).unwrap();
        assert!(!c.is_texture(names[0]).unwrap());
        c.bind_texture(GL_TEXTURE_2D, names[0]).unwrap();
        assert!(c.is_texture(names[0]).unwrap());
        assert_eq!(
            c.bind_texture(GL_TEXTURE_1D, names[0]).unwrap_err().code,
            GL_INVALID_OPERATION
        );
        c.delete_textures(&names).unwrap();
        assert_eq!(c.texture_binding(Dim::Two), 0);
    }

    #[test]
    fn sized_formats_quantise_like_mesa() {
        let f = InternalFormat::from_gl(GL_RGB5).unwrap();
        // 200 → round(200·31/255) = 24 → 24 << 3 | 24 >> 2 = 198.
        assert_eq!(f.texel([200, 0, 255, 7]), [198, 0, 255, 255]);
        let l = InternalFormat::from_gl(GL_LUMINANCE).unwrap();
        assert_eq!(l.texel([10, 20, 30, 40]), [10, 10, 10, 255]);
    }
}
