//! Texture state (GL 1.1 §3.8): texture objects (their images and parameters are
//! `crate::texture`'s types), the texture units' bindings, environment (glTexEnv) and
//! coordinate generation (glTexGen, `vertex::texgen::TexGen`), and the commands that set
//! and query them; the images' commands (glTexImage, copies, glGetTexImage) are
//! `state::tex_image`'s. Sampling and the environment's arithmetic live in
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
//! - depth images (GL_DEPTH_COMPONENT, _16, _24, _32) keep their values as integers of
//!   the bits of the format Mesa picks (Z16, Z24X8, Z24X8, Z32 on llvmpipe) beside the
//!   colour texels, which they leave empty (`TexImage::depth_values`);
//! - a border is stripped at glTexImage time (`StripTextureBorder`, as gallium has no
//!   texture borders): the image is stored without it and reports border 0; filtering
//!   at the edge uses GL_TEXTURE_BORDER_COLOR instead;
//! - non-power-of-two sizes are accepted (ARB_texture_non_power_of_two);
//!   GL_MAX_TEXTURE_SIZE is 16384 (15 levels).
//!
//! The state is an array of units (one now) so GL 1.3 multitexture can extend it.

use super::tex_image::check_level;
use super::{bad_enum, invalid_operation, invalid_value, Context, GlResult};
use crate::enums::*;
use crate::fragment::combine::{Combine, Function, Operand, Source};
use crate::fragment::texture::Stages;
pub use crate::texture::{Base, Dim, InternalFormat, TexImage, TexParams, DIMS, FACES};
use crate::types::GLenum;
use crate::vertex::texgen::TexGen;
use std::collections::HashMap;

/// GL_MAX_TEXTURE_SIZE, as llvmpipe's.
pub const MAX_TEXTURE_SIZE: i32 = 16384;
/// GL_MAX_3D_TEXTURE_SIZE, as llvmpipe's.
pub const MAX_3D_TEXTURE_SIZE: i32 = 2048;
/// GL_MAX_CUBE_MAP_TEXTURE_SIZE, as llvmpipe's.
pub const MAX_CUBE_MAP_TEXTURE_SIZE: i32 = 16384;
/// Mipmap levels of the largest texture (log2(MAX_TEXTURE_SIZE) + 1).
pub const MAX_LEVELS: usize = 15;
pub use crate::texture::UNITS;

/// A texture object: its target once bound, its levels and parameters.
#[derive(Clone, Debug, Default)]
pub struct TextureObject {
    pub dim: Option<Dim>,
    pub levels: Vec<Option<TexImage>>,
    pub params: TexParams,
}

impl TextureObject {
    /// Where face `face`'s (0 for a target without faces) level `level` is kept in
    /// [`TextureObject::levels`]: each face's levels follow the previous face's.
    pub fn slot(face: usize, level: usize) -> usize {
        face * MAX_LEVELS + level
    }

    /// The (face, level) a [`Self::slot`] holds.
    pub fn face_level(slot: usize) -> (usize, usize) {
        (slot / MAX_LEVELS, slot % MAX_LEVELS)
    }

    pub(super) fn level(&self, level: usize) -> Option<&TexImage> {
        self.levels.get(level).and_then(Option::as_ref)
    }

    /// The levels to sample, one chain per face (one face but for a cube map), when
    /// the texture is complete: [`Self::complete_levels`] of each face, and a cube
    /// map's six base images of one size and internal format (GL 1.5 §3.8.10).
    pub fn complete_faces(&self, dim: Dim) -> Option<Vec<Vec<TexImage>>> {
        if dim != Dim::Cube {
            return Some(vec![self.complete_levels()?]);
        }
        let faces = (0..FACES)
            .map(|face| self.chain(face))
            .collect::<Option<Vec<_>>>()?;
        let base = |f: &Vec<TexImage>| (f[0].width, f[0].height, f[0].internal_format);
        faces
            .iter()
            .all(|f| base(f) == base(&faces[0]))
            .then_some(faces)
    }

    /// Whether the texture can be sampled with its filters (GL 1.5 §3.8.10): a base
    /// image of non-zero size and, for a mipmap filter, every level down to 1×1 of the
    /// sizes and internal format the base implies. Returns the levels to sample.
    pub fn complete_levels(&self) -> Option<Vec<TexImage>> {
        self.chain(0)
    }

    /// [`Self::complete_levels`] of face `face`.
    fn chain(&self, face: usize) -> Option<Vec<TexImage>> {
        let mipmapped = !matches!(self.params.min_filter, GL_NEAREST | GL_LINEAR);
        self.levels_of(face, mipmapped)
    }

