//! Texture entry points (GL 1.1 §3.8): texture objects, images, parameters, the
//! environment and coordinate generation, and their getters. Vector forms read as many
//! values as the parameter has (from `pname`); integer colours are normalised.
//! Display lists record glBindTexture, glTexImage*, glTexSubImage*, glCopyTex*,
//! glTexParameter*, glTexEnv*, glTexGen* and glPrioritizeTextures; client images are
//! copied at compile time with the unpack state they were laid out by. Proxy images and
//! the object management and query commands are never recorded.

use super::lighting::float_to_int;
use super::pixel_buffers::{datum_access, pack_into, unpack_command};
use super::{
    gl, gl_cmd, gl_or, read_components, read_values, write_array, write_generated_names, Component,
};
use crate::pixels::PixelStore;
use crate::state::buffers::PixelAccess;
use crate::state::tex_image::{ClientImage, Texels};
use crate::state::texture::{MAX_3D_TEXTURE_SIZE, MAX_TEXTURE_SIZE};
use crate::state::Context;
use crate::texture::Dim;
use crate::types::*;

/// Number of values of a texture parameter, environment or generation `pname`.
fn vector_count(pname: GLenum) -> usize {
    match pname {
        crate::enums::GL_TEXTURE_BORDER_COLOR
        | crate::enums::GL_TEXTURE_ENV_COLOR
        | crate::enums::GL_OBJECT_PLANE
        | crate::enums::GL_EYE_PLANE
        | crate::enums::GL_TEXTURE_SWIZZLE_RGBA => 4,
        _ => 1,
    }
}

/// Reads the values of a vector parameter (none for NULL), normalising integer colours.
///
/// # Safety
/// `p` is NULL or points to the parameter's values.
unsafe fn read_vector<T: Component>(p: *const T, pname: GLenum, integer_color: bool) -> Vec<f32> {
    let colour = matches!(
        pname,
        crate::enums::GL_TEXTURE_BORDER_COLOR | crate::enums::GL_TEXTURE_ENV_COLOR
    );
    // SAFETY: the values `pname` has are readable (caller contract).
    unsafe { read_components(p, vector_count(pname), integer_color && colour) }
}

/// An image as a program passes it to glTexImage and glTexSubImage: its size, format,
/// type and pointer (NULL, or the image the unpack rules lay out for the rest).
#[derive(Clone, Copy)]
struct ClientPixels {
    width: GLsizei,
    height: GLsizei,
    /// 1 for 1D and 2D images.
    depth: GLsizei,
    /// glTexImage3D's or glTexSubImage3D's.
    three_d: bool,
    format: GLenum,
    ty: GLenum,
    pointer: *const GLvoid,
}

/// The unpack store and the bytes a client image covers (None when the command fails
/// before it reads its image); None without a context.
fn client_size(
    name: &'static str,
    image: ClientPixels,
    plausible: bool,
) -> Option<(PixelStore, Option<usize>)> {
    let ClientPixels {
        width,
        height,
        depth,
        format,
        ty,
        ..
    } = image;
    // The image is read (now, or copied into a list) only when the command could
    // succeed: one with a wrong target or level (not `plausible`), or a side negative
    // or larger than a texture's, fails before it reads its image.
    let largest = if image.three_d {
        MAX_3D_TEXTURE_SIZE
    } else {
        MAX_TEXTURE_SIZE
    } as usize
        + 2;
    let sides = [width, height, depth].map(|n| {
        usize::try_from(n)
            .ok()
            .filter(|&n| plausible && n <= largest)
    });
    gl_or(name, None, |c: &mut Context| {
        let store = c.state.unpack;
        let size = match sides {
            [Some(w), Some(h), Some(d)] if image.three_d => Some(
                crate::pixels::unpack::image_size_3d((w, h, d), format, ty, &store).unwrap_or(0),
            ),
            [Some(w), Some(h), _] => {
                Some(crate::pixels::unpack::image_size(w, h, format, ty, &store).unwrap_or(0))
            }
            _ => None,
        };
        Ok(Some((store, size)))
    })
}

