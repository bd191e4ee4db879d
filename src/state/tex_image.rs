//! Texture images (GL 1.1 §3.8.1–3.8.3): glTexImage, glTexSubImage, glCopyTexImage,
//! glCopyTexSubImage and glGetTexImage, the checks of their sizes and levels, and the
//! client images they unpack. How each internal format is stored follows Mesa (see
//! `state::texture`).

use super::readback::pack_error;
use super::texture::{
    TextureObject, MAX_3D_TEXTURE_SIZE, MAX_CUBE_MAP_TEXTURE_SIZE, MAX_LEVELS, MAX_TEXTURE_SIZE,
};
use super::{bad_enum, invalid_operation, invalid_value, Context, GlError, GlResult};
use crate::enums::*;
use crate::memory;
use crate::pixels::format::Basic;
use crate::pixels::transfer::PixelTransfer;
use crate::pixels::unpack::{mesa_depth_float, Image};
use crate::pixels::PixelStore;
use crate::texture::{
    sample_depth, store_depth, Base, Compression, Dim, InternalFormat, TexImage, TexParams, FACES,
    MAX_RECTANGLE_TEXTURE_SIZE,
};
use crate::types::GLenum;
use std::sync::Arc;

/// Floor of log2 of n > 0.
fn log2(n: usize) -> usize {
    (usize::BITS - 1 - n.leading_zeros()) as usize
}

/// Checks an image size with `border` against the limits of `level`: INVALID_VALUE
/// (the caller turns it into an empty proxy for proxy targets).
pub(super) fn check_size(
    dim: Dim,
    level: i32,
    (width, height, depth): Size,
    border: i32,
) -> GlResult {
    check_border_and_signs(dim, (width, height, depth), border)?;
    let max = match dim {
        Dim::Three => MAX_3D_TEXTURE_SIZE,
        Dim::Cube => MAX_CUBE_MAP_TEXTURE_SIZE,
        Dim::Rect => MAX_RECTANGLE_TEXTURE_SIZE,
        _ => MAX_TEXTURE_SIZE,
    } >> level;
    let ok = |n: i32| n >= 2 * border && n - 2 * border <= max;
    let sides = match dim {
        Dim::One => 1,
        Dim::Two | Dim::Cube | Dim::Rect => 2,
        Dim::Three => 3,
    };
    if dim == Dim::Cube && width != height {
        return Err(invalid_value(format!(
            "a cube map face of {width}x{height} is not square"
        )));
    }
    let fits = [width, height, depth].iter().take(sides).all(|&n| ok(n));
    if !fits {
        return Err(invalid_value(format!(
            "size {width}x{height}x{depth} with border {border} is outside 0..={max} at level {level}"
        )));
    }
    Ok(())
}

/// The most memory one texture may take on llvmpipe (`LP_MAX_TEXTURE_SIZE`, 2 GiB).
const LLVMPIPE_MAX_TEXTURE_BYTES: u64 = 2 << 30;

/// Whether Mesa on llvmpipe has room for an image of `size` (border included) at a
/// level of a texture of `dim` in `format`: its `st_TestProxyTexImage`, which lays out
/// the image's mipmap chain as `llvmpipe_texture_layout` would (a rectangle's one
/// level; the proxy object's default minifying filter asks for every level below the
/// image) and compares its bytes with `LLVMPIPE_MAX_TEXTURE_BYTES`. Uncompressed rows
/// are padded to 4 texels and 64 bytes and 2D images to 4 rows, each level to 64
/// bytes; a texel takes the bytes of Mesa's format for `format` (its bits rounded up to
/// 1, 2, 4 or 8 bytes). Too large is GL_OUT_OF_MEMORY, or an empty proxy image.
pub(super) fn check_memory(
    dim: Dim,
    format: &InternalFormat,
    (width, height, depth): Size,
) -> GlResult {
    let (w, h, d) = (width as u64, height as u64, depth as u64);
    if w == 0 || h == 0 || d == 0 {
        return Ok(());
    }
    let (h, d) = match dim {
        Dim::One => (1, 1),
        Dim::Two | Dim::Rect | Dim::Cube => (h, 1),
        Dim::Three => (h, d),
    };
    let levels = if dim.is_rect() {
        1
    } else {
        log2(w.max(h).max(d) as usize) as u32 + 1
    };
    let texel_bytes = match format.compression {
        Some(_) => 0,
        None => {
            let bits: u32 = format.bits.iter().map(|&b| b as u32).sum::<u32>()
                + u32::from(format.depth.min(32))
                + format.stencil as u32;
            (bits.div_ceil(8)).next_power_of_two() as u64
        }
    };
    let align = |n: u64, to: u64| n.div_ceil(to) * to;
    let mut total = 0u64;
    for level in 0..levels {
        let (lw, lh, ld) = (
            (w >> level).max(1),
            (h >> level).max(1),
            (d >> level).max(1),
        );
        let image = match format.compression {
            Some(c) => lw.div_ceil(4) * lh.div_ceil(4) * c.block_bytes() as u64,
            None => {
                let rows = if dim == Dim::One { lh } else { align(lh, 4) };
                align(align(lw, 4) * texel_bytes, 64) * rows
            }
        };
        // A 3D level's slices, a cube map's six faces.
        let slices = if dim == Dim::Cube { 6 } else { ld };
        total += align(image * slices, 64);
    }
    if total > LLVMPIPE_MAX_TEXTURE_BYTES {
        return Err(GlError::new(
            GL_OUT_OF_MEMORY,
            format!(
                "a {width}x{height}x{depth} image and its mipmaps take {total} bytes, more than llvmpipe's 2 GiB for a texture"
            ),
        ));
    }
    Ok(())
}

/// The errors an image's size gives even for a proxy target (Mesa's
/// texture_error_check): a border other than 0 or 1 (a rectangle's other than 0), a
/// negative side. A size that is only too large empties a proxy image instead.
fn check_border_and_signs(dim: Dim, (width, height, depth): Size, border: i32) -> GlResult {
    if border != 0 && (border != 1 || dim.is_rect()) {
        return Err(invalid_value(format!(
            "border {border} is not 0 or 1 (0 for a rectangle)"
        )));
    }
    if width < 0 || height < 0 || depth < 0 {
        return Err(invalid_value(format!(
            "size {width}x{height}x{depth} has a negative side"
        )));
    }
    Ok(())
}

/// An image's width, height and depth as the program gives them.
pub(super) type Size = (i32, i32, i32);

/// A level of a texture of `dim`: 0 to 14, a rectangle's 0 only (Mesa's
/// `_mesa_max_texture_levels`); INVALID_VALUE otherwise.
pub(super) fn check_level(dim: Dim, level: i32) -> GlResult<usize> {
    let levels = if dim.is_rect() { 1 } else { MAX_LEVELS as i32 };
    if !(0..levels).contains(&level) {
        return Err(invalid_value(format!(
            "level {level} is outside 0..{levels}"
        )));
    }
    Ok(level as usize)
}

