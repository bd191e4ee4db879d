//! Compressed texture images (GL 1.3 §3.8.3, ARB_texture_compression with
//! EXT_texture_compression_s3tc): glCompressedTexImage, glCompressedTexSubImage and
//! glGetCompressedTexImage, with the errors Mesa 22.3 gives (measured with
//! `c_tests/tex_compressed.c`): S3TC images are 2D only (GL_INVALID_ENUM for 1D and
//! 3D), have no border (GL_INVALID_OPERATION), and their size in bytes must be the
//! format's (GL_INVALID_VALUE); a sub-image names the image's internal format as it
//! was given and covers whole 4×4 blocks or reaches the image's edge
//! (GL_INVALID_OPERATION). The pixel store does not apply to compressed bytes.

use super::tex_image::{
    check_level, check_memory, check_size, decode, set_level, write_blocks, Size,
};
use super::texture::TextureObject;
use super::{bad_enum, invalid_operation, invalid_value, Context, GlResult};
use crate::memory;
use crate::texture::{Compression, Dim, InternalFormat, TexImage};
use crate::types::GLenum;
use std::sync::Arc;

/// The bytes a compressed image of `format` and `size` has (the size that
/// glCompressedTexImage's and glCompressedTexSubImage's `imageSize` must be), None for
/// a negative size, an unknown format or an overflow. The boundary reads this many
/// bytes of a valid command's data and no more.
pub fn compressed_size(format: GLenum, (w, h, d): Size) -> Option<usize> {
    let c = Compression::from_gl(format)?;
    let [w, h, d] = [w, h, d].map(|n| usize::try_from(n).ok());
    c.image_size(w?, h?, d?)
}

/// The target's dimensionality for a compressed command of `dims` (proxies allowed
/// when `proxy_ok`) and the image's face: S3TC is 2D (and cube map faces) only, not
/// rectangles (Mesa's `_mesa_target_can_be_compressed`).
fn compressed_target(dims: Dim, target: GLenum, proxy_ok: bool) -> GlResult<(Dim, bool, usize)> {
    match Dim::for_command(dims, target) {
        Some((d, proxy, face)) if (proxy_ok || !proxy) && dims == Dim::Two && !d.is_rect() => {
            Ok((d, proxy, face))
        }
        _ => bad_enum("compressed texture target", target),
    }
}

impl Context {
    /// glCompressedTexImage1D / 2D / 3D (`dims` says which was called; `size` has 1
    /// for the sides the command does not have).
    #[allow(clippy::too_many_arguments)]
    pub fn compressed_tex_image(
        &mut self,
        dims: Dim,
        target: GLenum,
        level: i32,
        internal_format: GLenum,
        size: Size,
        border: i32,
        image_size: i32,
        data: Option<&[u8]>,
    ) -> GlResult {
        self.outside_begin_end()?;
        let (dim, proxy, face) = compressed_target(dims, target, true)?;
        let Some(c) = Compression::from_gl(internal_format) else {
            return bad_enum("compressed internal format", internal_format);
        };
        let level = check_level(dim, level)?;
        let slot = TextureObject::slot(face, level);
        if border != 0 {
            return Err(invalid_operation("compressed images have no border"));
        }
        let expected = compressed_size(internal_format, size);
        if expected != usize::try_from(image_size).ok() {
            return Err(invalid_value(format!(
                "imageSize {image_size} is not the {expected:?} bytes of the image"
            )));
        }
        let format = InternalFormat::from_gl(internal_format).expect("an S3TC format");
        let sized =
            check_size(dim, level as i32, size, 0).and_then(|_| check_memory(dim, &format, size));
        let (w, h, d) = (size.0 as usize, size.1 as usize, size.2 as usize);
        if proxy {
            let image = sized.is_ok().then(|| TexImage {
                width: w,
                height: h,
                depth: d,
                internal_format,
                format,
                texels: Arc::new(Vec::new()),
                border: 0,
                blocks: None,
                depth_values: None,
                stencil_values: None,
            });
            set_level(self.bound_texture_mut(dim, true), slot, image);
            return Ok(());
        }
        sized?;
        let bytes = expected.unwrap_or(0);
        let blocks = match data {
            Some(data) => memory::copied(&data[..bytes.min(data.len())])?,
            None => memory::filled(bytes, 0u8)?,
        };
        if blocks.len() != bytes {
            return Err(invalid_value("the image's data is short"));
        }
        let texels = decode(c, &blocks, (w, h, d))?;
        let image = TexImage {
            width: w,
            height: h,
            depth: d,
            internal_format,
            format,
            texels: Arc::new(texels),
            border: 0,
            blocks: Some(Arc::new(blocks)),
            depth_values: None,
            stencil_values: None,
        };
        set_level(self.bound_texture_mut(dim, false), slot, Some(image));
        Ok(())
    }