/// Whether an image command of `dims` names a target of its own (a proxy when
/// `proxy_ok`) and a level that exists: only then may it read its image.
fn plausible(dims: Dim, target: GLenum, level: GLint, proxy_ok: bool) -> bool {
    match Dim::for_command(dims, target) {
        Some((dim, proxy, _)) if proxy_ok || !proxy => {
            // A rectangle has level 0 only.
            let levels = if dim.is_rect() {
                1
            } else {
                crate::state::texture::MAX_LEVELS as GLint
            };
            (0..levels).contains(&level)
        }
        _ => false,
    }
}

fn is_proxy(target: GLenum) -> bool {
    matches!(Dim::from_target(target), Some((_, true)))
}

/// # Safety
/// `pixels.pointer` is NULL or points to the image the unpack rules lay out for it.
unsafe fn tex_image(
    name: &'static str,
    dims: Dim,
    target: GLenum,
    level: GLint,
    internal_format: GLint,
    border: GLint,
    pixels: ClientPixels,
) {
    let plausible = plausible(dims, target, level, true);
    let Some((store, size)) = client_size(name, pixels, plausible) else {
        return;
    };
    let ClientPixels {
        width,
        height,
        depth,
        three_d,
        format,
        ty,
        pointer,
    } = pixels;
    // Proxy images are executed at once, never compiled (GL 1.5 §5.4).
    let compiled = !is_proxy(target);
    let run = move |c: &mut Context, data: Option<&[u8]>| {
        let image = ClientImage {
            width,
            height,
            depth,
            three_d,
            format,
            ty,
            store,
            data,
        };
        c.with_textures_home(|c| c.tex_image(dims, target, level, internal_format, border, &image))
    };
    // SAFETY: forwarded caller contract of glTexImage1D/2D/3D.
    unsafe { unpack_command(name, pointer, size, datum_access(ty), compiled, run) }
}

/// # Safety
/// `pixels` is NULL or points to the image the unpack pixel-store state lays out.
#[no_mangle]
pub unsafe extern "C" fn glTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    let pixels = ClientPixels {
        width,
        height: 1,
        depth: 1,
        three_d: false,
        format,
        ty: type_,
        pointer: pixels,
    };
    // SAFETY: forwarded caller contract.
    unsafe {
        tex_image(
            "glTexImage1D",
            Dim::One,
            target,
            level,
            internalformat,
            border,
            pixels,
        )
    }
}

/// # Safety
/// `pixels` is NULL or points to the image the unpack pixel-store state lays out.
#[no_mangle]
pub unsafe extern "C" fn glTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    let pixels = ClientPixels {
        width,
        height,
        depth: 1,
        three_d: false,
        format,
        ty: type_,
        pointer: pixels,
    };
    // SAFETY: forwarded caller contract.
    unsafe {
        tex_image(
            "glTexImage2D",
            Dim::Two,
            target,
            level,
            internalformat,
            border,
            pixels,
        )
    }
}

/// # Safety
/// `pixels.pointer` is NULL or points to the image the unpack rules lay out for it.
unsafe fn tex_sub_image(
    name: &'static str,
    dims: Dim,
    target: GLenum,
    level: GLint,
    offset: (GLint, GLint, GLint),
    pixels: ClientPixels,
) {
    let plausible = plausible(dims, target, level, false);
    let Some((store, size)) = client_size(name, pixels, plausible) else {
        return;
    };
    let ClientPixels {
        width,
        height,
        depth,
        three_d,
        format,
        ty,
        pointer,
    } = pixels;
    let run = move |c: &mut Context, data: Option<&[u8]>| {
        let image = ClientImage {
            width,
            height,
            depth,
            three_d,
            format,
            ty,
            store,
            data,
        };
        c.with_textures_home(|c| c.tex_sub_image(dims, target, level, offset, &image))
    };
    // SAFETY: forwarded caller contract of glTexSubImage1D/2D/3D.
    unsafe { unpack_command(name, pointer, size, datum_access(ty), true, run) }
}

/// # Safety
/// `pixels` is NULL or points to the image the unpack pixel-store state lays out.
#[no_mangle]
pub unsafe extern "C" fn glTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    width: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    let pixels = ClientPixels {
        width,
        height: 1,
        depth: 1,
        three_d: false,
        format,
        ty: type_,
        pointer: pixels,
    };
    let offset = (xoffset, 0, 0);
    // SAFETY: forwarded caller contract.
    unsafe { tex_sub_image("glTexSubImage1D", Dim::One, target, level, offset, pixels) }
}