/// An image's texels, bottom row first: RGBA, or a depth image's values as stored
/// (with a depth-stencil image's stencil indices).
pub enum Texels {
    Color(Vec<[u8; 4]>),
    Depth(Vec<u32>),
    DepthStencil(Vec<u32>, Vec<u8>),
}

/// An image read back by glGetTexImage.
pub struct ImageData {
    /// Width, height and depth.
    pub size: (usize, usize, usize),
    /// RGBA as the base format reads, or the depth values.
    pub texels: Texels,
    /// The bits of each depth value (0 for colour).
    pub depth_bits: u8,
}

/// Depth values as stored, and the stencil indices of a GL_DEPTH_STENCIL image.
type DepthTexels = (Vec<u32>, Option<Vec<u8>>);

/// A client image for glTexImage / glTexSubImage: size, format, type, layout and bytes.
pub struct ClientImage<'a> {
    pub width: i32,
    pub height: i32,
    /// 1 for 1D and 2D images.
    pub depth: i32,
    /// A 3D image: its slices lie in memory as the pixel store's image height and skip
    /// say.
    pub three_d: bool,
    pub format: GLenum,
    pub ty: GLenum,
    pub store: PixelStore,
    pub data: Option<&'a [u8]>,
}

impl ClientImage<'_> {
    /// The depth values of a GL_DEPTH_COMPONENT or GL_DEPTH_STENCIL image (1D or 2D,
    /// row by row from the bottom; None for a NULL image) as a depth texture of `bits`
    /// bits stores them, which is Mesa's `_mesa_texstore`: [`stored_depth`] of each; and
    /// a GL_DEPTH_STENCIL image's stencil indices (through the index shift, offset and
    /// map, as `_mesa_unpack_stencil_span`).
    fn depth_texels(&self, transfer: &PixelTransfer, bits: u8) -> GlResult<Option<DepthTexels>> {
        let (w, h) = (self.width.max(0) as usize, self.height.max(0) as usize);
        let Some(data) = self.data else {
            crate::pixels::unpack::parse(self.format, self.ty).map_err(pack_error)?;
            return Ok(None);
        };
        let image =
            Image::new(w, h, self.format, self.ty, &self.store, data).map_err(pack_error)?;
        let mut depth = memory::with_capacity(w * h)?;
        let mut raw = vec![0u32; w];
        if self.format == GL_DEPTH_STENCIL {
            let mut stencil = memory::with_capacity(w * h)?;
            let (mut floats, mut indices) = (vec![0.0; w], vec![0u8; w]);
            for row in 0..h {
                if image.depth_stencil_row(row, &mut raw) {
                    depth.extend(raw.iter().map(|&v| stored_depth_24_8(v, bits, transfer)));
                    stencil.extend(raw.iter().map(|&v| v as u8));
                } else {
                    // GL_FLOAT_32_UNSIGNED_INT_24_8_REV: the float scaled, biased and
                    // clamped (`_mesa_unpack_depth_span`).
                    image.depth_row(row, &mut floats);
                    image.index_row(row, &mut indices);
                    if !transfer.depth_is_identity() {
                        transfer.depth(&mut floats);
                    }
                    depth.extend(floats.iter().map(|&d| store_depth(d, bits)));
                    stencil.extend_from_slice(&indices);
                }
            }
            if !transfer.index_is_identity(true) {
                transfer.stencil(&mut stencil);
            }
            return Ok(Some((depth, Some(stencil))));
        }
        for row in 0..h {
            let Some(ty) = image.depth_row_raw(row, &mut raw) else {
                return Err(invalid_operation("depth images take no packed types"));
            };
            depth.extend(raw.iter().map(|&v| stored_depth(ty, v, bits, transfer)));
        }
        Ok(Some((depth, None)))
    }

    /// The RGBA bytes of the image, row by row from the bottom (None for a NULL image),
    /// after the pixel transfer operations (GL 1.5 §3.8.1): colour indices through the
    /// index shift and offset and the I→RGBA maps, colours through scale, bias and (with
    /// GL_MAP_COLOR) the colour maps.
    fn rgba8(&self, transfer: &PixelTransfer) -> GlResult<Option<Vec<[u8; 4]>>> {
        if !self.three_d {
            return self.slice_rgba8(transfer, self.data);
        }
        let (w, h, d) = (
            self.width.max(0) as usize,
            self.height.max(0) as usize,
            self.depth.max(0) as usize,
        );
        let Some(data) = self.data else {
            return self.slice_rgba8(transfer, None);
        };
        let (stride, skip) =
            crate::pixels::unpack::slice_offsets(w, h, self.format, self.ty, &self.store)
                .map_err(pack_error)?;
        let mut out = memory::with_capacity(w * h * d)?;
        for k in 0..d {
            let start = skip + k * stride;
            let slice = data.get(start..).unwrap_or(&[]);
            if let Some(texels) = self.slice_rgba8(transfer, Some(slice))? {
                out.extend_from_slice(&texels);
            }
        }
        Ok(Some(out))
    }

    /// [`Self::rgba8`] of one 2D image (a slice) at `data`.
    fn slice_rgba8(
        &self,
        transfer: &PixelTransfer,
        data: Option<&[u8]>,
    ) -> GlResult<Option<Vec<[u8; 4]>>> {
        let (w, h) = (self.width.max(0) as usize, self.height.max(0) as usize);
        // Depth and stencil images are no colour.
        if matches!(
            self.format,
            GL_STENCIL_INDEX | GL_DEPTH_COMPONENT | GL_DEPTH_STENCIL
        ) {
            crate::pixels::unpack::parse(self.format, self.ty).map_err(pack_error)?;
            return Err(invalid_operation(
                "colour-index, stencil and depth images do not make colour textures",
            ));
        }
        let Some(data) = data else {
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
    /// glTexImage1D / 2D / 3D (`dims` says which was called).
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
        let Some((dim, proxy, face)) = Dim::for_command(dims, target) else {
            return bad_enum("texture target", target);
        };
        let level = check_level(dim, level)?;
        let slot = TextureObject::slot(face, level);
        let Some(format) = InternalFormat::from_gl(internal_format as GLenum) else {
            return Err(invalid_value(format!(
                "internal format 0x{internal_format:04X} is not accepted"
            )));
        };
        let format = compressible(dim, internal_format as GLenum, format)?;
        if format.compression.is_some() && border != 0 {
            return Err(invalid_operation("compressed images have no border"));
        }
        // The sides a lower-dimensional image does not have are one texel and its border.
        let unused = 1 + 2 * border;
        let height = if dim == Dim::One {
            unused
        } else {
            image.height
        };
        let depth = if dim == Dim::Three {
            image.depth
        } else {
            unused
        };
        let size = (image.width, height, depth);
        check_border_and_signs(dim, size, border)?;
        check_depth(dim, &format, image.format, image.ty)?;
        let sized = check_size(dim, level as i32, size, border)
            .and_then(|_| check_memory(dim, &format, size));
        if proxy {
            crate::pixels::unpack::parse(image.format, image.ty).map_err(pack_error)?;
            let object = self.bound_texture_mut(dim, true);
            let given = |n: i32, used: bool| if used { n as usize } else { 1 };
            set_level(
                object,
                slot,
                // Mesa keeps a proxy's size and border as given.
                sized.is_ok().then(|| TexImage {
                    width: image.width as usize,
                    height: given(height, dim != Dim::One),
                    depth: given(depth, dim == Dim::Three),
                    internal_format: internal_format as GLenum,
                    format,
                    texels: Arc::new(Vec::new()),
                    border: border as u8,
                    blocks: None,
                    depth_values: None,
                    stencil_values: None,
                }),
            );
            return Ok(());
        }
        sized?;
        let full = ClientImage {
            height: if dim == Dim::One { 1 } else { height },
            depth: if dim == Dim::Three { depth } else { 1 },
            ..*image
        };
        let b = border as usize;
        let (w, h, d) = (
            image.width as usize,
            full.height as usize,
            full.depth as usize,
        );
        // A 1D image's border is on its two ends only, a 2D image's around it.
        let (bh, bd) = (
            if dim == Dim::One { 0 } else { b },
            if dim == Dim::Three { b } else { 0 },
        );
        let (iw, ih, id) = (w - 2 * b, h - 2 * bh, d - 2 * bd);
        // The texel at (i, j, k) inside the border.
        let inside = |i: usize, j: usize, k: usize| ((k + bd) * h + j + bh) * w + i + b;
        let texels = if format.is_depth() {
            let z = full.depth_texels(&self.state.pixel_transfer, format.depth)?;
            let depth = stripped((iw, ih, id), inside, |at| {
                z.as_ref().map_or(0, |(z, _)| z[at])
            })?;
            if format.has_stencil() {
                // Depth data leaves the stencil as a fresh image has it: 0.
                let s = z.as_ref().and_then(|(_, s)| s.as_ref());
                let stencil = stripped((iw, ih, id), inside, |at| s.map_or(0, |s| s[at]))?;
                Texels::DepthStencil(depth, stencil)
            } else {
                Texels::Depth(depth)
            }
        } else {
            match full.rgba8(&self.state.pixel_transfer)? {
                Some(rgba) => {
                    Texels::Color(stripped((iw, ih, id), inside, |at| format.texel(rgba[at]))?)
                }
                // A NULL image's texels are all the same.
                None => Texels::Color(memory::filled(iw * ih * id, format.texel([0; 4]))?),
            }
        };
        self.store_image(
            dim,
            slot,
            (internal_format as GLenum, format),
            (iw, ih, id),
            texels,
        )
    }

    /// Puts an image of `size` texels (its border stripped) at `level` (a
    /// [`TextureObject::slot`]) of the texture bound to `dim`'s target; `formats`: the
    /// internal format as given and as stored. A compressed format's image is encoded,
    /// and its texels are the blocks decoded.
    fn store_image(
        &mut self,
        dim: Dim,
        level: usize,
        (internal_format, format): (GLenum, InternalFormat),
        (width, height, depth): (usize, usize, usize),
        texels: Texels,
    ) -> GlResult {
        let mut stencil_values = None;
        let (texels, blocks, depth_values) = match (texels, format.compression) {
            (Texels::Depth(z), _) => (Vec::new(), None, Some(Arc::new(z))),
            (Texels::DepthStencil(z, s), _) => {
                stencil_values = Some(Arc::new(s));
                (Vec::new(), None, Some(Arc::new(z)))
            }
            (Texels::Color(texels), Some(c)) => {
                let blocks = encode(c, &texels, (width, height, depth))?;
                (
                    decode(c, &blocks, (width, height, depth))?,
                    Some(Arc::new(blocks)),
                    None,
                )
            }
            (Texels::Color(texels), None) => (texels, None, None),
        };
        let image = TexImage {
            width,
            height,
            depth,
            internal_format,
            format,
            texels: Arc::new(texels),
            border: 0,
            blocks,
            depth_values,
            stencil_values,
        };
        set_level(self.bound_texture_mut(dim, false), level, Some(image));
        self.base_level_changed(dim, level)
    }

    /// After a change to `level` of the texture bound to `dim`: when it is the base
    /// level and GL_GENERATE_MIPMAP is on, the levels after it up to the chain's last
    /// (or GL_TEXTURE_MAX_LEVEL) are computed from it, each from the one before, as
    /// llvmpipe's mipmap blit does: every texel a bilinear sample (8-bit, as the
    /// sampler filters) of the level before at its centre, edges clamped, stored as
    /// [`generated_texel`] says. Compressed images are left as they are.
    fn base_level_changed(&mut self, dim: Dim, slot: usize) -> GlResult {
        let params = self.bound_texture(dim).params;
        let (face, level) = TextureObject::face_level(slot);
        if !params.generate_mipmap || usize::try_from(params.base_level) != Ok(level) {
            return Ok(());
        }
        self.generate_levels(dim, face)
    }

    /// glGenerateMipmap (ARB_framebuffer_object, GL 3.0): the levels after the base
    /// level of the texture bound to `target`, as GL_GENERATE_MIPMAP computes them
    /// (each face of a cube map); nothing without a base image. A compressed image's
    /// levels are computed from its decoded texels and compressed again, as Mesa does.
    pub fn generate_mipmap(&mut self, target: GLenum) -> GlResult {
        self.outside_begin_end()?;
        // A rectangle has no mipmaps (Mesa: not a target glGenerateMipmap takes).
        let Some(dim) = Dim::from_bind_target(target).filter(|d| !d.is_rect()) else {
            return bad_enum("mipmap target", target);
        };
        let object = self.bound_texture(dim);
        let Ok(base) = usize::try_from(object.params.base_level) else {
            return Ok(());
        };
        let faces = if dim == Dim::Cube { FACES } else { 1 };
        let base_image = object.level(TextureObject::slot(0, base));
        if base_image.is_some_and(|i| i.format.has_stencil()) {
            // Mesa's `_mesa_generate_mipmap`: no depth-stencil formats.
            return Err(invalid_operation(
                "depth-stencil textures have no generated mipmaps",
            ));
        }
        if dim == Dim::Cube {
            // GL 3.0 §3.9.7: a cube map's faces must be cube complete.
            let size = |f: usize| {
                object
                    .level(TextureObject::slot(f, base))
                    .map(|i| (i.width, i.height, i.internal_format))
            };
            if size(0).is_none() || (1..FACES).any(|f| size(f) != size(0)) {
                return Err(invalid_operation("the cube map is not cube complete"));
            }
        }
        // Attached images come home first, and go back even when a level does not fit.
        self.with_textures_home(|c| (0..faces).try_for_each(|face| c.generate_levels(dim, face)))
    }

    /// The levels after the base level of `face` of the texture bound to `dim`,
    /// computed from it (see [`Context::base_level_changed`]).
    fn generate_levels(&mut self, dim: Dim, face: usize) -> GlResult {
        if dim.is_rect() {
            // One level only: GL_GENERATE_MIPMAP computes nothing (Mesa's
            // `st_generate_mipmap` finds no level after the base).
            return Ok(());
        }
        let object = self.bound_texture(dim);
        let params = object.params;
        let Ok(level) = usize::try_from(params.base_level) else {
            return Ok(());
        };
        let Some(mut previous) = object.level(TextureObject::slot(face, level)).cloned() else {
            return Ok(());
        };
        if previous.border != 0 {
            return Ok(());
        }
        let sampling = TexParams {
            min_filter: GL_LINEAR,
            mag_filter: GL_LINEAR,
            wrap_s: GL_CLAMP_TO_EDGE,
            wrap_t: GL_CLAMP_TO_EDGE,
            wrap_r: GL_CLAMP_TO_EDGE,
            ..TexParams::default()
        };
        let env = crate::fragment::texture::Env {
            mode: GL_REPLACE,
            color: [0.0; 4],
            lod_bias: 0.0,
            combine: None,
        };
        let last =
            usize::try_from(params.max_level).map_or(MAX_LEVELS - 1, |m| m.min(MAX_LEVELS - 1));
        // Each face of a cube map is sampled as the 2D image it is.
        let sampled = if dim == Dim::Cube { Dim::Two } else { dim };
        let mut at = level;
        while (previous.width > 1 || previous.height > 1 || previous.depth > 1) && at < last {
            at += 1;
            let halve = |n: usize, used: bool| if used { (n / 2).max(1) } else { n };
            let (w, h, d) = (
                halve(previous.width, true),
                halve(previous.height, dim != Dim::One),
                halve(previous.depth, dim == Dim::Three),
            );
            let Some(sampler) = crate::fragment::texture::Texturing::new(
                0,
                sampled,
                vec![vec![previous.clone()]],
                &sampling,
                env,
                crate::framebuffer::YAxis::window(1),
            ) else {
                return Ok(());
            };
            let centre = |i: usize, n: usize| (i as f32 + 0.5) / n as f32;
            let sample = |i, j, k| sampler.sample([centre(i, w), centre(j, h), centre(k, d)], None);
            let format = previous.format;
            // A depth level: the filtered depth (the luminance of the default depth
            // mode) as the blit writes it.
            let (texels, depth_values) = if format.is_depth() {
                let z = collect_box((w, h, d), |i, j, k| {
                    blitted_depth(sample(i, j, k)[0], format.depth)
                })?;
                (Vec::new(), Some(Arc::new(z)))
            } else {
                let texels = collect_box((w, h, d), |i, j, k| {
                    let rgba = sample(i, j, k).map(|c| (c * 255.0).round() as u8);
                    generated_texel(&format, rgba)
                })?;
                (texels, None)
            };
            let (texels, blocks) = match format.compression {
                Some(c) => {
                    let blocks = encode(c, &texels, (w, h, d))?;
                    (decode(c, &blocks, (w, h, d))?, Some(Arc::new(blocks)))
                }
                None => (texels, None),
            };
            // A depth-stencil level's stencil: the nearest index of the level before
            // (the lower left of each 2×2 block), as a nearest blit copies stencil.
            let stencil_values = match previous.stencil_values.as_ref() {
                Some(s) => {
                    let (pw, ph) = (previous.width, previous.height);
                    let from = |i: usize, n: usize, pn: usize| (i * pn / n).min(pn - 1);
                    let nearest = collect_box((w, h, d), |i, j, k| {
                        let (x, y) = (from(i, w, pw), from(j, h, ph));
                        s[(k * ph + y) * pw + x]
                    })?;
                    Some(Arc::new(nearest))
                }
                None => None,
            };
            let image = TexImage {
                width: w,
                height: h,
                depth: d,
                texels: Arc::new(texels),
                blocks,
                depth_values,
                stencil_values,
                ..previous
            };
            let at_slot = TextureObject::slot(face, at);
            set_level(
                self.bound_texture_mut(dim, false),
                at_slot,
                Some(image.clone()),
            );
            previous = image;
        }
        Ok(())
    }

    /// The target's texture and the [`TextureObject::slot`] of the image at `level`
    /// for a sub-image update.
    fn sub_image_target(&self, dims: Dim, target: GLenum, level: i32) -> GlResult<(Dim, usize)> {
        let Some((dim, false, face)) = Dim::for_command(dims, target) else {
            return bad_enum("texture target", target);
        };
        let level = check_level(dim, level)?;
        let slot = TextureObject::slot(face, level);
        if self.bound_texture(dim).level(slot).is_none() {
            return Err(invalid_operation(format!("level {level} has no image")));
        }
        Ok((dim, slot))
    }

    /// Checks that the box at `offset` of `size` lies inside `level` of the bound texture
    /// (before any image is read or allocated).
    pub(super) fn check_sub_box(
        &self,
        dim: Dim,
        level: usize,
        offset: Size,
        size: Size,
    ) -> GlResult {
        let image = self
            .bound_texture(dim)
            .level(level)
            .expect("checked by the caller");
        let sides = [image.width, image.height, image.depth].map(|n| n as i64);
        let offset = [offset.0, offset.1, offset.2].map(i64::from);
        let size = [size.0, size.1, size.2].map(i64::from);
        let inside =
            (0..3).all(|k| size[k] >= 0 && offset[k] >= 0 && offset[k] + size[k] <= sides[k]);
        if !inside {
            return Err(invalid_value(format!(
                "box at {offset:?} of {size:?} is outside the {sides:?} image"
            )));
        }
        // A compressed image is written in whole blocks: the box starts on a block
        // and ends on one or at the image's edge (Mesa; the depth is not blocked).
        if image.format.compression.is_some() {
            let aligned = (0..2).all(|k| {
                offset[k] % 4 == 0 && (size[k] % 4 == 0 || offset[k] + size[k] == sides[k])
            });
            if !aligned {
                return Err(invalid_operation(format!(
                    "box at {offset:?} of {size:?} is not aligned to 4x4 blocks"
                )));
            }
        }
        Ok(())
    }

    /// Writes `rgba` (w×h×d, bottom row first) at `offset` of `level` of the bound
    /// texture; the box was checked by [`Self::check_sub_box`].
    fn write_sub_image(
        &mut self,
        dim: Dim,
        level: usize,
        (x, y, z): Size,
        (w, h, d): Size,
        texels: Option<Texels>,
    ) -> GlResult {
        let object = self.bound_texture_mut(dim, false);
        let image = object.levels[level]
            .as_mut()
            .expect("checked by the caller");
        let (iw, ih) = (image.width, image.height);
        let at = |i: usize, j: usize, k: usize| {
            let [x, y, z] = [x, y, z].map(|n| n as usize);
            ((z + k) * ih + y + j) * iw + x + i
        };
        let [w, h, d] = [w, h, d].map(|n| n as usize);
        let rgba = match texels {
            None => return Ok(()),
            Some(Texels::Color(rgba)) => rgba,
            Some(Texels::Depth(z)) => {
                if let Some(values) = image.depth_values.as_mut() {
                    write_box(values, (w, h, d), at, &z, |z| z)?;
                }
                return Ok(());
            }
            Some(Texels::DepthStencil(z, s)) => {
                if let Some(values) = image.depth_values.as_mut() {
                    write_box(values, (w, h, d), at, &z, |z| z)?;
                }
                if let Some(values) = image.stencil_values.as_mut() {
                    write_box(values, (w, h, d), at, &s, |s| s)?;
                }
                return Ok(());
            }
        };
        let format = image.format;
        if let Some(c) = format.compression {
            let [x, y, z] = [x, y, z].map(|n| n as usize);
            let texels: Vec<[u8; 4]> = rgba.iter().map(|&t| format.texel(t)).collect();
            let blocks = encode(c, &texels, (w, h, d))?;
            return write_blocks(image, c, (x, y, z), (w, h, d), &blocks);
        }
        write_box(&mut image.texels, (w, h, d), at, &rgba, |t| format.texel(t))
    }

    /// glTexSubImage1D / 2D / 3D.
    pub fn tex_sub_image(
        &mut self,
        dims: Dim,
        target: GLenum,
        level: i32,
        offset: Size,
        image: &ClientImage,
    ) -> GlResult {
        self.outside_begin_end()?;
        let (dim, level) = self.sub_image_target(dims, target, level)?;
        let height = if dims == Dim::One { 1 } else { image.height };
        let depth = if dims == Dim::Three { image.depth } else { 1 };
        let size = (image.width, height, depth);
        self.check_sub_box(dim, level, offset, size)?;
        let full = ClientImage {
            height,
            depth,
            ..*image
        };
        let format = self.image_format(dim, level);
        check_depth(dim, &format, image.format, image.ty)?;
        let texels = if format.is_depth() {
            let z = full.depth_texels(&self.state.pixel_transfer, format.depth)?;
            // Depth data keeps a depth-stencil image's stencil (`_mesa_texstore_z24_s8`).
            z.map(|(z, s)| match s {
                Some(s) if format.has_stencil() => Texels::DepthStencil(z, s),
                _ => Texels::Depth(z),
            })
        } else {
            (full.rgba8(&self.state.pixel_transfer)?).map(Texels::Color)
        };
        self.write_sub_image(dim, level, offset, size, texels)?;
        self.base_level_changed(dim, level)
    }

    /// The stored format of image `level` (a slot, checked) of the texture bound to `dim`.
    fn image_format(&self, dim: Dim, level: usize) -> InternalFormat {
        let image = self.bound_texture(dim).level(level);
        image.expect("checked by the caller").format
    }

    /// The read framebuffer's depth rectangle (x, y, w, h) as the values of a depth
    /// texture of `bits` bits, bottom row first (0 outside the framebuffer), with the
    /// stencil indices beside them when `with_stencil` (a depth-stencil texture's
    /// copy); GL_INVALID_OPERATION without a depth (or that stencil) buffer. Mesa 22.3 (measured): without depth scale and bias it
    /// blits, each value sampled as its float and written as a fragment's depth
    /// (rounded), so values of as many bits as the buffer's are copied unchanged; with
    /// them it copies in software (`fallback_copy_texsubimage`): the value widened to
    /// 32 bits by replication, `z·scale + bias·(2^32 − 1)` in double clamped and
    /// truncated, then its top `bits` bits.
    fn read_depth_rect(
        &mut self,
        (x, y, w, h): (i32, i32, usize, usize),
        bits: u8,
        with_stencil: bool,
    ) -> GlResult<Texels> {
        self.with_pixel_read_framebuffer("glCopyTexImage", |c| {
            let transfer = &c.state.pixel_transfer;
            let identity = transfer.depth_is_identity();
            let (scale, bias) = transfer.depth_scale_bias();
            let fb = c.renderer.framebuffer();
            let (width, height) = (fb.width, fb.height);
            let Some(buffer) = fb.depth.as_ref() else {
                return Err(invalid_operation("there is no depth buffer to copy from"));
            };
            let stencil = match (with_stencil, fb.stencil.as_ref()) {
                (false, _) => None,
                (true, Some(s)) => Some(s),
                (true, None) => {
                    return Err(invalid_operation(
                        "a depth-stencil texture copies a stencil buffer, and there is none",
                    ))
                }
            };
            let source_bits = buffer.bits as u8;
            let float = |bits: u8| bits == crate::texture::FLOAT_DEPTH;
            let convert = |z: u32| {
                if !identity {
                    let max = f64::from(u32::MAX);
                    // A float's 32 bits: clamped and scaled (`_mesa_unpack_uint_z_row`).
                    let z32 = match float(source_bits) {
                        true => (sample_depth(z, source_bits).clamp(0.0, 1.0) as f64 * max) as u32,
                        false => widen_depth(z, source_bits),
                    };
                    let d =
                        (f64::from(z32) * f64::from(scale) + f64::from(bias) * max).clamp(0.0, max);
                    match float(bits) {
                        true => store_depth((d / max) as f32, bits),
                        false => (d as u32) >> (32 - u32::from(bits)),
                    }
                } else if source_bits == bits {
                    z
                } else {
                    blitted_depth(sample_depth(z, source_bits), bits)
                }
            };
            let inside = |i: usize, j: usize| {
                let (fx, fy) = (x as i64 + i as i64, y as i64 + j as i64);
                (fx >= 0 && fy >= 0 && (fx as usize) < width && (fy as usize) < height)
                    .then(|| fy as usize * width + fx as usize)
            };
            let depth = collect_box((w, h, 1), |i, j, _| {
                inside(i, j).map_or(0, |at| convert(buffer.values[at]))
            })?;
            Ok(match stencil {
                Some(s) => {
                    let stencil =
                        collect_box((w, h, 1), |i, j, _| inside(i, j).map_or(0, |at| s[at]))?;
                    Texels::DepthStencil(depth, stencil)
                }
                None => Texels::Depth(depth),
            })
        })
    }

    /// The read buffer's rectangle (x, y, w, h) as RGBA bytes, bottom row first; pixels
    /// outside the framebuffer read as 0. (glCopyTexImage's colours should go through
    /// pixel transfer too, GL 1.5 §3.8.2; not done yet.)
    fn read_rect(&mut self, x: i32, y: i32, w: usize, h: usize) -> GlResult<Vec<[u8; 4]>> {
        self.with_pixel_read_framebuffer("glCopyTexImage", |c| {
            c.check_read_color("glCopyTexImage")?;
            let read = c.read_color_buffer();
            let fb = c.renderer.framebuffer();
            // A multisample window's read buffer resolved.
            let source = fb.resolved(read)?;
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
        })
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
        let (dim, face) = match Dim::for_command(dims, target) {
            Some((d, false, face)) if d != Dim::Three => (d, face),
            _ => return bad_enum("texture target", target),
        };
        let level = check_level(dim, level)?;
        // GL 1.1 §3.8.2: glCopyTexImage takes no GL 1.0 component count (1–4) as
        // its internal format; its error for an unknown one differs from glTexImage's
        // (Mesa: GL_INVALID_ENUM for both).
        let format = (internal_format > 4)
            .then(|| InternalFormat::from_gl(internal_format))
            .flatten();
        let Some(format) = format else {
            return bad_enum("internal format", internal_format);
        };
        let format = compressible(dim, internal_format, format)?;
        if format.compression.is_some() && border != 0 {
            return Err(invalid_operation("compressed images have no border"));
        }
        let height = if dims == Dim::One {
            1 + 2 * border
        } else {
            height
        };
        let size = (width, height, 1 + 2 * border);
        check_size(dim, level as i32, size, border)?;
        check_memory(dim, &format, size)?;
        let b = border as usize;
        let (w, h) = (width as usize, height as usize);
        let (iw, ih) = (w - 2 * b, h - 2 * b);
        let inside = |i: usize, j: usize, _| (j + b) * w + i + b;
        let texels = if format.is_depth() {
            let rect = (x, y, w, h);
            match self.read_depth_rect(rect, format.depth, format.has_stencil())? {
                Texels::DepthStencil(z, s) => Texels::DepthStencil(
                    stripped((iw, ih, 1), inside, |at| z[at])?,
                    stripped((iw, ih, 1), inside, |at| s[at])?,
                ),
                Texels::Depth(z) => Texels::Depth(stripped((iw, ih, 1), inside, |at| z[at])?),
                Texels::Color(_) => unreachable!("depth rectangles hold depth"),
            }
        } else {
            let rgba = self.read_rect(x, y, w, h)?;
            Texels::Color(stripped((iw, ih, 1), inside, |at| format.texel(rgba[at]))?)
        };
        let formats = (internal_format, format);
        let slot = TextureObject::slot(face, level);
        self.store_image(dim, slot, formats, (iw, ih, 1), texels)
    }

    /// glCopyTexSubImage1D / 2D / 3D: the rectangle (x, y, width, height) of the
    /// framebuffer into the texture at `offset` (one slice of a 3D texture).
    pub fn copy_tex_sub_image(
        &mut self,
        dims: Dim,
        target: GLenum,
        level: i32,
        offset: Size,
        (x, y, width, height): (i32, i32, i32, i32),
    ) -> GlResult {
        self.outside_begin_end()?;
        let (dim, level) = self.sub_image_target(dims, target, level)?;
        let height = if dims == Dim::One { 1 } else { height };
        let size = (width, height, 1);
        self.check_sub_box(dim, level, offset, size)?;
        let format = self.image_format(dim, level);
        let (w, h) = (width as usize, height as usize);
        let texels = if format.is_depth() {
            self.read_depth_rect((x, y, w, h), format.depth, format.has_stencil())?
        } else {
            Texels::Color(self.read_rect(x, y, w, h)?)
        };
        self.write_sub_image(dim, level, offset, size, Some(texels))?;
        self.base_level_changed(dim, level)
    }

    /// glGetTexImage: checks the arguments and returns the image (w, h, d, RGBA as the
    /// base format reads: GL 1.5 §6.1.4, luminance in R, intensity in R, G, B, A).
    pub fn get_tex_image(
        &self,
        target: GLenum,
        level: i32,
        format: GLenum,
        ty: GLenum,
    ) -> GlResult<Option<ImageData>> {
        self.outside_begin_end()?;
        let Some((dim, false, face)) = Dim::from_image_target(target) else {
            return bad_enum("texture target", target);
        };
        let level = TextureObject::slot(face, check_level(dim, level)?);
        let image = self.bound_texture(dim).level(level);
        let depth_image = image.is_some_and(|i| i.format.is_depth());
        match format {
            // Mesa accepts colour indices and returns nothing for a colour texture.
            GL_COLOR_INDEX => {
                crate::pixels::unpack::parse(format, ty).map_err(pack_error)?;
                return Ok(None);
            }
            GL_DEPTH_COMPONENT if depth_image => {
                crate::pixels::format::parse(format, ty).map_err(pack_error)?;
                let image = image.expect("a depth image");
                let values = image.depth_values.as_deref().map_or(&[][..], |z| &z[..]);
                let transfer = &self.state.pixel_transfer;
                let (values, depth_bits) = if transfer.depth_is_identity() {
                    (memory::copied(values)?, image.format.depth)
                } else {
                    // Mesa's `_mesa_pack_depth_span` scales and biases the floats;
                    // handed on as 32-bit values (`FLOAT_TO_UINT`), as glReadPixels'.
                    let bits = image.format.depth;
                    let mut floats = memory::with_capacity(values.len())?;
                    floats.extend(values.iter().map(|&z| unpack_float_z(z, bits)));
                    transfer.depth(&mut floats);
                    let mut out = memory::with_capacity(floats.len())?;
                    out.extend(floats.iter().map(|&d| (f64::from(d) * 4294967295.0) as u32));
                    (out, 32)
                };
                return Ok(Some(ImageData {
                    size: (image.width, image.height, image.depth),
                    texels: Texels::Depth(values),
                    depth_bits,
                }));
            }
            // A depth-stencil image reads back both at once, or its stencil alone
            // (Mesa's `get_tex_depth_stencil` and `get_tex_stencil`: no transfer).
            GL_DEPTH_STENCIL | GL_STENCIL_INDEX
                if image.is_some_and(|i| i.stencil_values.is_some()) =>
            {
                crate::pixels::format::parse(format, ty).map_err(pack_error)?;
                let image = image.expect("a depth-stencil image");
                let values = image.depth_values.as_deref().map_or(&[][..], |z| &z[..]);
                let stencil = image.stencil_values.as_deref().map_or(&[][..], |s| &s[..]);
                return Ok(Some(ImageData {
                    size: (image.width, image.height, image.depth),
                    texels: Texels::DepthStencil(memory::copied(values)?, memory::copied(stencil)?),
                    depth_bits: image.format.depth,
                }));
            }
            GL_STENCIL_INDEX | GL_DEPTH_COMPONENT | GL_DEPTH_STENCIL => {
                crate::pixels::unpack::parse(format, ty).map_err(pack_error)?;
                return Err(invalid_operation("the texture has no depth or stencil"));
            }
            _ => {}
        }
        crate::pixels::format::parse(format, ty).map_err(pack_error)?;
        let Some(image) = image else {
            return Ok(None);
        };
        if depth_image {
            return Err(invalid_operation(
                "a depth texture reads back as depth only",
            ));
        }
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
                    Base::Rgb | Base::Depth => [r, g, b, 255],
                    Base::Rgba => [r, g, b, a],
                }),
        );
        Ok(Some(ImageData {
            size: (image.width, image.height, image.depth),
            texels: Texels::Color(texels),
            depth_bits: 0,
        }))
    }
}