    /// glCompressedTexSubImage1D / 2D / 3D.
    #[allow(clippy::too_many_arguments)]
    pub fn compressed_tex_sub_image(
        &mut self,
        dims: Dim,
        target: GLenum,
        level: i32,
        offset: Size,
        size: Size,
        format: GLenum,
        image_size: i32,
        data: Option<&[u8]>,
    ) -> GlResult {
        self.outside_begin_end()?;
        let (dim, face) = match Dim::for_command(dims, target) {
            Some((d, false, face)) if dims != Dim::One && !d.is_rect() => (d, face),
            _ => return bad_enum("compressed texture target", target),
        };
        let level = check_level(dim, level)?;
        let slot = TextureObject::slot(face, level);
        let image = self.bound_texture(dim).level(slot);
        let Some(image) = image.filter(|_| dims == Dim::Two) else {
            return Err(invalid_operation(format!(
                "level {level} has no compressed image"
            )));
        };
        // Mesa compares with the internal format as given.
        if image.internal_format != format || image.blocks.is_none() {
            return Err(invalid_operation(format!(
                "format 0x{format:04X} is not the image's internal format"
            )));
        }
        let expected = compressed_size(format, size);
        if expected != usize::try_from(image_size).ok() {
            return Err(invalid_value(format!(
                "imageSize {image_size} is not the {expected:?} bytes of the box"
            )));
        }
        self.check_sub_box(dim, slot, offset, size)?;
        let Some(data) = data else {
            return Ok(());
        };
        let bytes = expected.unwrap_or(0);
        if data.len() < bytes {
            return Err(invalid_value("the box's data is short"));
        }
        let c = Compression::from_gl(format).expect("checked");
        let object = self.bound_texture_mut(dim, false);
        let image = object.levels[slot].as_mut().expect("checked");
        let [x, y, z, w, h, d] =
            [offset.0, offset.1, offset.2, size.0, size.1, size.2].map(|n| n as usize);
        write_blocks(image, c, (x, y, z), (w, h, d), &data[..bytes])
    }

    /// glGetCompressedTexImage: the image's blocks (None: nothing to write). Mesa
    /// gives GL_INVALID_VALUE for a missing 1D or 2D level and nothing for a missing
    /// 3D one.
    pub fn get_compressed_tex_image(
        &self,
        target: GLenum,
        level: i32,
    ) -> GlResult<Option<Arc<Vec<u8>>>> {
        self.outside_begin_end()?;
        let Some((dim, false, face)) = Dim::from_image_target(target) else {
            return bad_enum("texture target", target);
        };
        let level = check_level(dim, level)?;
        let Some(image) = self
            .bound_texture(dim)
            .level(TextureObject::slot(face, level))
        else {
            if dim == Dim::Three {
                return Ok(None);
            }
            return Err(invalid_value(format!("level {level} has no image")));
        };
        match &image.blocks {
            Some(blocks) => Ok(Some(Arc::clone(blocks))),
            None => Err(invalid_operation("the image is not compressed")),
        }
    }

    /// GL_TEXTURE_COMPRESSED_IMAGE_SIZE of an image (GL_INVALID_OPERATION when it is
    /// not compressed, a proxy's included, as Mesa).
    pub(super) fn compressed_image_size(image: Option<&TexImage>) -> GlResult<i32> {
        match image.and_then(|i| i.blocks.as_ref()) {
            Some(blocks) => Ok(i32::try_from(blocks.len()).unwrap_or(i32::MAX)),
            None => Err(invalid_operation("the image is not compressed")),
        }
    }
}