/// # Safety
/// `pixels` is NULL or points to the image the unpack pixel-store state lays out.
#[no_mangle]
pub unsafe extern "C" fn glTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    let pixels = ClientPixels {
        width,
        height,
        depth: 1,
        three_d: false,
        format,
        ty: type_,
        pointer: pixels,
    };
    let offset = (xoffset, yoffset, 0);
    // SAFETY: forwarded caller contract.
    unsafe { tex_sub_image("glTexSubImage2D", Dim::Two, target, level, offset, pixels) }
}

/// # Safety
/// `pixels` is NULL or points to the image the unpack pixel-store state lays out.
#[no_mangle]
pub unsafe extern "C" fn glTexImage3D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    let pixels = ClientPixels {
        width,
        height,
        depth,
        three_d: true,
        format,
        ty: type_,
        pointer: pixels,
    };
    // SAFETY: forwarded caller contract.
    unsafe {
        tex_image(
            "glTexImage3D",
            Dim::Three,
            target,
            level,
            internalformat,
            border,
            pixels,
        )
    }
}

/// # Safety
/// `pixels` is NULL or points to the image the unpack pixel-store state lays out.
#[no_mangle]
pub unsafe extern "C" fn glTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    let pixels = ClientPixels {
        width,
        height,
        depth,
        three_d: true,
        format,
        ty: type_,
        pointer: pixels,
    };
    let offset = (xoffset, yoffset, zoffset);
    // SAFETY: forwarded caller contract.
    unsafe { tex_sub_image("glTexSubImage3D", Dim::Three, target, level, offset, pixels) }
}

#[no_mangle]
pub extern "C" fn glCopyTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    gl_cmd("glCopyTexSubImage3D", move |c| {
        let offset = (xoffset, yoffset, zoffset);
        c.with_textures_home(|c| {
            c.copy_tex_sub_image(Dim::Three, target, level, offset, (x, y, width, height))
        })
    })
}

#[no_mangle]
pub extern "C" fn glCopyTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    border: GLint,
) {
    gl_cmd("glCopyTexImage1D", move |c| {
        c.with_textures_home(|c| {
            c.copy_tex_image(
                Dim::One,
                target,
                level,
                internalformat,
                (x, y, width, 1),
                border,
            )
        })
    })
}

#[no_mangle]
pub extern "C" fn glCopyTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
) {
    gl_cmd("glCopyTexImage2D", move |c| {
        c.with_textures_home(|c| {
            c.copy_tex_image(
                Dim::Two,
                target,
                level,
                internalformat,
                (x, y, width, height),
                border,
            )
        })
    })
}

#[no_mangle]
pub extern "C" fn glCopyTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
) {
    gl_cmd("glCopyTexSubImage1D", move |c| {
        c.with_textures_home(|c| {
            c.copy_tex_sub_image(Dim::One, target, level, (xoffset, 0, 0), (x, y, width, 1))
        })
    })
}

#[no_mangle]
pub extern "C" fn glCopyTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    gl_cmd("glCopyTexSubImage2D", move |c| {
        c.with_textures_home(|c| {
            c.copy_tex_sub_image(
                Dim::Two,
                target,
                level,
                (xoffset, yoffset, 0),
                (x, y, width, height),
            )
        })
    })
}

/// # Safety
/// `textures` is NULL or has room for `n` names.
#[no_mangle]
pub unsafe extern "C" fn glGenTextures(n: GLsizei, textures: *mut GLuint) {
    // SAFETY: NULL or room for n names (caller contract).
    unsafe { write_generated_names("glGenTextures", textures, |c| c.gen_textures(n)) }
}

/// The `n` names at `p` (empty for NULL or n ≤ 0).
///
/// # Safety
/// `p` is NULL or points to `n` values.
pub(super) unsafe fn read_n<T: Copy>(p: *const T, n: GLsizei) -> Vec<T> {
    // SAFETY: n readable values (caller contract).
    unsafe { read_values(p, usize::try_from(n).unwrap_or(0)) }
}