/// The checks Mesa makes of a depth image (`texture_formats_agree`,
/// `_mesa_legal_texture_base_format_for_target`): depth data for depth formats only and
/// the other way round (GL_INVALID_OPERATION once the format and type themselves are
/// valid), and no 3D depth textures (GL_INVALID_OPERATION). Cube maps may be depth
/// textures, as in Mesa's compatibility contexts of GL 3.0 and later.
fn check_depth(dim: Dim, format: &InternalFormat, data_format: GLenum, ty: GLenum) -> GlResult {
    let depth = format.is_depth();
    let depth_data = matches!(data_format, GL_DEPTH_COMPONENT | GL_DEPTH_STENCIL);
    if depth != depth_data || data_format == GL_STENCIL_INDEX {
        crate::pixels::unpack::parse(data_format, ty).map_err(pack_error)?;
        return Err(invalid_operation(
            "depth images make depth textures, and only they do",
        ));
    }
    if depth && dim == Dim::Three {
        return Err(invalid_operation("a 3D texture cannot hold depth"));
    }
    Ok(())
}

/// A depth value `v` (raw bits of type `ty`) as a depth texture of `bits` bits stores
/// it, as Mesa's `_mesa_texstore` does: GL_UNSIGNED_SHORT into 16 bits and
/// GL_UNSIGNED_INT into 32 copied, GL_UNSIGNED_INT into 16 bits shifted and
/// GL_UNSIGNED_SHORT into 32 replicated (while depth scale and bias do nothing); else
/// [`mesa_depth_float`], scaled, biased and clamped, then [`store_depth`].
fn stored_depth(ty: Basic, v: u32, bits: u8, transfer: &PixelTransfer) -> u32 {
    let identity = transfer.depth_is_identity();
    if identity {
        match (ty, bits) {
            (Basic::UnsignedShort, 16) | (Basic::UnsignedInt, 32) => return v,
            (Basic::UnsignedInt, 16) => return v >> 16,
            (Basic::UnsignedShort, 32) => return v | v << 16,
            _ => {}
        }
    }
    let mut d = [mesa_depth_float(ty, v)];
    if !identity {
        transfer.depth(&mut d);
    }
    store_depth(d[0], bits)
}