    /// Whether face `face` has every level a mipmap filter samples, whatever the
    /// filter (Mesa's `_MipmapComplete`).
    pub fn mipmap_complete(&self, face: usize) -> bool {
        self.levels_of(face, true).is_some()
    }

    /// The base level of face `face` and, when `mipmapped`, the levels after it down to
    /// 1×1 or GL_TEXTURE_MAX_LEVEL, if all are there in the sizes and format the base
    /// implies.
    fn levels_of(&self, face: usize, mipmapped: bool) -> Option<Vec<TexImage>> {
        let params = &self.params;
        if params.base_level > params.max_level {
            return None;
        }
        let first = usize::try_from(params.base_level).ok()?;
        let at = |level: usize| {
            (level < MAX_LEVELS)
                .then(|| self.level(Self::slot(face, level)))
                .flatten()
        };
        let base = at(first)?;
        if base.width == 0 || base.height == 0 || base.depth == 0 {
            return None;
        }
        if !mipmapped {
            return Some(vec![base.clone()]);
        }
        // Levels base..=q, q the chain's last (1×1) or GL_TEXTURE_MAX_LEVEL.
        let max_level = usize::try_from(params.max_level).unwrap_or(0);
        let mut levels = vec![base.clone()];
        let (mut w, mut h, mut d) = (base.width, base.height, base.depth);
        let mut i = first;
        while (w > 1 || h > 1 || d > 1) && i < max_level {
            i += 1;
            w = (w / 2).max(1);
            h = (h / 2).max(1);
            d = (d / 2).max(1);
            let image = at(i)?;
            // Mesa compares the internal formats as given (GL_RGBA and GL_RGBA8 differ).
            if (image.width, image.height, image.depth) != (w, h, d)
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
    /// Names bound to GL_TEXTURE_1D, GL_TEXTURE_2D and GL_TEXTURE_3D.
    pub bound: [u32; DIMS],
    pub env_mode: GLenum,
    pub env_color: [f32; 4],
    /// GL_TEXTURE_FILTER_CONTROL's GL_TEXTURE_LOD_BIAS (GL 1.4, EXT_texture_lod_bias).
    pub lod_bias: f32,
    /// GL_COMBINE's state, as set (kept whatever the mode).
    pub combine: Combine,
    /// S, T, R, Q.
    pub gen: [TexGen; 4],
    /// glPushAttrib(GL_TEXTURE_BIT) keeps the bound objects' parameters here.
    pub saved_params: Option<[TexParams; DIMS]>,
}

impl Default for TextureUnit {
    fn default() -> Self {
        TextureUnit {
            bound: [0; DIMS],
            env_mode: GL_MODULATE,
            env_color: [0.0; 4],
            lod_bias: 0.0,
            combine: Combine::default(),
            gen: TexGen::initial(),
            saved_params: None,
        }
    }
}

/// glTexEnv of a GL_COMBINE parameter into `combine`; Ok(false) when `pname` is not one.
fn set_combine(combine: &mut Combine, pname: GLenum, v: f32) -> GlResult<bool> {
    let e = v as GLenum;
    // The argument `pname` names among those from `first` (0, 1, 2).
    let arg = |first: GLenum| (pname - first) as usize;
    match pname {
        GL_COMBINE_RGB | GL_COMBINE_ALPHA => {
            let alpha = pname == GL_COMBINE_ALPHA;
            let Some(f) = Function::from_gl(e, alpha) else {
                return bad_enum("combine function", e);
            };
            *(if alpha {
                &mut combine.alpha
            } else {
                &mut combine.rgb
            }) = f;
        }
        GL_SOURCE0_RGB..=GL_SOURCE2_RGB | GL_SOURCE0_ALPHA..=GL_SOURCE2_ALPHA => {
            let Some(source) = Source::from_gl(e, UNITS) else {
                return bad_enum("combine source", e);
            };
            if pname >= GL_SOURCE0_ALPHA {
                combine.alpha_args[arg(GL_SOURCE0_ALPHA)].0 = source;
            } else {
                combine.rgb_args[arg(GL_SOURCE0_RGB)].0 = source;
            }
        }
        GL_OPERAND0_RGB..=GL_OPERAND2_RGB | GL_OPERAND0_ALPHA..=GL_OPERAND2_ALPHA => {
            let alpha = pname >= GL_OPERAND0_ALPHA;
            let Some(operand) = Operand::from_gl(e, alpha) else {
                return bad_enum("combine operand", e);
            };
            if alpha {
                combine.alpha_args[arg(GL_OPERAND0_ALPHA)].1 = operand;
            } else {
                combine.rgb_args[arg(GL_OPERAND0_RGB)].1 = operand;
            }
        }
        GL_RGB_SCALE | GL_ALPHA_SCALE => {
            if ![1.0, 2.0, 4.0].contains(&v) {
                return Err(invalid_value(format!("combine scale {v} is not 1, 2 or 4")));
            }
            combine.scales[usize::from(pname == GL_ALPHA_SCALE)] = v;
        }
        _ => return Ok(false),
    }
    Ok(true)
}

/// glGetTexEnv of a GL_COMBINE parameter of `combine`.
fn get_combine(combine: &Combine, pname: GLenum) -> Option<f32> {
    let e = |v: GLenum| Some(v as f32);
    let arg = |first: GLenum| (pname - first) as usize;
    match pname {
        GL_COMBINE_RGB => e(combine.rgb.to_gl()),
        GL_COMBINE_ALPHA => e(combine.alpha.to_gl()),
        GL_SOURCE0_RGB..=GL_SOURCE2_RGB => e(combine.rgb_args[arg(GL_SOURCE0_RGB)].0.to_gl()),
        GL_SOURCE0_ALPHA..=GL_SOURCE2_ALPHA => {
            e(combine.alpha_args[arg(GL_SOURCE0_ALPHA)].0.to_gl())
        }
        GL_OPERAND0_RGB..=GL_OPERAND2_RGB => e(combine.rgb_args[arg(GL_OPERAND0_RGB)].1.to_gl()),
        GL_OPERAND0_ALPHA..=GL_OPERAND2_ALPHA => {
            e(combine.alpha_args[arg(GL_OPERAND0_ALPHA)].1.to_gl())
        }
        GL_RGB_SCALE => Some(combine.scales[0]),
        GL_ALPHA_SCALE => Some(combine.scales[1]),
        _ => None,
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
#[derive(Debug)]
pub struct TextureObjects {
    objects: HashMap<u32, TextureObject>,
    defaults: [TextureObject; DIMS],
    /// Proxy images (GL_PROXY_TEXTURE_1D/2D/3D): only their sizes are kept.
    proxies: [TextureObject; DIMS],
    next_name: u32,
}

impl Default for TextureObjects {
    fn default() -> Self {
        let object = |dim| TextureObject {
            params: TexParams::initial(dim),
            ..TextureObject::default()
        };
        TextureObjects {
            objects: HashMap::new(),
            defaults: Dim::ALL.map(object),
            proxies: Dim::ALL.map(object),
            next_name: 0,
        }
    }
}

impl TextureObjects {
    pub fn get(&self, name: u32, dim: Dim) -> Option<&TextureObject> {
        if name == 0 {
            Some(&self.defaults[dim as usize])
        } else {
            self.objects.get(&name)
        }
    }

    /// The image at `slot` ([`TextureObject::slot`]) of the object named `name` (not 0).
    pub fn image(&self, name: u32, slot: usize) -> Option<&TexImage> {
        self.objects.get(&name)?.level(slot)
    }

    pub fn image_mut(&mut self, name: u32, slot: usize) -> Option<&mut TexImage> {
        self.objects.get_mut(&name)?.levels.get_mut(slot)?.as_mut()
    }

    /// The object named `name` (not 0), if it exists.
    pub fn object(&self, name: u32) -> Option<&TextureObject> {
        self.objects.get(&name)
    }

    fn get_mut(&mut self, name: u32, dim: Dim) -> Option<&mut TextureObject> {
        if name == 0 {
            Some(&mut self.defaults[dim as usize])
        } else {
            self.objects.get_mut(&name)
        }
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
        self.bound_texture_in(self.state.texture.active, dim)
    }

    /// The object bound to `dim` on texture unit `unit`.
    fn bound_texture_in(&self, unit: usize, dim: Dim) -> &TextureObject {
        let name = self.state.texture.units[unit].bound[dim as usize];
        self.textures
            .get(name, dim)
            .unwrap_or(&self.textures.defaults[dim as usize])
    }

    pub(super) fn bound_texture_mut(&mut self, dim: Dim, proxy: bool) -> &mut TextureObject {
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
            if name == 0 || !self.textures.objects.contains_key(&name) {
                continue;
            }
            self.detach_texture(name);
            self.textures.objects.remove(&name);
            self.debug.forget(GL_TEXTURE, name);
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

    /// The unit GL_TEXTUREi names, or INVALID_ENUM. (Mesa takes units up to its
    /// combined image-unit count, 192 on llvmpipe, for shaders' sake; past the eight
    /// its fixed-function pipeline textures with, softgl gives INVALID_ENUM.)
    fn unit_of(texture: GLenum, what: &str) -> GlResult<usize> {
        match texture.checked_sub(GL_TEXTURE0) {
            Some(unit) if (unit as usize) < UNITS => Ok(unit as usize),
            _ => bad_enum(what, texture),
        }
    }

    pub fn active_texture(&mut self, texture: GLenum) -> GlResult {
        self.outside_begin_end()?;
        self.state.texture.active = Self::unit_of(texture, "texture unit")?;
        Ok(())
    }

    pub fn client_active_texture(&mut self, texture: GLenum) -> GlResult {
        self.client.arrays.client_active = Self::unit_of(texture, "texture unit")?;
        Ok(())
    }

    pub fn bind_texture(&mut self, target: GLenum, name: u32) -> GlResult {
        self.outside_begin_end()?;
        let Some(dim) = Dim::from_bind_target(target) else {
            return bad_enum("texture target", target);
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
                None => {
                    // The target's own defaults (a rectangle's wrap modes and filter,
                    // Mesa's `finish_texture_init`); the rest as glPrioritizeTextures
                    // may have left it.
                    object.dim = Some(dim);
                    let initial = TexParams::initial(dim);
                    let p = &mut object.params;
                    (p.min_filter, p.wrap_s, p.wrap_t, p.wrap_r) = (
                        initial.min_filter,
                        initial.wrap_s,
                        initial.wrap_t,
                        initial.wrap_r,
                    );
                }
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

    /// The dimensionality of a glTexParameter / glGetTexParameter target.
    fn param_target(target: GLenum) -> GlResult<Dim> {
        match Dim::from_bind_target(target) {
            Some(dim) => Ok(dim),
            None => bad_enum("texture target", target),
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
        check_rect_parameter(dim, params, pname, v)?;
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
            GL_TEXTURE_WRAP_S | GL_TEXTURE_WRAP_T | GL_TEXTURE_WRAP_R => {
                if !matches!(
                    e,
                    GL_REPEAT
                        | GL_CLAMP
                        | GL_CLAMP_TO_EDGE
                        | GL_CLAMP_TO_BORDER
                        | GL_MIRRORED_REPEAT
                ) {
                    return bad_enum("wrap mode", e);
                }
                match pname {
                    GL_TEXTURE_WRAP_S => params.wrap_s = e,
                    GL_TEXTURE_WRAP_T => params.wrap_t = e,
                    _ => params.wrap_r = e,
                }
            }
            GL_TEXTURE_BORDER_COLOR if values.len() >= 4 => {
                params.border_color = [values[0], values[1], values[2], values[3]]
            }
            GL_TEXTURE_PRIORITY => params.priority = v.clamp(0.0, 1.0),
            GL_TEXTURE_MIN_LOD => params.min_lod = v,
            GL_TEXTURE_LOD_BIAS => params.lod_bias = v,
            GL_TEXTURE_MAX_LOD => params.max_lod = v,
            GL_GENERATE_MIPMAP => params.generate_mipmap = v != 0.0,
            // Mesa's compatibility contexts take GL_RED too (ARB_texture_rg).
            GL_DEPTH_TEXTURE_MODE => match e {
                GL_LUMINANCE | GL_INTENSITY | GL_ALPHA | GL_RED => params.depth_mode = e,
                _ => return bad_enum("depth texture mode", e),
            },
            GL_TEXTURE_COMPARE_MODE => match e {
                GL_NONE | GL_COMPARE_R_TO_TEXTURE => params.compare_mode = e,
                _ => return bad_enum("texture compare mode", e),
            },
            GL_TEXTURE_COMPARE_FUNC => match e {
                GL_LEQUAL | GL_GEQUAL | GL_LESS | GL_GREATER | GL_EQUAL | GL_NOTEQUAL
                | GL_ALWAYS | GL_NEVER => params.compare_func = e,
                _ => return bad_enum("texture compare function", e),
            },
            GL_TEXTURE_SWIZZLE_R | GL_TEXTURE_SWIZZLE_G | GL_TEXTURE_SWIZZLE_B
            | GL_TEXTURE_SWIZZLE_A => {
                let source = swizzle_source(v)?;
                params.swizzle[(pname - GL_TEXTURE_SWIZZLE_R) as usize] = source;
            }
            // Mesa sets the components before a bad one.
            GL_TEXTURE_SWIZZLE_RGBA if values.len() >= 4 => {
                for (k, &v) in values[..4].iter().enumerate() {
                    params.swizzle[k] = swizzle_source(v)?;
                }
            }
            GL_TEXTURE_BASE_LEVEL | GL_TEXTURE_MAX_LEVEL => {
                // Integer parameters given as floats round to the nearest.
                let level = v.round() as i32;
                if level < 0 {
                    return Err(invalid_value(format!("negative level {level}")));
                }
                if pname == GL_TEXTURE_BASE_LEVEL {
                    params.base_level = level
                } else {
                    params.max_level = level
                }
            }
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
            GL_TEXTURE_WRAP_R => e(p.wrap_r),
            GL_TEXTURE_BORDER_COLOR => (p.border_color.to_vec(), true),
            GL_TEXTURE_PRIORITY => (vec![p.priority], false),
            GL_TEXTURE_MIN_LOD => (vec![p.min_lod], false),
            GL_TEXTURE_LOD_BIAS => (vec![p.lod_bias], false),
            GL_TEXTURE_MAX_LOD => (vec![p.max_lod], false),
            GL_TEXTURE_BASE_LEVEL => (vec![p.base_level as f32], false),
            GL_TEXTURE_MAX_LEVEL => (vec![p.max_level as f32], false),
            GL_GENERATE_MIPMAP => e(u32::from(p.generate_mipmap)),
            GL_DEPTH_TEXTURE_MODE => e(p.depth_mode),
            GL_TEXTURE_COMPARE_MODE => e(p.compare_mode),
            GL_TEXTURE_COMPARE_FUNC => e(p.compare_func),
            GL_TEXTURE_RESIDENT => e(1),
            GL_TEXTURE_SWIZZLE_R | GL_TEXTURE_SWIZZLE_G | GL_TEXTURE_SWIZZLE_B
            | GL_TEXTURE_SWIZZLE_A => e(p.swizzle[(pname - GL_TEXTURE_SWIZZLE_R) as usize]),
            GL_TEXTURE_SWIZZLE_RGBA => (p.swizzle.map(|c| c as f32).to_vec(), false),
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
        let Some((dim, proxy, face)) = Dim::from_image_target(target) else {
            return bad_enum("texture target", target);
        };
        let level = check_level(dim, level)?;
        let object = if proxy {
            &self.textures.proxies[dim as usize]
        } else {
            self.bound_texture(dim)
        };
        let image = object.level(TextureObject::slot(face, level));
        let bits = |k: usize| image.map_or(0, |i| i32::from(i.format.bits[k]));
        Ok(match pname {
            GL_TEXTURE_WIDTH => image.map_or(0, |i| i.width as i32),
            GL_TEXTURE_HEIGHT => image.map_or(0, |i| i.height as i32),
            GL_TEXTURE_DEPTH => image.map_or(0, |i| i.depth as i32),
            GL_TEXTURE_BORDER => image.map_or(0, |i| i32::from(i.border)),
            // Mesa answers GL_RGBA for a level without an image (the spec: 1).
            GL_TEXTURE_INTERNAL_FORMAT => image.map_or(GL_RGBA as i32, |i| {
                i.format.reported(i.internal_format) as i32
            }),
            GL_TEXTURE_COMPRESSED => {
                i32::from(image.is_some_and(|i| i.format.compression.is_some()))
            }
            GL_TEXTURE_COMPRESSED_IMAGE_SIZE => Self::compressed_image_size(image)?,
            GL_TEXTURE_RED_SIZE => bits(0),
            GL_TEXTURE_GREEN_SIZE => bits(1),
            GL_TEXTURE_BLUE_SIZE => bits(2),
            GL_TEXTURE_ALPHA_SIZE => bits(3),
            GL_TEXTURE_LUMINANCE_SIZE => bits(4),
            GL_TEXTURE_INTENSITY_SIZE => bits(5),
            GL_TEXTURE_DEPTH_SIZE => image.map_or(0, |i| i32::from(i.format.depth.min(32))),
            GL_TEXTURE_STENCIL_SIZE => image.map_or(0, |i| i32::from(i.format.stencil)),
            _ => return bad_enum("texture level parameter", pname),
        })
    }

    /// glTexEnv*: `values` holds GL_TEXTURE_ENV_COLOR's 4 values or the mode.
    pub fn tex_env(&mut self, target: GLenum, pname: GLenum, values: &[f32]) -> GlResult {
        self.outside_begin_end()?;
        let Some(&v) = values.first() else {
            return Err(invalid_value("no value"));
        };
        if target == GL_TEXTURE_FILTER_CONTROL {
            if pname != GL_TEXTURE_LOD_BIAS {
                return bad_enum("texture filter control parameter", pname);
            }
            self.unit_mut().lod_bias = v;
            return Ok(());
        }
        if target == GL_POINT_SPRITE {
            return self.set_coord_replace(pname, v);
        }
        if target != GL_TEXTURE_ENV {
            return bad_enum("texture environment target", target);
        }
        match pname {
            GL_TEXTURE_ENV_MODE => match v as GLenum {
                mode @ (GL_MODULATE | GL_DECAL | GL_BLEND | GL_REPLACE | GL_ADD | GL_COMBINE) => {
                    self.unit_mut().env_mode = mode
                }
                other => return bad_enum("texture environment mode", other),
            },
            GL_TEXTURE_ENV_COLOR if values.len() >= 4 => {
                self.unit_mut().env_color =
                    [values[0], values[1], values[2], values[3]].map(|c| c.clamp(0.0, 1.0))
            }
            _ => {
                if !set_combine(&mut self.unit_mut().combine, pname, v)? {
                    return bad_enum("texture environment parameter", pname);
                }
            }
        }
        Ok(())
    }

    /// glGetTexEnv*: the values and whether they are a colour.
    pub fn get_tex_env(&self, target: GLenum, pname: GLenum) -> GlResult<(Vec<f32>, bool)> {
        self.outside_begin_end()?;
        if target == GL_TEXTURE_FILTER_CONTROL {
            if pname != GL_TEXTURE_LOD_BIAS {
                return bad_enum("texture filter control parameter", pname);
            }
            return Ok((vec![self.unit().lod_bias], false));
        }
        if target == GL_POINT_SPRITE {
            return Ok((vec![self.coord_replace(pname)?], false));
        }
        if target != GL_TEXTURE_ENV {
            return bad_enum("texture environment target", target);
        }
        Ok(match pname {
            GL_TEXTURE_ENV_MODE => (vec![self.unit().env_mode as f32], false),
            GL_TEXTURE_ENV_COLOR => (self.unit().env_color.to_vec(), true),
            _ => match get_combine(&self.unit().combine, pname) {
                Some(v) => (vec![v], false),
                None => return bad_enum("texture environment parameter", pname),
            },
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
                mode @ (GL_NORMAL_MAP | GL_REFLECTION_MAP) if index == 3 => {
                    return bad_enum("texture generation mode for Q", mode)
                }
                mode @ (GL_OBJECT_LINEAR | GL_EYE_LINEAR | GL_SPHERE_MAP | GL_NORMAL_MAP
                | GL_REFLECTION_MAP) => self.unit_mut().gen[index].mode = mode,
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

    /// The parameters of the objects bound on texture unit `unit` (glPushAttrib).
    pub fn bound_texture_params(&self, unit: usize) -> [TexParams; DIMS] {
        Dim::ALL.map(|d| self.bound_texture_in(unit, d).params)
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
            for dim in Dim::ALL {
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

    /// The texture unit `unit` samples, per its enables (a cube map wins over 3D, 3D
    /// over a rectangle, a rectangle over 2D, 2D over 1D: ARB_texture_rectangle),
    /// whether or not it is complete.
    fn enabled_texture(&self, unit: usize) -> Option<(Dim, &TextureObject)> {
        let caps = &self.state.caps;
        let dim = [Dim::Cube, Dim::Three, Dim::Rect, Dim::Two, Dim::One]
            .into_iter()
            .find(|&d| caps.on_in(unit, d.target()))?;
        Some((dim, self.bound_texture_in(unit, dim)))
    }

    /// Texture unit `unit`'s texturing for a draw: None when no texture is enabled on
    /// it or the enabled one is incomplete (the unit is then off, as the spec says).
    fn unit_texturing(&self, unit: usize) -> Option<crate::fragment::texture::Texturing> {
        let (dim, object) = self.enabled_texture(unit)?;
        let levels = object.complete_faces(dim)?;
        // An image lent whole to the draw framebuffer (`state::fbo`) has no values here
        // meanwhile: sampling what is being drawn is undefined (GL 3.0 §4.4.3), and the
        // unit is off for it.
        let lent = |i: &crate::texture::TexImage| match &i.depth_values {
            Some(z) => z.is_empty(),
            None => i.texels.is_empty() && i.blocks.is_none(),
        };
        if levels.iter().flatten().any(lent) {
            return None;
        }
        let state = &self.state.texture.units[unit];
        let env = crate::fragment::texture::Env {
            mode: state.env_mode,
            color: state.env_color,
            lod_bias: state.lod_bias,
            combine: (state.env_mode == GL_COMBINE).then_some(state.combine),
        };
        crate::fragment::texture::Texturing::new(
            unit,
            dim,
            levels,
            &object.params,
            env,
            self.y_axis(),
        )
    }

    /// A draw's texturing: every unit that textures, in order; None when none does.
    pub fn texturing(&self) -> Option<Stages> {
        let units = (0..UNITS)
            .filter(|&u| self.state.caps.unit_textures(u))
            .filter_map(|u| self.unit_texturing(u))
            .collect();
        Stages::new(units)
    }

    /// The texture the active unit's binding of `dim` names (for queries).
    pub fn texture_binding(&self, dim: Dim) -> u32 {
        self.unit().bound[dim as usize]
    }
}

/// The parameters a rectangle texture refuses (ARB_texture_rectangle, as Mesa's
/// `set_tex_parameteri`): a mipmap minification filter or a repeating wrap mode is
/// GL_INVALID_ENUM, a base level other than 0 GL_INVALID_OPERATION, a maximum level
/// above 0 GL_INVALID_VALUE (but for the value it has: Mesa returns before its checks
/// when a parameter does not change). Other targets refuse none of these here.
fn check_rect_parameter(dim: Dim, params: &TexParams, pname: GLenum, v: f32) -> GlResult {
    if !dim.is_rect() {
        return Ok(());
    }
    let e = v as GLenum;
    match pname {
        GL_TEXTURE_MIN_FILTER if !matches!(e, GL_NEAREST | GL_LINEAR) => {
            bad_enum("rectangle texture minification filter", e)
        }
        GL_TEXTURE_WRAP_S | GL_TEXTURE_WRAP_T | GL_TEXTURE_WRAP_R
            if matches!(e, GL_REPEAT | GL_MIRRORED_REPEAT) =>
        {
            bad_enum("rectangle texture wrap mode", e)
        }
        GL_TEXTURE_BASE_LEVEL if v.round() != 0.0 => {
            Err(invalid_operation("a rectangle texture's base level is 0"))
        }
        GL_TEXTURE_MAX_LEVEL if v.round() > 0.0 && v.round() as i32 != params.max_level => {
            Err(invalid_value("a rectangle texture's maximum level is 0"))
        }
        _ => Ok(()),
    }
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

/// A GL_TEXTURE_SWIZZLE_* value (given as a float by the boundary): the component or
/// constant, or GL_INVALID_ENUM (Mesa's `comp_to_swizzle`).
fn swizzle_source(v: f32) -> GlResult<GLenum> {
    match v as GLenum {
        e @ (GL_RED | GL_GREEN | GL_BLUE | GL_ALPHA | GL_ZERO | GL_ONE) => Ok(e),
        e => bad_enum("texture swizzle", e),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pixels::PixelStore;
    use crate::state::tex_image::ClientImage;
    use crate::state::Visual;

    fn rgba_image(w: i32, h: i32, data: &[u8]) -> ClientImage<'_> {
        ClientImage {
            width: w,
            height: h,
            depth: 1,
            three_d: false,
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
    fn base_and_max_level_choose_the_levels_a_mipmap_uses() {
        let mut c = Context::new(Visual::default());
        let px = [255u8; 64];
        // Levels 1 (4x4), 2 and 3 (1x1); no level 0.
        for (level, size) in [(1, 4), (2, 2), (3, 1)] {
            let image = rgba_image(size, size, &px);
            c.tex_image(Dim::Two, GL_TEXTURE_2D, level, GL_RGBA as i32, 0, &image)
                .unwrap();
        }
        let levels = |c: &Context| {
            (c.bound_texture(Dim::Two).complete_levels())
                .map(|l| l.iter().map(|i| i.width).collect::<Vec<_>>())
        };
        let set = |c: &mut Context, pname, v: f32| c.tex_parameter(GL_TEXTURE_2D, pname, &[v]);
        assert_eq!(levels(&c), None, "no base level image");
        set(&mut c, GL_TEXTURE_BASE_LEVEL, 1.0).unwrap();
        assert_eq!(levels(&c), Some(vec![4, 2, 1]));
        set(&mut c, GL_TEXTURE_MAX_LEVEL, 2.0).unwrap();
        assert_eq!(levels(&c), Some(vec![4, 2]), "up to the maximum level");
        set(&mut c, GL_TEXTURE_BASE_LEVEL, 2.6).unwrap();
        assert_eq!(levels(&c), None, "2.6 rounds to 3, above the maximum level");
        set(&mut c, GL_TEXTURE_MAX_LEVEL, 1000.0).unwrap();
        assert_eq!(levels(&c), Some(vec![1]));
        set(&mut c, GL_TEXTURE_MAX_LEVEL, 0.0).unwrap();
        assert_eq!(levels(&c), None, "base level above the maximum");
        let error = set(&mut c, GL_TEXTURE_BASE_LEVEL, -1.0).unwrap_err();
        assert_eq!(error.code, GL_INVALID_VALUE);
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
    fn depth_images_and_their_errors() {
        let mut c = Context::new(Visual::default());
        let data: Vec<u8> = [0u16, 0x8000, 0xFFFF, 1]
            .iter()
            .flat_map(|v| v.to_ne_bytes())
            .collect();
        let mut image = rgba_image(2, 2, &data);
        image.format = GL_DEPTH_COMPONENT;
        image.ty = GL_UNSIGNED_SHORT;
        let depth16 = GL_DEPTH_COMPONENT16 as i32;
        c.tex_image(Dim::Two, GL_TEXTURE_2D, 0, depth16, 0, &image)
            .unwrap();
        let stored = c.bound_texture(Dim::Two).level(0).unwrap();
        assert_eq!(
            stored.depth_values.as_deref(),
            Some(&vec![0, 0x8000, 0xFFFF, 1])
        );
        let size = c.get_tex_level_parameter(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE);
        assert_eq!(size.unwrap(), 16);
        let rgba = GL_RGBA as i32;
        let error = c.tex_image(Dim::Two, GL_TEXTURE_2D, 0, rgba, 0, &image);
        assert_eq!(error.unwrap_err().code, GL_INVALID_OPERATION);
        let three_d = ClientImage {
            three_d: true,
            ..image
        };
        let error = c.tex_image(Dim::Three, GL_TEXTURE_3D, 0, depth16, 0, &three_d);
        assert_eq!(error.unwrap_err().code, GL_INVALID_OPERATION);
        let mode =
            |c: &mut Context, pname, v: GLenum| c.tex_parameter(GL_TEXTURE_2D, pname, &[v as f32]);
        assert!(mode(&mut c, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY).is_ok());
        let bad = mode(&mut c, GL_DEPTH_TEXTURE_MODE, GL_RGBA).unwrap_err();
        assert_eq!(bad.code, GL_INVALID_ENUM);
        assert!(mode(&mut c, GL_TEXTURE_COMPARE_FUNC, GL_NEVER).is_ok());
        let bad = mode(&mut c, GL_TEXTURE_COMPARE_MODE, GL_LEQUAL).unwrap_err();
        assert_eq!(bad.code, GL_INVALID_ENUM);
        let (v, _) = c
            .get_tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC)
            .unwrap();
        assert_eq!(v, vec![GL_NEVER as f32]);
    }

    #[test]
    fn rectangles_have_one_level_and_refuse_mipmaps_and_repeats() {
        let mut c = Context::new(Visual::default());
        let px = [255u8; 4 * 6];
        let name = c.gen_textures(1).unwrap()[0];
        c.bind_texture(GL_TEXTURE_RECTANGLE, name).unwrap();
        let p = c.bound_texture(Dim::Rect).params;
        assert_eq!(
            (p.min_filter, p.wrap_s, p.wrap_t),
            (GL_LINEAR, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE)
        );
        assert_eq!(
            c.textures.defaults[Dim::Rect as usize].params.wrap_r,
            GL_CLAMP_TO_EDGE
        );
        let image = rgba_image(3, 2, &px);
        let level1 = c.tex_image(Dim::Two, GL_TEXTURE_RECTANGLE, 1, GL_RGBA as i32, 0, &image);
        assert_eq!(level1.unwrap_err().code, GL_INVALID_VALUE);
        let bordered = c.tex_image(Dim::Two, GL_TEXTURE_RECTANGLE, 0, GL_RGBA as i32, 1, &image);
        assert_eq!(bordered.unwrap_err().code, GL_INVALID_VALUE);
        c.tex_image(Dim::Two, GL_TEXTURE_RECTANGLE, 0, GL_RGBA as i32, 0, &image)
            .unwrap();
        let set = |c: &mut Context, pname, v: GLenum| {
            c.tex_parameter(GL_TEXTURE_RECTANGLE, pname, &[v as f32])
                .map_err(|e| e.code)
        };
        assert_eq!(
            set(&mut c, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST),
            Err(GL_INVALID_ENUM)
        );
        assert_eq!(
            set(&mut c, GL_TEXTURE_WRAP_T, GL_REPEAT),
            Err(GL_INVALID_ENUM)
        );
        assert_eq!(
            set(&mut c, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT),
            Err(GL_INVALID_ENUM)
        );
        assert_eq!(
            set(&mut c, GL_TEXTURE_BASE_LEVEL, 1),
            Err(GL_INVALID_OPERATION)
        );
        assert_eq!(set(&mut c, GL_TEXTURE_MAX_LEVEL, 1), Err(GL_INVALID_VALUE));
        assert_eq!(set(&mut c, GL_TEXTURE_WRAP_S, GL_CLAMP), Ok(()));
        // The rectangle wins over 2D, 3D over the rectangle.
        c.enable(GL_TEXTURE_2D, true).unwrap();
        c.enable(GL_TEXTURE_RECTANGLE, true).unwrap();
        assert_eq!(c.enabled_texture(0).map(|(d, _)| d), Some(Dim::Rect));
        assert!(c.texturing().is_some(), "complete without mipmaps");
        c.enable(GL_TEXTURE_3D, true).unwrap();
        assert_eq!(c.enabled_texture(0).map(|(d, _)| d), Some(Dim::Three));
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