pub(super) fn negative(n: GLsizei) -> crate::state::GlResult {
    if n < 0 {
        Err(crate::state::invalid_value(format!("n = {n} is negative")))
    } else {
        Ok(())
    }
}

/// # Safety
/// `textures` is NULL or points to `n` names.
#[no_mangle]
pub unsafe extern "C" fn glDeleteTextures(n: GLsizei, textures: *const GLuint) {
    // SAFETY: forwarded caller contract.
    let names = unsafe { read_n(textures, n) };
    gl("glDeleteTextures", |c| {
        negative(n)?;
        c.delete_textures(&names)
    })
}

/// glActiveTexture: the unit texture state commands address (compiled into lists).
#[no_mangle]
pub extern "C" fn glActiveTexture(texture: GLenum) {
    gl_cmd("glActiveTexture", move |c| c.active_texture(texture))
}

/// glClientActiveTexture: the unit the texture-coordinate array commands address
/// (client state: never compiled).
#[no_mangle]
pub extern "C" fn glClientActiveTexture(texture: GLenum) {
    gl("glClientActiveTexture", |c| {
        c.client_active_texture(texture)
    })
}

#[no_mangle]
pub extern "C" fn glBindTexture(target: GLenum, texture: GLuint) {
    gl_cmd("glBindTexture", move |c| c.bind_texture(target, texture))
}

#[no_mangle]
pub extern "C" fn glIsTexture(texture: GLuint) -> GLboolean {
    gl("glIsTexture", |c| {
        Ok(GLboolean::from(c.is_texture(texture)?))
    })
}

/// # Safety
/// `textures` is NULL or points to `n` names; `residences` is NULL or has room for `n`.
#[no_mangle]
pub unsafe extern "C" fn glAreTexturesResident(
    n: GLsizei,
    textures: *const GLuint,
    residences: *mut GLboolean,
) -> GLboolean {
    // SAFETY: forwarded caller contract.
    let names = unsafe { read_n(textures, n) };
    gl("glAreTexturesResident", |c| {
        negative(n)?;
        let resident = c.are_textures_resident(&names)?;
        // All textures are resident: GL_TRUE, and `residences` is left alone, as the
        // spec says for that case.
        let _ = (resident, residences);
        Ok(1)
    })
}

/// # Safety
/// `textures` and `priorities` are NULL or point to `n` values.
#[no_mangle]
pub unsafe extern "C" fn glPrioritizeTextures(
    n: GLsizei,
    textures: *const GLuint,
    priorities: *const GLclampf,
) {
    // SAFETY: forwarded caller contract.
    let (names, values) = unsafe { (read_n(textures, n), read_n(priorities, n)) };
    gl_cmd("glPrioritizeTextures", move |c| {
        negative(n)?;
        c.prioritize_textures(&names, &values)
    })
}

fn tex_parameter(name: &'static str, target: GLenum, pname: GLenum, values: Vec<f32>) {
    gl_cmd(name, move |c| c.tex_parameter(target, pname, &values))
}

/// glTexParameterf / glTexParameteri. In a display list Mesa compiles them as the vector
/// forms with {param, 0, 0, 0} (`save_TexParameterf`), so there a vector parameter
/// (GL_TEXTURE_BORDER_COLOR) is accepted; outside one it is GL_INVALID_ENUM.
fn tex_parameter_scalar(name: &'static str, target: GLenum, pname: GLenum, param: f32) {
    let compiling = gl_or(name, false, |c| Ok(c.lists.is_compiling()));
    let values = if compiling {
        vec![param, 0.0, 0.0, 0.0]
    } else {
        vec![param]
    };
    tex_parameter(name, target, pname, values)
}

#[no_mangle]
pub extern "C" fn glTexParameterf(target: GLenum, pname: GLenum, param: GLfloat) {
    tex_parameter_scalar("glTexParameterf", target, pname, param)
}

#[no_mangle]
pub extern "C" fn glTexParameteri(target: GLenum, pname: GLenum, param: GLint) {
    tex_parameter_scalar("glTexParameteri", target, pname, param as f32)
}