/// A GL_UNSIGNED_INT_24_8 word's depth as a depth texture of `bits` bits stores it
/// (`_mesa_unpack_depth_span`): its 24 bits copied into 24 bits, else `z24 / (2^24 −
/// 1)` (in double), scaled, biased and clamped, then [`store_depth`].
fn stored_depth_24_8(v: u32, bits: u8, transfer: &PixelTransfer) -> u32 {
    let z24 = v >> 8;
    if bits == 24 && transfer.depth_is_identity() {
        return z24;
    }
    let mut d = [(f64::from(z24) / f64::from(0xff_ffffu32)) as f32];
    if !transfer.depth_is_identity() {
        transfer.depth(&mut d);
    }
    store_depth(d[0], bits)
}

/// A depth `z` as llvmpipe's blit writes it into a depth texture of `bits` bits (its
/// fragment depth output; measured on Mesa 22.3's generated levels of 16, 24 and 32
/// bits): rounded as a fragment's depth, but 32 bits as the float times 2^32 (the f32
/// product, exact), saturated.
fn blitted_depth(z: f32, bits: u8) -> u32 {
    if bits == crate::texture::FLOAT_DEPTH {
        crate::framebuffer::float_depth_key(z)
    } else if bits < 32 {
        crate::framebuffer::quantize_fragment_depth(z, u32::from(bits))
    } else {
        (f64::from(z) * 4294967296.0).min(f64::from(u32::MAX)) as u32
    }
}

/// A depth value of `bits` bits widened to 32 by bit replication (gallium's
/// `z24_unorm_to_z32_unorm` and its kin).
fn widen_depth(z: u32, bits: u8) -> u32 {
    let bits = u32::from(bits.clamp(1, 32));
    let mut v = z << (32 - bits);
    let mut filled = bits;
    while filled < 32 {
        v |= v >> filled;
        filled *= 2;
    }
    v
}

/// A depth texel of `bits` bits as the float Mesa's `_mesa_unpack_float_z_row` reads
/// (16 bits in f32, more in double).
fn unpack_float_z(z: u32, bits: u8) -> f32 {
    let max = crate::texture::depth_max(bits);
    if bits == crate::texture::FLOAT_DEPTH {
        crate::framebuffer::float_depth(z)
    } else if bits <= 16 {
        z as f32 * (1.0 / max as f32)
    } else {
        (f64::from(z) * (1.0 / f64::from(max))) as f32
    }
}

/// Writes `src` (a w×h×d box, row by row, slice by slice) through `convert` into
/// `values`, whose texel (i, j, k) of the box is at `at(i, j, k)` (a row's texels one
/// after another); values shared with a draw still holding them are written into a
/// copy.
fn write_box<T: Copy, U: Clone>(
    values: &mut Arc<Vec<U>>,
    (w, h, d): (usize, usize, usize),
    at: impl Fn(usize, usize, usize) -> usize,
    src: &[T],
    convert: impl Fn(T) -> U,
) -> GlResult {
    if Arc::get_mut(values).is_none() {
        *values = Arc::new(memory::copied(values)?);
    }
    let values = Arc::make_mut(values);
    for k in 0..d {
        for j in 0..h {
            let row = &mut values[at(0, j, k)..][..w];
            let from = &src[(k * h + j) * w..][..w];
            for (value, &s) in row.iter_mut().zip(from) {
                *value = convert(s);
            }
        }
    }
    Ok(())
}