/// # Safety
/// `params` is NULL or points to the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glTexParameterfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_vector(params, pname, false) };
    tex_parameter("glTexParameterfv", target, pname, v)
}

/// # Safety
/// `params` is NULL or points to the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glTexParameteriv(target: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_vector(params, pname, true) };
    tex_parameter("glTexParameteriv", target, pname, v)
}

/// Writes a float getter's values (the colour flag of `values` does not matter here).
///
/// # Safety
/// `params` is NULL or has room for the values.
unsafe fn write_floats(params: *mut GLfloat, (values, _color): (Vec<f32>, bool)) {
    // SAFETY: forwarded caller contract.
    unsafe { write_array(params, values) }
}

/// Writes an integer getter's values: colours by FLOAT_TO_INT, others rounded.
///
/// # Safety
/// `params` is NULL or has room for the values.
unsafe fn write_ints(params: *mut GLint, (values, color): (Vec<f32>, bool)) {
    let int = |v: f32| {
        if color {
            float_to_int(v)
        } else {
            v.round() as GLint
        }
    };
    // SAFETY: forwarded caller contract.
    unsafe { write_array(params, values.into_iter().map(int)) }
}

/// # Safety
/// `params` is NULL or has room for the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glGetTexParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    gl("glGetTexParameterfv", |c| {
        let v = c.get_tex_parameter(target, pname)?;
        // SAFETY: NULL or room for the values (caller contract).
        unsafe { write_floats(params, v) };
        Ok(())
    })
}

/// # Safety
/// `params` is NULL or has room for the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glGetTexParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    gl("glGetTexParameteriv", |c| {
        let v = c.get_tex_parameter(target, pname)?;
        // SAFETY: NULL or room for the values (caller contract).
        unsafe { write_ints(params, v) };
        Ok(())
    })
}

/// # Safety
/// `params` is NULL or has room for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetTexLevelParameterfv(
    target: GLenum,
    level: GLint,
    pname: GLenum,
    params: *mut GLfloat,
) {
    gl("glGetTexLevelParameterfv", |c| {
        let v = c.get_tex_level_parameter(target, level, pname)?;
        // SAFETY: NULL or room for one value (caller contract).
        unsafe { write_array(params, [v as f32]) };
        Ok(())
    })
}

/// # Safety
/// `params` is NULL or has room for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetTexLevelParameteriv(
    target: GLenum,
    level: GLint,
    pname: GLenum,
    params: *mut GLint,
) {
    gl("glGetTexLevelParameteriv", |c| {
        let v = c.get_tex_level_parameter(target, level, pname)?;
        // SAFETY: NULL or room for one value (caller contract).
        unsafe { write_array(params, [v]) };
        Ok(())
    })
}

/// # Safety
/// `pixels` is NULL or has room for the image the pack pixel-store state lays out.
#[no_mangle]
pub unsafe extern "C" fn glGetTexImage(
    target: GLenum,
    level: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *mut GLvoid,
) {
    gl("glGetTexImage", |c| {
        let Some(image) =
            c.with_textures_home(|c| c.get_tex_image(target, level, format, type_))?
        else {
            return Ok(());
        };
        let (w, h, d) = image.size;
        let store = c.state.pack;
        let transfer = !c.state.pixel_transfer.depth_is_identity();
        let error = |e: crate::pixels::PackError| crate::state::GlError::new(e.code(), e.reason());
        // A 3D image's slices go where the pack store's image height and skip say.
        let (stride, skip) = if target == crate::enums::GL_TEXTURE_3D {
            crate::pixels::unpack::slice_offsets(w, h, format, type_, &store).map_err(error)?
        } else {
            (0, 0)
        };
        let (wi, hi) = (w as i32, h as i32);
        let n = (w * h).max(1);
        let slices: Vec<crate::pixels::ReadSource> = match &image.texels {
            Texels::Color(texels) => (texels.chunks_exact(n).take(d))
                .map(|slice| crate::pixels::ReadSource {
                    width: w,
                    height: h,
                    color: slice,
                    depth: None,
                    stencil: None,
                    texture_depth: false,
                })
                .collect(),
            Texels::Depth(values) => vec![crate::pixels::ReadSource {
                width: w,
                height: h,
                color: &[],
                depth: Some((values, u32::from(image.depth_bits))),
                stencil: None,
                // Mesa copies 32-bit images as they are (`get_tex_memcpy`).
                texture_depth: image.depth_bits != 32 || transfer,
            }],
            Texels::DepthStencil(values, stencil) => vec![crate::pixels::ReadSource {
                width: w,
                height: h,
                color: &[],
                depth: Some((values, u32::from(image.depth_bits))),
                stencil: Some(stencil),
                texture_depth: true,
            }],
        };
        // Each slice's offset and size in the image, which ends after the last.
        let mut spans = Vec::with_capacity(slices.len());
        for (k, src) in slices.iter().enumerate() {
            let size =
                crate::pixels::packed_size(wi, hi, format, type_, &store, src).map_err(error)?;
            if size == 0 {
                return Ok(());
            }
            spans.push((skip + k * stride, size));
        }
        let total = spans.last().map_or(0, |&(start, size)| start + size);
        let write = |_: &mut Context, dst: &mut [u8]| {
            for (src, &(start, size)) in slices.iter().zip(&spans) {
                let dst = &mut dst[start..start + size];
                crate::pixels::pack([0, 0, wi, hi], (format, type_), &store, src, dst)
                    .map_err(error)?;
            }
            Ok(())
        };
        // SAFETY: the caller provides the bytes the pack rules give for the image (or a
        // buffer offset).
        unsafe {
            pack_into(
                c,
                "glGetTexImage",
                pixels,
                total,
                datum_access(type_),
                write,
            )
        }
    })
}