/// Calls `f(i, j, k)` for each texel of a w×h×d box, row by row, slice by slice.
fn for_box((w, h, d): (usize, usize, usize), mut f: impl FnMut(usize, usize, usize)) {
    for k in 0..d {
        for j in 0..h {
            for i in 0..w {
                f(i, j, k);
            }
        }
    }
}

/// `texel(i, j, k)` for each texel of a w×h×d box, in [`for_box`]'s order.
fn collect_box<T>(
    size: (usize, usize, usize),
    mut texel: impl FnMut(usize, usize, usize) -> T,
) -> GlResult<Vec<T>> {
    let mut out = memory::with_capacity(size.0 * size.1 * size.2)?;
    for_box(size, |i, j, k| out.push(texel(i, j, k)));
    Ok(out)
}

/// The w×h×d texels inside an image's border: `texel(inside(i, j, k))` for each.
fn stripped<T>(
    size: (usize, usize, usize),
    inside: impl Fn(usize, usize, usize) -> usize,
    texel: impl Fn(usize) -> T,
) -> GlResult<Vec<T>> {
    collect_box(size, |i, j, k| texel(inside(i, j, k)))
}

/// The format an image of `internal_format` takes for a texture of `dim`: the S3TC
/// formats make 2D and cube map images only, no rectangles (GL_INVALID_ENUM otherwise,
/// as Mesa's `_mesa_target_can_be_compressed`), the generic
/// compressed ones are stored uncompressed in 1D.
fn compressible(
    dim: Dim,
    internal_format: GLenum,
    format: InternalFormat,
) -> GlResult<InternalFormat> {
    if Compression::from_gl(internal_format).is_some()
        && (dim.image_dims() != Dim::Two || dim.is_rect())
    {
        return bad_enum("internal format for this target", internal_format);
    }
    Ok(if dim == Dim::One {
        format.uncompressed()
    } else {
        format
    })
}

/// The blocks of a w×h×d image of texels (rows from the first, slice by slice).
pub(super) fn encode(
    c: Compression,
    texels: &[[u8; 4]],
    (w, h, d): (usize, usize, usize),
) -> GlResult<Vec<u8>> {
    let size = c.image_size(w, h, d).ok_or(memory::OutOfMemory)?;
    let mut blocks = memory::filled(size, 0u8)?;
    let bytes = c.block_bytes();
    let mut out = blocks.chunks_exact_mut(bytes);
    for k in 0..d {
        for by in (0..h).step_by(4) {
            for bx in (0..w).step_by(4) {
                let mut block = [[0u8; 4]; 16];
                let (nx, ny) = ((w - bx).min(4), (h - by).min(4));
                for j in 0..ny {
                    for i in 0..nx {
                        block[j * 4 + i] = texels[(k * h + by + j) * w + bx + i];
                    }
                }
                let dst = out.next().expect("sized by image_size");
                c.encode_block(&block, nx, ny, dst);
            }
        }
    }
    Ok(blocks)
}

/// The texels of a w×h×d image's blocks.
pub(super) fn decode(
    c: Compression,
    blocks: &[u8],
    (w, h, d): (usize, usize, usize),
) -> GlResult<Vec<[u8; 4]>> {
    let mut texels = memory::filled(w * h * d, [0u8; 4])?;
    let (bw, bh) = (w.div_ceil(4), h.div_ceil(4));
    for (n, block) in blocks.chunks_exact(c.block_bytes()).enumerate() {
        let (bx, by, k) = (
            n % bw.max(1),
            (n / bw.max(1)) % bh.max(1),
            n / (bw * bh).max(1),
        );
        place_block(&mut texels, (w, h), (bx, by, k), &c.decode_block(block));
    }
    Ok(texels)
}