/// The scalar forms pass their value as the first of four, the rest 0, as Mesa does
/// (so glTexEnvf(GL_TEXTURE_ENV_COLOR, v) sets (v, 0, 0, 0)).
fn padded<T: Copy + Default>(v: T) -> Vec<T> {
    vec![v, T::default(), T::default(), T::default()]
}

fn tex_env(name: &'static str, target: GLenum, pname: GLenum, values: Vec<f32>) {
    gl_cmd(name, move |c| c.tex_env(target, pname, &values))
}

#[no_mangle]
pub extern "C" fn glTexEnvf(target: GLenum, pname: GLenum, param: GLfloat) {
    tex_env("glTexEnvf", target, pname, padded(param))
}

#[no_mangle]
pub extern "C" fn glTexEnvi(target: GLenum, pname: GLenum, param: GLint) {
    tex_env("glTexEnvi", target, pname, padded(param as f32))
}

/// # Safety
/// `params` is NULL or points to the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glTexEnvfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_vector(params, pname, false) };
    tex_env("glTexEnvfv", target, pname, v)
}

/// # Safety
/// `params` is NULL or points to the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glTexEnviv(target: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_vector(params, pname, true) };
    tex_env("glTexEnviv", target, pname, v)
}

/// # Safety
/// `params` is NULL or has room for the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glGetTexEnvfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    gl("glGetTexEnvfv", |c| {
        let v = c.get_tex_env(target, pname)?;
        // SAFETY: NULL or room for the values (caller contract).
        unsafe { write_floats(params, v) };
        Ok(())
    })
}

/// # Safety
/// `params` is NULL or has room for the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glGetTexEnviv(target: GLenum, pname: GLenum, params: *mut GLint) {
    gl("glGetTexEnviv", |c| {
        let v = c.get_tex_env(target, pname)?;
        // SAFETY: NULL or room for the values (caller contract).
        unsafe { write_ints(params, v) };
        Ok(())
    })
}

fn tex_gen(name: &'static str, coord: GLenum, pname: GLenum, values: Vec<f64>) {
    gl_cmd(name, move |c| c.tex_gen(coord, pname, &values))
}

/// The values of a glTexGen vector (none for NULL).
///
/// # Safety
/// `p` is NULL or points to the parameter's values.
unsafe fn read_gen<T: Copy + Into<f64>>(p: *const T, pname: GLenum) -> Vec<f64> {
    // SAFETY: the values `pname` has are readable (caller contract).
    let values = unsafe { read_values(p, vector_count(pname)) };
    values.into_iter().map(Into::into).collect()
}