/// Puts a decoded block's texels at block (bx, by) of slice k of a w×h image's
/// texels (those of a partial block at an edge dropped).
fn place_block(
    texels: &mut [[u8; 4]],
    (w, h): (usize, usize),
    (bx, by, k): (usize, usize, usize),
    decoded: &[[u8; 4]; 16],
) {
    for j in 0..4.min(h.saturating_sub(by * 4)) {
        for i in 0..4.min(w.saturating_sub(bx * 4)) {
            texels[(k * h + by * 4 + j) * w + bx * 4 + i] = decoded[j * 4 + i];
        }
    }
}

/// Writes the blocks of a w×h×d box (block-aligned, checked) at `(x, y, z)` of a
/// compressed image and decodes them into its texels.
pub(super) fn write_blocks(
    image: &mut TexImage,
    c: Compression,
    (x, y, z): (usize, usize, usize),
    (w, h, d): (usize, usize, usize),
    blocks: &[u8],
) -> GlResult {
    let bytes = c.block_bytes();
    let (iw, ih) = (image.width, image.height);
    let (ibw, ibh) = (iw.div_ceil(4), ih.div_ceil(4));
    let (bw, bh) = (w.div_ceil(4), h.div_ceil(4));
    let Some(stored) = image.blocks.as_mut() else {
        return Ok(());
    };
    // Copied on write, as the texels are (a queued draw may hold them).
    let mut stored_copy = memory::copied(stored)?;
    let mut texels = memory::copied(&image.texels)?;
    for k in 0..d {
        for j in 0..bh {
            for i in 0..bw {
                let src = ((k * bh + j) * bw + i) * bytes;
                let (bx, by) = (x / 4 + i, y / 4 + j);
                let dst = (((z + k) * ibh + by) * ibw + bx) * bytes;
                let block = &blocks[src..src + bytes];
                stored_copy[dst..dst + bytes].copy_from_slice(block);
                place_block(
                    &mut texels,
                    (iw, ih),
                    (bx, by, z + k),
                    &c.decode_block(block),
                );
            }
        }
    }
    *stored = Arc::new(stored_copy);
    image.texels = Arc::new(texels);
    Ok(())
}

/// A generated level's texel of `format` from the 8-bit filtered value `rgba`, as
/// llvmpipe's mipmap blit writes it: a component of 5 to 7 bits takes the top bits (a
/// shift), one of fewer the nearest value, then the form the sampler reads (Mesa 22.3,
/// measured on 1,024 averages each: GL_RGB5_A1 truncates, GL_RGBA4 rounds). Not
/// matched: GL_R3_G3_B2, which Mesa cannot render to and box-filters in software
/// (truncating), and the formats of more than 8 bits, which softgl stores with 8.
fn generated_texel(format: &InternalFormat, rgba: [u8; 4]) -> [u8; 4] {
    let bits = format.stored_bits();
    std::array::from_fn(|c| {
        let (v, b) = (u32::from(rgba[c]), u32::from(bits[c]));
        let n = match b {
            8.. => return rgba[c],
            5..=7 => v >> (8 - b),
            _ => (v * ((1 << b) - 1) + 127) / 255,
        };
        crate::pixels::unpack::unorm_to_unorm8(n, b)
    })
}

/// Stores `image` (or clears, for None) at `level`, growing the level list as needed.
pub(super) fn set_level(object: &mut TextureObject, level: usize, image: Option<TexImage>) {
    if object.levels.len() <= level {
        object.levels.resize(level + 1, None);
    }
    object.levels[level] = image;
}

/// log2 helper for the sampler (levels of a w×h texture).
pub fn level_count(w: usize, h: usize) -> usize {
    log2(w.max(h).max(1)) + 1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depth_widens_by_replication() {
        assert_eq!(widen_depth(0xABCDEF, 24), 0xABCDEFAB);
        assert_eq!(widen_depth(0x1234, 16), 0x12341234);
        assert_eq!(widen_depth(7, 32), 7);
    }

    #[test]
    fn depth_data_is_stored_as_mesas_texstore() {
        let t = PixelTransfer::default();
        // Copies and shifts while scale and bias do nothing.
        assert_eq!(stored_depth(Basic::UnsignedShort, 0x1234, 16, &t), 0x1234);
        assert_eq!(
            stored_depth(Basic::UnsignedInt, 0x89AB_CDEF, 16, &t),
            0x89AB
        );
        assert_eq!(
            stored_depth(Basic::UnsignedShort, 0x1234, 32, &t),
            0x1234_1234
        );
        // Else through the float, truncated.
        assert_eq!(stored_depth(Basic::UnsignedByte, 255, 24, &t), 0xFF_FFFF);
        assert_eq!(
            stored_depth(Basic::Float, 0.5f32.to_bits(), 24, &t),
            0x7F_FFFF
        );
        assert_eq!(stored_depth(Basic::Float, 2.0f32.to_bits(), 16, &t), 0xFFFF);
    }
}