#[no_mangle]
pub extern "C" fn glTexGend(coord: GLenum, pname: GLenum, param: GLdouble) {
    tex_gen("glTexGend", coord, pname, padded(param))
}

#[no_mangle]
pub extern "C" fn glTexGenf(coord: GLenum, pname: GLenum, param: GLfloat) {
    tex_gen("glTexGenf", coord, pname, padded(param.into()))
}

#[no_mangle]
pub extern "C" fn glTexGeni(coord: GLenum, pname: GLenum, param: GLint) {
    tex_gen("glTexGeni", coord, pname, padded(param.into()))
}

/// # Safety
/// `params` is NULL or points to the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glTexGendv(coord: GLenum, pname: GLenum, params: *const GLdouble) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_gen(params, pname) };
    tex_gen("glTexGendv", coord, pname, v)
}

/// # Safety
/// `params` is NULL or points to the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glTexGenfv(coord: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_gen(params, pname) };
    tex_gen("glTexGenfv", coord, pname, v)
}

/// # Safety
/// `params` is NULL or points to the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glTexGeniv(coord: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_gen(params, pname) };
    tex_gen("glTexGeniv", coord, pname, v)
}

/// # Safety
/// `params` is NULL or has room for the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glGetTexGendv(coord: GLenum, pname: GLenum, params: *mut GLdouble) {
    gl("glGetTexGendv", |c| {
        let v = c.get_tex_gen(coord, pname)?;
        // SAFETY: NULL or room for the values (caller contract).
        unsafe { write_array(params, v) };
        Ok(())
    })
}

/// # Safety
/// `params` is NULL or has room for the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glGetTexGenfv(coord: GLenum, pname: GLenum, params: *mut GLfloat) {
    gl("glGetTexGenfv", |c| {
        let v = c.get_tex_gen(coord, pname)?;
        // SAFETY: NULL or room for the values (caller contract).
        unsafe { write_array(params, v.into_iter().map(|x| x as f32)) };
        Ok(())
    })
}

/// # Safety
/// `params` is NULL or has room for the parameter's values.
#[no_mangle]
pub unsafe extern "C" fn glGetTexGeniv(coord: GLenum, pname: GLenum, params: *mut GLint) {
    gl("glGetTexGeniv", |c| {
        let v = c.get_tex_gen(coord, pname)?;
        // SAFETY: NULL or room for the values (caller contract).
        unsafe { write_array(params, v.into_iter().map(|x| x.round() as GLint)) };
        Ok(())
    })
}

/// The bytes a compressed image or box covers: `image_size` when that is the size the
/// format and box give, else 0 (the command fails on its size without reading any).
fn compressed_size(
    format: GLenum,
    size: (GLsizei, GLsizei, GLsizei),
    image_size: GLsizei,
) -> usize {
    let valid = crate::state::tex_compressed::compressed_size(format, size)
        .filter(|&n| usize::try_from(image_size).ok() == Some(n));
    valid.unwrap_or(0)
}

/// # Safety
/// `data` is NULL or points to `image_size` bytes.
#[allow(clippy::too_many_arguments)]
unsafe fn compressed_tex_image(
    name: &'static str,
    dims: Dim,
    target: GLenum,
    level: GLint,
    internal_format: GLenum,
    size: (GLsizei, GLsizei, GLsizei),
    border: GLint,
    image_size: GLsizei,
    data: *const GLvoid,
) {
    let bytes = Some(compressed_size(internal_format, size, image_size));
    let run = move |c: &mut Context, data: Option<&[u8]>| {
        c.with_textures_home(|c| {
            c.compressed_tex_image(
                dims,
                target,
                level,
                internal_format,
                size,
                border,
                image_size,
                data,
            )
        })
    };
    // SAFETY: forwarded caller contract.
    unsafe {
        unpack_command(
            name,
            data,
            bytes,
            PixelAccess::compressed(),
            !is_proxy(target),
            run,
        )
    }
}

/// # Safety
/// `data` is NULL or points to `image_size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glCompressedTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    width: GLsizei,
    border: GLint,
    image_size: GLsizei,
    data: *const GLvoid,
) {
    let size = (width, 1, 1);
    // SAFETY: forwarded caller contract.
    unsafe {
        compressed_tex_image(
            "glCompressedTexImage1D",
            Dim::One,
            target,
            level,
            internalformat,
            size,
            border,
            image_size,
            data,
        )
    }
}

/// # Safety
/// `data` is NULL or points to `image_size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glCompressedTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    image_size: GLsizei,
    data: *const GLvoid,
) {
    let size = (width, height, 1);
    // SAFETY: forwarded caller contract.
    unsafe {
        compressed_tex_image(
            "glCompressedTexImage2D",
            Dim::Two,
            target,
            level,
            internalformat,
            size,
            border,
            image_size,
            data,
        )
    }
}

/// # Safety
/// `data` is NULL or points to `image_size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glCompressedTexImage3D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    image_size: GLsizei,
    data: *const GLvoid,
) {
    let size = (width, height, depth);
    // SAFETY: forwarded caller contract.
    unsafe {
        compressed_tex_image(
            "glCompressedTexImage3D",
            Dim::Three,
            target,
            level,
            internalformat,
            size,
            border,
            image_size,
            data,
        )
    }
}

/// # Safety
/// `data` is NULL or points to `image_size` bytes.
#[allow(clippy::too_many_arguments)]
unsafe fn compressed_tex_sub_image(
    name: &'static str,
    dims: Dim,
    target: GLenum,
    level: GLint,
    offset: (GLint, GLint, GLint),
    size: (GLsizei, GLsizei, GLsizei),
    format: GLenum,
    image_size: GLsizei,
    data: *const GLvoid,
) {
    let bytes = Some(compressed_size(format, size, image_size));
    let run = move |c: &mut Context, data: Option<&[u8]>| {
        c.with_textures_home(|c| {
            c.compressed_tex_sub_image(dims, target, level, offset, size, format, image_size, data)
        })
    };
    // SAFETY: forwarded caller contract.
    unsafe { unpack_command(name, data, bytes, PixelAccess::compressed(), true, run) }
}

/// # Safety
/// `data` is NULL or points to `image_size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glCompressedTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    width: GLsizei,
    format: GLenum,
    image_size: GLsizei,
    data: *const GLvoid,
) {
    // SAFETY: forwarded caller contract.
    unsafe {
        compressed_tex_sub_image(
            "glCompressedTexSubImage1D",
            Dim::One,
            target,
            level,
            (xoffset, 0, 0),
            (width, 1, 1),
            format,
            image_size,
            data,
        )
    }
}

/// # Safety
/// `data` is NULL or points to `image_size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glCompressedTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    image_size: GLsizei,
    data: *const GLvoid,
) {
    // SAFETY: forwarded caller contract.
    unsafe {
        compressed_tex_sub_image(
            "glCompressedTexSubImage2D",
            Dim::Two,
            target,
            level,
            (xoffset, yoffset, 0),
            (width, height, 1),
            format,
            image_size,
            data,
        )
    }
}

/// # Safety
/// `data` is NULL or points to `image_size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glCompressedTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    image_size: GLsizei,
    data: *const GLvoid,
) {
    // SAFETY: forwarded caller contract.
    unsafe {
        compressed_tex_sub_image(
            "glCompressedTexSubImage3D",
            Dim::Three,
            target,
            level,
            (xoffset, yoffset, zoffset),
            (width, height, depth),
            format,
            image_size,
            data,
        )
    }
}

/// # Safety
/// `img` is NULL or has room for GL_TEXTURE_COMPRESSED_IMAGE_SIZE bytes.
#[no_mangle]
pub unsafe extern "C" fn glGetCompressedTexImage(target: GLenum, level: GLint, img: *mut GLvoid) {
    gl("glGetCompressedTexImage", |c| {
        let Some(blocks) = c.with_textures_home(|c| c.get_compressed_tex_image(target, level))?
        else {
            return Ok(());
        };
        let copy = |_: &mut Context, dst: &mut [u8]| {
            dst.copy_from_slice(&blocks);
            Ok(())
        };
        // SAFETY: the caller provides the image's compressed size in bytes (or a buffer
        // offset).
        unsafe {
            pack_into(
                c,
                "glGetCompressedTexImage",
                img,
                blocks.len(),
                PixelAccess::compressed(),
                copy,
            )
        }
    })
}
