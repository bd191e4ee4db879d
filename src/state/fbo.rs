//! Framebuffer and renderbuffer objects (ARB_framebuffer_object, GL 3.0's, with the
//! EXT_framebuffer_object names): their names, storage, attachments, completeness and the
//! draw and read bindings, with Mesa 22.3's errors and reported sizes.
//!
//! How drawing reaches an object: the renderer draws into one `Framebuffer`. Binding a
//! complete framebuffer object for drawing *lends* its attachments' storage to a
//! `Framebuffer` made of them (the vectors move; nothing is copied) and puts it in the
//! renderer; the window's framebuffer waits in [`Objects::window`] until framebuffer 0 is
//! bound again. Every command that changes or reads an attachment's storage from outside
//! takes it back first ([`Context::reclaim_draw`]) and lends it again after
//! ([`Context::lend_draw`]), so an attachment's pixels live in exactly one place. A read
//! framebuffer that is not the draw framebuffer is made the renderer's for the length of
//! the read ([`Context::with_read_framebuffer`]), so every read path reads "the
//! renderer's framebuffer" whatever is bound.
//!
//! Storage is what softgl's framebuffer holds: colour as RGBA8 (without alpha for base
//! formats without it: alpha reads 1 and is not written), depth of 16, 24 or 32 bits,
//! stencil of 8. Mesa's llvmpipe stores colour formats of other sizes in as many bits
//! (GL_RGBA4 in 4, GL_RGB16 in 16); softgl keeps them in 8 and reports 8, which the spec
//! allows ("as closely as possible"); their low bits can differ from Mesa's.

use super::buffers::gen_names;
use super::draw::DrawBuffers;
use super::texture::{TextureObject, MAX_3D_TEXTURE_SIZE, MAX_LEVELS};
use super::{bad_enum, invalid_operation, invalid_value, Context, GlResult};
use crate::enums::*;
use crate::framebuffer::{
    ColorBuffer, ColorSamples, DepthBuffer, Framebuffer, Multisample, SamplePlane,
};
use crate::memory::{self, OutOfMemory};
use crate::texture::FLOAT_DEPTH;
use crate::texture::{Base, Dim};
use crate::types::GLenum;
use std::collections::HashMap;
use std::sync::Arc;

/// GL_MAX_COLOR_ATTACHMENTS, as Mesa's llvmpipe offers them.
pub const MAX_COLOR_ATTACHMENTS: usize = 8;
/// GL_MAX_RENDERBUFFER_SIZE (Mesa's llvmpipe: 16384).
pub const MAX_RENDERBUFFER_SIZE: i32 = 16384;

/// The id of a renderbuffer object: attachments hold ids, not names, so a deleted
/// renderbuffer stays attached to framebuffers that are not bound (GL 3.0 §4.4.2.1)
/// while its name is free again. Ids are never reused.
pub type RenderbufferId = u64;

/// What a renderbuffer's internal format stores, and the sizes Mesa reports for it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RenderbufferFormat {
    pub kind: Kind,
    /// GL_RENDERBUFFER_{RED,GREEN,BLUE,ALPHA,DEPTH,STENCIL}_SIZE.
    pub bits: [u8; 6],
}

/// The base format of an attachment.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Color { alpha: bool },
    Depth,
    Stencil,
    DepthStencil,
}

impl RenderbufferFormat {
    /// glRenderbufferStorage's `internalformat`, or None when it is not one (Mesa's
    /// `_mesa_base_fbo_format` for a compatibility context without ARB_texture_rg and
    /// float formats, which softgl does not offer).
    pub fn from_gl(format: GLenum) -> Option<Self> {
        let color = |alpha: bool, bits: [u8; 4]| RenderbufferFormat {
            kind: Kind::Color { alpha },
            bits: [bits[0], bits[1], bits[2], bits[3], 0, 0],
        };
        // softgl stores 8 bits a colour channel (see the module doc).
        let rgb = color(false, [8, 8, 8, 0]);
        let rgba = color(true, [8, 8, 8, 8]);
        Some(match format {
            GL_RGB | GL_R3_G3_B2 | GL_RGB4 | GL_RGB5 | GL_RGB8 | GL_RGB10 | GL_RGB12 | GL_RGB16 => {
                rgb
            }
            GL_RGBA | GL_RGBA2 | GL_RGBA4 | GL_RGB5_A1 | GL_RGBA8 | GL_RGB10_A2 | GL_RGBA12
            | GL_RGBA16 => rgba,
            // Luminance and intensity have no renderbuffer size query: Mesa reports 0
            // for every channel but alpha.
            GL_ALPHA
            | GL_ALPHA4
            | GL_ALPHA8
            | GL_ALPHA12
            | GL_ALPHA16
            | GL_LUMINANCE_ALPHA
            | GL_LUMINANCE4_ALPHA4
            | GL_LUMINANCE6_ALPHA2
            | GL_LUMINANCE8_ALPHA8
            | GL_LUMINANCE12_ALPHA4
            | GL_LUMINANCE12_ALPHA12
            | GL_LUMINANCE16_ALPHA16 => color(true, [0, 0, 0, 8]),
            GL_LUMINANCE | GL_LUMINANCE4 | GL_LUMINANCE8 | GL_LUMINANCE12 | GL_LUMINANCE16
            | GL_INTENSITY | GL_INTENSITY4 | GL_INTENSITY8 | GL_INTENSITY12 | GL_INTENSITY16 => {
                color(false, [0; 4])
            }
            GL_DEPTH_COMPONENT | GL_DEPTH_COMPONENT24 => depth(24),
            GL_DEPTH_COMPONENT16 => depth(16),
            GL_DEPTH_COMPONENT32 => depth(32),
            GL_STENCIL_INDEX | GL_STENCIL_INDEX1 | GL_STENCIL_INDEX4 | GL_STENCIL_INDEX8
            | GL_STENCIL_INDEX16 => RenderbufferFormat {
                kind: Kind::Stencil,
                bits: [0, 0, 0, 0, 0, 8],
            },
            GL_DEPTH_STENCIL | GL_DEPTH24_STENCIL8 => RenderbufferFormat {
                kind: Kind::DepthStencil,
                bits: [0, 0, 0, 0, 24, 8],
            },
            // ARB_depth_buffer_float: Z32_FLOAT and Z32_FLOAT_S8X24_UINT (the depth
            // size [`FLOAT_DEPTH`], 32 to the queries).
            GL_DEPTH_COMPONENT32F => depth(FLOAT_DEPTH),
            GL_DEPTH32F_STENCIL8 => RenderbufferFormat {
                kind: Kind::DepthStencil,
                bits: [0, 0, 0, 0, FLOAT_DEPTH, 8],
            },
            _ => return None,
        })
    }

    fn depth_bits(&self) -> u32 {
        self.bits[4].into()
    }
}

fn depth(bits: u8) -> RenderbufferFormat {
    RenderbufferFormat {
        kind: Kind::Depth,
        bits: [0, 0, 0, 0, bits, 0],
    }
}

/// An attachment's pixels.
#[derive(Debug)]
enum Storage {
    Color(Vec<[u8; 4]>),
    Depth(DepthBuffer),
    Stencil(Vec<u8>),
    DepthStencil(DepthBuffer, Vec<u8>),
}

#[derive(Debug)]
pub struct Renderbuffer {
    pub name: u32,
    pub width: usize,
    pub height: usize,
    /// As given to glRenderbufferStorage (GL_RGBA before the first).
    pub internal_format: GLenum,
    pub format: Option<RenderbufferFormat>,
    /// GL_RENDERBUFFER_SAMPLES: 0, or [`Multisample::SAMPLES`].
    pub samples: usize,
    /// None before the first glRenderbufferStorage, or while lent to the renderer.
    storage: Option<Storage>,
    /// A multisample renderbuffer's samples after the first (`storage` holds the
    /// first), lent with it.
    more_samples: Vec<Storage>,
}

/// What an attachment point holds: a renderbuffer, or one image of a texture.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Attachment {
    Renderbuffer(RenderbufferId),
    Texture(TextureImage),
}

/// A texture image attached: the object's name, its image's
/// [`TextureObject::slot`] (face and level) and, for a 3D texture, the slice.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TextureImage {
    pub name: u32,
    pub slot: usize,
    pub layer: usize,
}

/// What an attachment is, as completeness and the size queries see it.
#[derive(Clone, Copy, Debug)]
struct Described {
    width: usize,
    height: usize,
    /// None: not renderable (a compressed texture image).
    kind: Option<Kind>,
    /// R, G, B, A, depth, stencil bits.
    bits: [u8; 6],
    /// GL_RENDERBUFFER_SAMPLES (0 for textures).
    samples: usize,
}

/// A framebuffer object's state.
#[derive(Debug)]
pub struct FramebufferObject {
    pub color: [Option<Attachment>; MAX_COLOR_ATTACHMENTS],
    pub depth: Option<Attachment>,
    pub stencil: Option<Attachment>,
    /// glDrawBuffers' and glReadBuffer's settings, the framebuffer's own state.
    pub draw_buffers: DrawBuffers,
    pub read_buffer: GLenum,
    /// The colour buffer drawing writes into when the draw buffer is GL_NONE (nothing is
    /// written to it: the colour mask is off); kept so a depth-only framebuffer is not
    /// given a new one at every bind.
    scratch: Vec<[u8; 4]>,
    /// While lent: the half of a depth-stencil renderbuffer attached at one point only
    /// (its depth at the depth point: its stencil waits here, and the other way round).
    spare_depth: Option<DepthBuffer>,
    spare_stencil: Option<Vec<u8>>,
    /// While lent: the whole values of attachments larger than the framebuffer (cut to
    /// the common size), so what lies outside it is kept when the cut part comes back.
    uncut: Uncut,
}

/// The whole values of the attachments [`cut`] cut, one buffer of each kind.
#[derive(Debug, Default)]
struct Uncut {
    /// Per colour buffer drawn, in order.
    colors: Vec<Option<Vec<[u8; 4]>>>,
    depth: Option<Vec<u32>>,
    stencil: Option<Vec<u8>>,
}

impl Default for FramebufferObject {
    fn default() -> Self {
        FramebufferObject {
            color: [None; MAX_COLOR_ATTACHMENTS],
            depth: None,
            stencil: None,
            draw_buffers: DrawBuffers::one(GL_COLOR_ATTACHMENT0),
            read_buffer: GL_COLOR_ATTACHMENT0,
            scratch: Vec::new(),
            spare_depth: None,
            spare_stencil: None,
            uncut: Uncut::default(),
        }
    }
}

impl FramebufferObject {
    /// The attachment at a colour point named by a draw or read buffer.
    fn color_at(&self, buffer: GLenum) -> Option<Attachment> {
        let i = buffer.checked_sub(GL_COLOR_ATTACHMENT0)? as usize;
        self.color.get(i).copied().flatten()
    }

    /// The attachments the colour buffers `buffers` name, in order, each once (a point
    /// with nothing attached is left out: Mesa writes nothing there): the colour
    /// buffers, 0, 1, …, of the framebuffer made of the object for them.
    /// No allocation: the draws ask for their count ([`Context::drawn_attachments`]).
    fn colors_at<'a>(&'a self, buffers: &'a DrawBuffers) -> impl Iterator<Item = Attachment> + 'a {
        let at = move |i: usize| self.color_at(buffers.0[i]);
        (0..buffers.0.len()).filter_map(move |i| {
            let a = at(i)?;
            (0..i).all(|j| at(j) != Some(a)).then_some(a)
        })
    }

    fn attachments(&self) -> impl Iterator<Item = Attachment> + '_ {
        self.color
            .iter()
            .chain([&self.depth, &self.stencil])
            .flatten()
            .copied()
    }

    fn renderbuffers(&self) -> impl Iterator<Item = RenderbufferId> + '_ {
        self.attachments().filter_map(|a| match a {
            Attachment::Renderbuffer(id) => Some(id),
            Attachment::Texture(_) => None,
        })
    }

    /// Every attachment point holding `a` made empty.
    fn detach(&mut self, a: Attachment) {
        for slot in self
            .color
            .iter_mut()
            .chain([&mut self.depth, &mut self.stencil])
        {
            if *slot == Some(a) {
                *slot = None;
            }
        }
    }
}

/// Where the draw and read bindings point (0: the window's framebuffer).
#[derive(Debug, Default)]
pub struct Objects {
    renderbuffers: HashMap<RenderbufferId, Renderbuffer>,
    renderbuffer_names: HashMap<u32, Option<RenderbufferId>>,
    last_id: RenderbufferId,
    max_renderbuffer_name: u32,
    /// Framebuffer objects by name: None until first bound.
    framebuffers: HashMap<u32, Option<FramebufferObject>>,
    max_framebuffer_name: u32,
    pub draw: u32,
    pub read: u32,
    /// GL_RENDERBUFFER's binding, by name.
    pub renderbuffer: u32,
    /// The window's framebuffer while a framebuffer object is bound for drawing.
    window: Option<Framebuffer>,
    /// The window's glDrawBuffer and glReadBuffer while a framebuffer object's are the
    /// state's.
    window_buffers: Option<(DrawBuffers, GLenum)>,
    /// The framebuffer object whose attachments the renderer holds (see the module doc).
    lent: Option<u32>,
}

impl Objects {
    fn object(&self, name: u32) -> Option<&FramebufferObject> {
        self.framebuffers.get(&name).and_then(Option::as_ref)
    }

    fn object_mut(&mut self, name: u32) -> Option<&mut FramebufferObject> {
        self.framebuffers.get_mut(&name).and_then(Option::as_mut)
    }

    /// Whether `name` was generated or bound as a renderbuffer and not deleted.
    pub fn has_renderbuffer_name(&self, name: u32) -> bool {
        name != 0 && self.renderbuffer_names.contains_key(&name)
    }

    /// Whether `name` was generated or bound as a framebuffer and not deleted.
    pub fn has_framebuffer_name(&self, name: u32) -> bool {
        name != 0 && self.framebuffers.contains_key(&name)
    }

    fn renderbuffer_id(&self, name: u32) -> Option<RenderbufferId> {
        self.renderbuffer_names.get(&name).copied().flatten()
    }

    /// Drops renderbuffer `id` once no name and no framebuffer object refers to it (a
    /// deleted renderbuffer lives on while attached somewhere).
    fn drop_if_unreferenced(&mut self, id: RenderbufferId) {
        let named = self.renderbuffer_names.values().any(|&n| n == Some(id));
        let attached = self
            .framebuffers
            .values()
            .flatten()
            .any(|f| f.renderbuffers().any(|a| a == id));
        if !named && !attached {
            self.renderbuffers.remove(&id);
        }
    }

    /// The renderbuffer object GL_RENDERBUFFER is bound to.
    fn bound_renderbuffer(&mut self) -> Option<&mut Renderbuffer> {
        let id = self.renderbuffer_id(self.renderbuffer)?;
        self.renderbuffers.get_mut(&id)
    }

    /// Whether reads come from the buffer drawing writes (or, for the window, from its
    /// own buffers): the same framebuffer, and for an object the same attachment, drawn
    /// alone.
    pub fn reads_drawn(&self, read_buffer: GLenum, draw_buffers: &DrawBuffers) -> bool {
        self.read == self.draw && (self.read == 0 || draw_buffers.only() == Some(read_buffer))
    }

    /// Whether a framebuffer object is bound for drawing.
    pub fn drawing_to_object(&self) -> bool {
        self.draw != 0
    }
}

/// A buffer of `width`-wide rows cut to its first `size.1` rows of `size.0` pixels
/// (moved when it already is that size), and the whole values when they were cut, for
/// [`uncut`].
fn cut<T: Copy>(
    values: Vec<T>,
    width: usize,
    size: (usize, usize),
) -> Result<(Vec<T>, Option<Vec<T>>), OutOfMemory> {
    let (w, h) = size;
    if width == w && values.len() == w * h {
        return Ok((values, None));
    }
    let mut out = memory::with_capacity(w * h)?;
    for row in values.chunks(width.max(1)).take(h) {
        out.extend_from_slice(&row[..w.min(row.len())]);
    }
    Ok((out, Some(values)))
}

/// Writes `values` back into a texture image's `stored` values from texel `start`
/// (the layer a framebuffer lent), as far as both reach.
fn put_back<T: Copy>(stored: &mut Option<Arc<Vec<T>>>, start: usize, values: Vec<T>) {
    if let Some(stored) = stored.as_mut() {
        put_back_values(stored, start, values);
    }
}

/// [`put_back`] of one texture image's values: moved back in when they are the whole
/// image [`lend_values`] moved out (no copy), else copied into place.
fn put_back_values<T: Copy>(stored: &mut Arc<Vec<T>>, start: usize, values: Vec<T>) {
    if start == 0 {
        if let Some(empty) = Arc::get_mut(stored).filter(|v| v.is_empty()) {
            *empty = values;
            return;
        }
    }
    if let Some(dst) = Arc::make_mut(stored).get_mut(start..) {
        let n = dst.len().min(values.len());
        dst[..n].copy_from_slice(&values[..n]);
    }
}

/// `range` of a texture image's values for a framebuffer: moved out when it is the
/// whole image and nothing else holds it (a queued draw sampling the texture would),
/// leaving the image's values empty until [`put_back_values`] (a 4096² shadow map is
/// 64 MB each way, per bind); else copied.
fn lend_values<T: Copy>(
    stored: &mut Arc<Vec<T>>,
    range: std::ops::Range<usize>,
) -> Result<Vec<T>, OutOfMemory> {
    if range.start == 0 && range.end == stored.len() {
        if let Some(values) = Arc::get_mut(stored) {
            return Ok(std::mem::take(values));
        }
    }
    memory::copied(stored.get(range).unwrap_or_default())
}

/// [`cut`]'s inverse: `values` (rows of `size.0`) in a buffer of the attachment's own
/// size `full`: written into the whole values `cut` kept, so the part outside the
/// common size is as it was (Mesa draws into the part only: a mipmap level attached
/// beside a smaller one keeps the rest, measured). 0 there if none were kept.
fn uncut<T: Copy + Default>(
    values: Vec<T>,
    size: (usize, usize),
    full: (usize, usize),
    whole: Option<Vec<T>>,
) -> Vec<T> {
    let (w, h) = size;
    if full == size {
        return values;
    }
    let mut out = whole
        .filter(|v| v.len() == full.0 * full.1)
        .unwrap_or_else(|| vec![T::default(); full.0 * full.1]);
    for (j, row) in values.chunks(w.max(1)).enumerate().take(h.min(full.1)) {
        let n = row.len().min(full.0);
        out[j * full.0..j * full.0 + n].copy_from_slice(&row[..n]);
    }
    out
}

/// The attachment point a glFramebufferRenderbuffer / query `attachment` names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Point {
    Color(usize),
    Depth,
    Stencil,
    DepthStencil,
}

/// GL_COLOR_ATTACHMENT0 + 31, the last colour point GL names.
const LAST_COLOR_POINT: GLenum = GL_COLOR_ATTACHMENT0 + 31;

/// The point `attachment` names: GL_INVALID_ENUM for no point, GL_INVALID_OPERATION
/// for a colour point past GL_MAX_COLOR_ATTACHMENTS (Mesa's `get_attachment`).
fn attachment_point(attachment: GLenum) -> GlResult<Point> {
    Ok(match attachment {
        GL_DEPTH_ATTACHMENT => Point::Depth,
        GL_STENCIL_ATTACHMENT => Point::Stencil,
        GL_DEPTH_STENCIL_ATTACHMENT => Point::DepthStencil,
        a if (GL_COLOR_ATTACHMENT0..=LAST_COLOR_POINT).contains(&a) => {
            let i = (a - GL_COLOR_ATTACHMENT0) as usize;
            if i >= MAX_COLOR_ATTACHMENTS {
                return Err(invalid_operation(format!(
                    "colour attachment {i} is past GL_MAX_COLOR_ATTACHMENTS"
                )));
            }
            Point::Color(i)
        }
        _ => return bad_enum("attachment", attachment),
    })
}

/// A framebuffer target's bindings: (draw, read).
fn target_binds(target: GLenum) -> Option<(bool, bool)> {
    match target {
        GL_FRAMEBUFFER => Some((true, true)),
        GL_DRAW_FRAMEBUFFER => Some((true, false)),
        GL_READ_FRAMEBUFFER => Some((false, true)),
        _ => None,
    }
}

fn invalid_framebuffer_operation(what: &str) -> super::GlError {
    super::GlError::new(
        GL_INVALID_FRAMEBUFFER_OPERATION,
        format!("{what}: the framebuffer is not complete"),
    )
}

impl Context {
    /// What `a` is: its size, kind and bits (None when it names nothing any more).
    fn describe(&self, a: Attachment) -> Option<Described> {
        match a {
            Attachment::Renderbuffer(id) => {
                let rb = self.fbos.renderbuffers.get(&id)?;
                let format = rb.format?;
                Some(Described {
                    width: rb.width,
                    height: rb.height,
                    kind: Some(format.kind),
                    bits: format.bits,
                    samples: rb.samples,
                })
            }
            Attachment::Texture(t) => {
                let image = self.textures.image(t.name, t.slot)?;
                let object = self.textures.object(t.name)?;
                let (face, level) = TextureObject::face_level(t.slot);
                // Mesa: an image after the base level of a texture that is not mipmap
                // complete cannot be rendered to.
                let beyond_base = usize::try_from(object.params.base_level).ok() != Some(level);
                let f = image.format;
                // A 3D texture's slice past its last is not an image (Mesa's
                // `test_attachment_completeness`: GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT).
                let kind = if f.compression.is_some()
                    || beyond_base && !object.mipmap_complete(face)
                    || t.layer >= image.depth
                {
                    None
                } else if f.has_stencil() {
                    Some(Kind::DepthStencil)
                } else if f.is_depth() {
                    Some(Kind::Depth)
                } else {
                    // Intensity has no alpha to draw into: Mesa's base format has no
                    // alpha channel (`_mesa_base_format_has_channel`).
                    Some(Kind::Color {
                        alpha: matches!(f.base, Base::Alpha | Base::LuminanceAlpha | Base::Rgba),
                    })
                };
                let [r, g, b, alpha, _, _] = f.bits;
                Some(Described {
                    width: image.width,
                    height: image.height,
                    kind,
                    bits: [r, g, b, alpha, f.depth, f.stencil],
                    samples: 0,
                })
            }
        }
    }

    /// The read framebuffer's colour as glReadPixels reads it when its read buffer is a
    /// texture image or renderbuffer of an alpha, luminance or intensity format (None
    /// otherwise):
    /// rebased as Mesa's readback rebases such a buffer and glGetTexImage reads such a
    /// texture, luminance and intensity in R alone.
    pub fn rebased_read_color(&mut self) -> GlResult<Option<Vec<[u8; 4]>>> {
        let attached = self
            .fbos
            .object(self.fbos.read)
            .filter(|_| self.fbos.read != 0)
            .and_then(|f| f.color_at(f.read_buffer));
        let base = match attached {
            Some(Attachment::Texture(t)) => {
                self.textures.image(t.name, t.slot).map(|i| i.format.base)
            }
            // A renderbuffer's by its internal format, as Mesa's `_BaseFormat` (measured:
            // a GL_LUMINANCE8_ALPHA8 renderbuffer reads (L, 0, 0, A)).
            Some(Attachment::Renderbuffer(id)) => self
                .fbos
                .renderbuffers
                .get(&id)
                .and_then(|rb| crate::texture::InternalFormat::from_gl(rb.internal_format))
                .map(|f| f.base),
            None => None,
        };
        let Some(base) = base else {
            return Ok(None);
        };
        let rebase: fn([u8; 4]) -> [u8; 4] = match base {
            Base::Alpha => |[_, _, _, a]| [0, 0, 0, a],
            Base::Luminance | Base::Intensity => |[r, ..]| [r, 0, 0, 255],
            Base::LuminanceAlpha => |[r, _, _, a]| [r, 0, 0, a],
            _ => return Ok(None),
        };
        let read = self.read_color_buffer();
        let color = self.renderer.framebuffer().color_buffer(read);
        let mut out = memory::with_capacity(color.len())?;
        out.extend(color.iter().map(|&c| rebase(c)));
        Ok(Some(out))
    }

    /// Whether the draw framebuffer's colour buffers have alpha: the visual's for the
    /// window; for an object, whether one of the attachments drawn has (the others
    /// keep theirs: `Framebuffer::keep_alpha`; none: the visual's too, whose writes
    /// the GL_NONE colour mask drops anyway).
    pub fn draw_has_alpha(&self) -> bool {
        let Some(fbo) = self.fbos.object(self.fbos.draw) else {
            return !self.visual.no_alpha;
        };
        let mut drawn = fbo.colors_at(&self.state.draw_buffers).peekable();
        match drawn.peek() {
            None => !self.visual.no_alpha,
            Some(_) => drawn.any(|a| !self.without_alpha(a)),
        }
    }

    /// Whether `a` is a colour attachment without alpha (its alpha stays as it is).
    fn without_alpha(&self, a: Attachment) -> bool {
        matches!(
            self.describe(a).and_then(|d| d.kind),
            Some(Kind::Color { alpha: false })
        )
    }

    /// GL_RED_BITS .. GL_ALPHA_BITS of the draw framebuffer object: its first draw
    /// buffer's.
    pub fn draw_color_bits(&self) -> [u8; 4] {
        let described = self
            .fbos
            .object(self.fbos.draw)
            .and_then(|f| f.color_at(f.draw_buffers.first()))
            .and_then(|a| self.describe(a));
        match described {
            Some(d) => [d.bits[0], d.bits[1], d.bits[2], d.bits[3]],
            None => [0; 4],
        }
    }

    /// glCheckFramebufferStatus of the object `name` (GL 3.0 §4.4.4.2, in Mesa's order:
    /// attachments, then a missing one).
    pub fn framebuffer_status(&self, name: u32) -> GLenum {
        if name == 0 {
            // The window's: GL_FRAMEBUFFER_UNDEFINED when there is none (a context
            // current without a surface, EGL_KHR_surfaceless_context: a 0×0 buffer).
            let window = self.window_layout();
            if window.width == 0 || window.height == 0 {
                return GL_FRAMEBUFFER_UNDEFINED;
            }
            return GL_FRAMEBUFFER_COMPLETE;
        }
        let Some(fbo) = self.fbos.object(name) else {
            return GL_FRAMEBUFFER_COMPLETE; // a name never bound: nothing to check
        };
        let fits = |a: &Option<Attachment>, ok: &dyn Fn(Kind) -> bool| {
            a.is_none_or(|a| {
                self.describe(a)
                    .is_some_and(|d| d.width > 0 && d.height > 0 && d.kind.is_some_and(ok))
            })
        };
        let color = |k: Kind| matches!(k, Kind::Color { .. });
        let depth = |k: Kind| matches!(k, Kind::Depth | Kind::DepthStencil);
        let stencil = |k: Kind| matches!(k, Kind::Stencil | Kind::DepthStencil);
        if !fbo.color.iter().all(|a| fits(a, &color))
            || !fits(&fbo.depth, &depth)
            || !fits(&fbo.stencil, &stencil)
        {
            return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
        }
        let mut samples = fbo
            .attachments()
            .map(|a| self.describe(a).map_or(0, |d| d.samples));
        let first = samples.next();
        if samples.any(|n| Some(n) != first) {
            return GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE;
        }
        if fbo.attachments().next().is_none() {
            return GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT;
        }
        // No draw or read buffer check: with ARB_ES2_compatibility (llvmpipe has it) Mesa
        // drops GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER and _READ_BUFFER, as GL 4.1 does,
        // and programs made on Mesa count on it; drawing to a point without an attachment
        // writes no colour. (piglit's ext_framebuffer_object-error-handling wants them
        // from a GL without that extension: softgl follows Mesa there.)
        // Mesa's state tracker takes depth and stencil from one buffer only.
        if let (Some(d), Some(s)) = (fbo.depth, fbo.stencil) {
            if d != s {
                return GL_FRAMEBUFFER_UNSUPPORTED;
            }
        }
        GL_FRAMEBUFFER_COMPLETE
    }

    /// The width and height of `a`.
    fn attachment_size(&self, a: Attachment) -> (usize, usize) {
        self.describe(a).map_or((0, 0), |d| (d.width, d.height))
    }

    /// The smallest width and height of the object's attachments (GL 3.0: drawing
    /// covers their intersection).
    fn common_size(&self, fbo: &FramebufferObject) -> (usize, usize) {
        fbo.attachments()
            .map(|a| self.attachment_size(a))
            .fold((usize::MAX, usize::MAX), |(w, h), (aw, ah)| {
                (w.min(aw), h.min(ah))
            })
    }

    /// `a`'s pixels for a framebuffer: a renderbuffer's move out; a texture image's are
    /// copied in the framebuffer's form (colour as the sampler holds it; depth values)
    /// and written back by [`Context::put_storage`].
    fn take_storage(&mut self, a: Attachment) -> Result<Option<Storage>, OutOfMemory> {
        match a {
            Attachment::Renderbuffer(id) => Ok(self
                .fbos
                .renderbuffers
                .get_mut(&id)
                .and_then(|rb| rb.storage.take())),
            Attachment::Texture(t) => {
                let Some(image) = self.textures.image_mut(t.name, t.slot) else {
                    return Ok(None);
                };
                let n = image.width * image.height;
                let range = t.layer * n..(t.layer + 1) * n;
                let bits = image.format.depth.into();
                if let Some(values) = image.depth_values.as_mut() {
                    let depth = DepthBuffer {
                        bits,
                        values: lend_values(values, range.clone())?,
                    };
                    return Ok(Some(match image.stencil_values.as_mut() {
                        Some(s) => Storage::DepthStencil(depth, lend_values(s, range)?),
                        None => Storage::Depth(depth),
                    }));
                }
                Ok(Some(Storage::Color(lend_values(&mut image.texels, range)?)))
            }
        }
    }

    /// Puts what [`Context::take_storage`] took back into `a`.
    fn put_storage(&mut self, a: Attachment, storage: Storage) {
        match a {
            Attachment::Renderbuffer(id) => {
                if let Some(rb) = self.fbos.renderbuffers.get_mut(&id) {
                    rb.storage = Some(storage);
                }
            }
            Attachment::Texture(t) => {
                let Some(image) = self.textures.image_mut(t.name, t.slot) else {
                    return;
                };
                let n = image.width * image.height;
                let start = t.layer * n;
                match storage {
                    Storage::Color(mut pixels) => {
                        // In the texture's form again (alpha 1 without alpha, and so on).
                        let format = image.format;
                        for c in &mut pixels {
                            *c = format.texel(*c);
                        }
                        put_back_values(&mut image.texels, start, pixels);
                    }
                    Storage::Depth(d) => put_back(&mut image.depth_values, start, d.values),
                    Storage::DepthStencil(d, s) => {
                        put_back(&mut image.depth_values, start, d.values);
                        put_back(&mut image.stencil_values, start, s);
                    }
                    // No texture holds stencil alone.
                    Storage::Stencil(_) => {}
                }
            }
        }
    }

    /// How many colour buffers the framebuffer lent for the draw buffers has: the
    /// attachments they name ([`FramebufferObject::colors_at`]); 0 for the window's.
    pub fn drawn_attachments(&self) -> usize {
        self.fbos
            .object(self.fbos.draw)
            .map_or(0, |f| f.colors_at(&self.state.draw_buffers).count())
    }

    /// The read buffer's colour buffer in the framebuffer lent for drawing, when the
    /// read framebuffer is that one and its read buffer one of those drawn.
    pub fn lent_read_color(&self) -> Option<ColorBuffer> {
        let (draw, read) = (self.fbos.draw, self.fbos.read);
        if read != draw || self.fbos.lent != Some(draw) {
            return None;
        }
        let fbo = self.fbos.object(read)?;
        let attached = fbo.color_at(self.state.read_buffer)?;
        let mut drawn = fbo.colors_at(&self.state.draw_buffers);
        drawn.position(|a| a == attached).map(ColorBuffer)
    }

    /// A framebuffer made of the object's storage, its colour buffers the attachments
    /// `buffers` name (draw buffers, or a read buffer alone: [`DrawBuffers::one`]); it
    /// must come back through [`Context::give_back`]. Attachments larger than the
    /// others are cut to the common size (copied, then copied back).
    fn assemble(&mut self, name: u32, buffers: &DrawBuffers) -> Result<Framebuffer, OutOfMemory> {
        let fbo = self.fbos.object(name).expect("a bound framebuffer object");
        let (width, height) = self.common_size(fbo);
        let colors_at: Vec<Attachment> = fbo.colors_at(buffers).collect();
        let (depth_at, stencil_at) = (fbo.depth, fbo.stencil);
        let pixels = width * height;
        let full = |c: &Context, a: Attachment| c.attachment_size(a).0;
        let mut uncut = Uncut::default();
        let mut colors = Vec::with_capacity(colors_at.len().max(1));
        for &a in &colors_at {
            let w = full(self, a);
            match self.take_storage(a)? {
                Some(Storage::Color(v)) => {
                    let (v, whole) = cut(v, w, (width, height))?;
                    uncut.colors.push(whole);
                    colors.push(v);
                }
                other => {
                    if let Some(other) = other {
                        self.put_storage(a, other);
                    }
                    uncut.colors.push(None);
                    colors.push(memory::filled(pixels, [0, 0, 0, 255])?);
                }
            }
        }
        if colors_at.is_empty() {
            let fbo = self.fbos.object_mut(name).expect("bound");
            let mut scratch = std::mem::take(&mut fbo.scratch);
            if scratch.len() != pixels {
                scratch = memory::filled(pixels, [0, 0, 0, 0])?;
            }
            colors.push(scratch);
        }
        let (mut depth, mut stencil) = (None, None);
        let (mut spare_depth, mut spare_stencil) = (None, None);
        let same = depth_at.is_some() && depth_at == stencil_at;
        let points = if same {
            vec![depth_at]
        } else {
            vec![depth_at, stencil_at]
        };
        for (k, a) in points.into_iter().enumerate() {
            let Some(a) = a else { continue };
            let w = full(self, a);
            let at_depth = k == 0 && depth_at == Some(a);
            let mut cut_depth = |d: DepthBuffer| -> Result<DepthBuffer, OutOfMemory> {
                let (values, whole) = cut(d.values, w, (width, height))?;
                uncut.depth = whole;
                Ok(DepthBuffer {
                    bits: d.bits,
                    values,
                })
            };
            let mut cut_stencil = |s: Vec<u8>| -> Result<Vec<u8>, OutOfMemory> {
                let (values, whole) = cut(s, w, (width, height))?;
                uncut.stencil = whole;
                Ok(values)
            };
            match self.take_storage(a)? {
                Some(Storage::Depth(d)) => depth = Some(cut_depth(d)?),
                Some(Storage::Stencil(s)) => stencil = Some(cut_stencil(s)?),
                Some(Storage::DepthStencil(d, s)) if same => {
                    depth = Some(cut_depth(d)?);
                    stencil = Some(cut_stencil(s)?);
                }
                Some(Storage::DepthStencil(d, s)) if at_depth => {
                    depth = Some(cut_depth(d)?);
                    spare_stencil = Some(s);
                }
                Some(Storage::DepthStencil(d, s)) => {
                    stencil = Some(cut_stencil(s)?);
                    spare_depth = Some(d);
                }
                Some(other) => self.put_storage(a, other),
                None => {}
            }
        }
        let fbo = self.fbos.object_mut(name).expect("bound");
        fbo.spare_depth = spare_depth;
        fbo.spare_stencil = spare_stencil;
        fbo.uncut = uncut;
        let (planes, color_samples) =
            self.take_samples(&colors_at, depth_at.or(stencil_at), pixels);
        let mut colors = colors.into_iter();
        let first = colors.next().expect("one colour buffer at least");
        // The buffers after the first, each with its samples (none: single-sample).
        let rest = colors.zip(color_samples).collect();
        let mut fb =
            Framebuffer::from_parts(width, height, first, depth, stencil).with_colors(rest);
        fb.more_samples = planes;
        fb.keep_alpha = colors_at.iter().map(|&a| self.without_alpha(a)).collect();
        Ok(fb)
    }

    /// The samples after the first of a multisample object's colour attachments
    /// `colors_at` and depth-stencil attachment `depth_at`: the planes of its
    /// framebuffer (`pixels` each; renderbuffers of one size, the only multisample
    /// attachments) with the first colour attachment's samples, and each other colour
    /// attachment's. Empty for a single-sample object.
    fn take_samples(
        &mut self,
        colors_at: &[Attachment],
        depth_at: Option<Attachment>,
        pixels: usize,
    ) -> (Vec<SamplePlane>, Vec<ColorSamples>) {
        let mut take = |a: Option<Attachment>| match a {
            Some(Attachment::Renderbuffer(id)) => self
                .fbos
                .renderbuffers
                .get_mut(&id)
                .map(|rb| std::mem::take(&mut rb.more_samples))
                .unwrap_or_default(),
            _ => Vec::new(),
        };
        let depths = take(depth_at);
        let colors: Vec<Vec<Storage>> = colors_at.iter().map(|&a| take(Some(a))).collect();
        let n = colors
            .iter()
            .map(Vec::len)
            .chain([depths.len()])
            .max()
            .unwrap_or(0);
        let color_plane = |samples: Option<Storage>| match samples {
            Some(Storage::Color(c)) => c,
            // No colour attachment drawn: samples of nothing.
            _ => vec![[0, 0, 0, 0]; pixels],
        };
        let mut colors = colors.into_iter();
        let mut first = colors.next().unwrap_or_default().into_iter();
        let mut depths = depths.into_iter();
        let planes = (0..n)
            .map(|_| {
                let color = color_plane(first.next());
                let (depth, stencil) = match depths.next() {
                    Some(Storage::Depth(d)) => (Some(d), None),
                    Some(Storage::Stencil(s)) => (None, Some(s)),
                    Some(Storage::DepthStencil(d, s)) => (Some(d), Some(s)),
                    _ => (None, None),
                };
                SamplePlane {
                    color,
                    depth,
                    stencil,
                }
            })
            .collect();
        let others = colors
            .map(|samples| {
                let mut samples = samples.into_iter();
                (0..n).map(|_| color_plane(samples.next())).collect()
            })
            .collect();
        (planes, others)
    }

    /// Puts the samples [`Context::take_samples`] made back into the attachments:
    /// `planes` (the first colour buffer's and depth-stencil's), `others` (each other
    /// colour buffer's).
    fn give_back_samples(
        &mut self,
        (planes, others): (Vec<SamplePlane>, Vec<ColorSamples>),
        colors_at: &[Attachment],
        depth_at: Option<Attachment>,
    ) {
        let mut colors = Vec::with_capacity(planes.len());
        let mut depths = Vec::with_capacity(planes.len());
        for plane in planes {
            colors.push(Storage::Color(plane.color));
            depths.push(match (plane.depth, plane.stencil) {
                (Some(d), Some(s)) => Storage::DepthStencil(d, s),
                (Some(d), None) => Storage::Depth(d),
                (None, Some(s)) => Storage::Stencil(s),
                (None, None) => continue,
            });
        }
        let mut put = |a: Option<Attachment>, samples: Vec<Storage>| {
            if let Some(Attachment::Renderbuffer(id)) = a {
                if let Some(rb) = self.fbos.renderbuffers.get_mut(&id) {
                    if !samples.is_empty() {
                        rb.more_samples = samples;
                    }
                }
            }
        };
        put(colors_at.first().copied(), colors);
        for (&a, samples) in colors_at.iter().skip(1).zip(others) {
            put(Some(a), samples.into_iter().map(Storage::Color).collect());
        }
        put(depth_at, depths);
    }

    /// Puts the storage of a framebuffer [`Context::assemble`] made for `buffers` back
    /// into the object's attachments.
    fn give_back(&mut self, name: u32, buffers: &DrawBuffers, mut fb: Framebuffer) {
        let Some(fbo) = self.fbos.object_mut(name) else {
            return;
        };
        let colors_at: Vec<Attachment> = fbo.colors_at(buffers).collect();
        let (depth_at, stencil_at) = (fbo.depth, fbo.stencil);
        // Buffer 0 selected first: the planes' colours are its samples.
        let others = fb.take_color_samples();
        let planes = std::mem::take(&mut fb.more_samples);
        if !planes.is_empty() {
            self.give_back_samples((planes, others), &colors_at, depth_at.or(stencil_at));
        }
        let Some(fbo) = self.fbos.object_mut(name) else {
            return;
        };
        let (spare_depth, spare_stencil) = (fbo.spare_depth.take(), fbo.spare_stencil.take());
        let whole = std::mem::take(&mut fbo.uncut);
        let size = (fb.width, fb.height);
        let (colors, depth, stencil) = fb.into_parts();
        if colors_at.is_empty() {
            if let (Some(fbo), Some(color)) =
                (self.fbos.object_mut(name), colors.into_iter().next())
            {
                fbo.scratch = color;
            }
        } else {
            let mut wholes = whole.colors.into_iter();
            for (a, color) in colors_at.into_iter().zip(colors) {
                let full = self.attachment_size(a);
                let kept = wholes.next().flatten();
                self.put_storage(a, Storage::Color(uncut(color, size, full, kept)));
            }
        }
        let restore = |d: DepthBuffer, full| DepthBuffer {
            bits: d.bits,
            values: uncut(d.values, size, full, whole.depth),
        };
        if let Some(a) = depth_at.filter(|_| depth_at == stencil_at) {
            let full = self.attachment_size(a);
            if let (Some(d), Some(s)) = (depth, stencil) {
                self.put_storage(
                    a,
                    Storage::DepthStencil(restore(d, full), uncut(s, size, full, whole.stencil)),
                );
            }
            return;
        }
        if let (Some(a), Some(d)) = (depth_at, depth) {
            let full = self.attachment_size(a);
            let d = restore(d, full);
            let back = match spare_stencil {
                Some(s) => Storage::DepthStencil(d, s),
                None => Storage::Depth(d),
            };
            self.put_storage(a, back);
        }
        if let (Some(a), Some(s)) = (stencil_at, stencil) {
            let full = self.attachment_size(a);
            let s = uncut(s, size, full, whole.stencil);
            let back = match spare_depth {
                Some(d) => Storage::DepthStencil(d, s),
                None => Storage::Stencil(s),
            };
            self.put_storage(a, back);
        }
    }

    /// The window's framebuffer, wherever it is (in the renderer, or waiting while a
    /// framebuffer object is drawn into): what the window system presents and resizes.
    pub fn window_framebuffer(&mut self) -> &mut Framebuffer {
        match self.fbos.window.as_mut() {
            Some(fb) => fb,
            None => self.renderer.framebuffer(),
        }
    }

    /// Puts a new window framebuffer in place (a resize).
    pub fn replace_window_framebuffer(&mut self, fb: Framebuffer) {
        match self.fbos.window.as_mut() {
            Some(window) => *window = fb,
            None => self.renderer.replace_framebuffer(fb),
        }
    }

    /// Takes the lent storage back from the renderer (which then holds the window's
    /// framebuffer, or an empty one), so attachments can change or be read.
    pub(super) fn reclaim_draw(&mut self) {
        self.reclaim_draw_from(self.state.draw_buffers);
    }

    /// [`Context::reclaim_draw`] of storage lent for the draw buffers `draw_buffers`.
    fn reclaim_draw_from(&mut self, draw_buffers: DrawBuffers) {
        if let Some(name) = self.fbos.lent.take() {
            let fb = self.renderer.take_framebuffer();
            self.give_back(name, &draw_buffers, fb);
        }
    }

    /// Puts the draw binding's framebuffer in the renderer: the window's, or the bound
    /// object's storage when it is complete (else an empty framebuffer: drawing records
    /// GL_INVALID_FRAMEBUFFER_OPERATION and draws nothing).
    pub(super) fn lend_draw(&mut self) -> GlResult {
        let name = self.fbos.draw;
        if name == 0 {
            if let Some(window) = self.fbos.window.take() {
                self.renderer.replace_framebuffer(window);
            }
            return Ok(());
        }
        if self.fbos.window.is_none() {
            self.fbos.window = Some(self.renderer.take_framebuffer());
        }
        if self.fbos.lent.is_some() || self.framebuffer_status(name) != GL_FRAMEBUFFER_COMPLETE {
            return Ok(());
        }
        let fb = self.assemble(name, &self.state.draw_buffers.clone())?;
        self.renderer.replace_framebuffer(fb);
        self.fbos.lent = Some(name);
        Ok(())
    }

    /// [`Context::with_read_framebuffer`] for the commands that read pixels
    /// (glReadPixels, glCopyPixels, glCopyTexImage): GL_INVALID_OPERATION from a
    /// multisample framebuffer object. A multisample window is read (Mesa resolves it).
    pub fn with_pixel_read_framebuffer<R>(
        &mut self,
        what: &str,
        f: impl FnOnce(&mut Context) -> GlResult<R>,
    ) -> GlResult<R> {
        let object = self.fbos.read != 0;
        self.with_read_framebuffer(what, |c| {
            if object && c.renderer.framebuffer().multisampled() {
                // GL 3.0 §4.3.2: pixels are not read from a multisample buffer.
                return Err(invalid_operation(format!(
                    "{what}: the read framebuffer is multisampled (resolve it with glBlitFramebuffer)"
                )));
            }
            f(c)
        })
    }

    /// Runs `f` with the read binding's framebuffer as the renderer's (drawn up to
    /// date), then puts the draw binding's back: every read path reads the renderer's
    /// framebuffer. GL_INVALID_FRAMEBUFFER_OPERATION when the read framebuffer is not
    /// complete.
    pub fn with_read_framebuffer<R>(
        &mut self,
        what: &str,
        f: impl FnOnce(&mut Context) -> GlResult<R>,
    ) -> GlResult<R> {
        let (draw, read) = (self.fbos.draw, self.fbos.read);
        if self.framebuffer_status(read) != GL_FRAMEBUFFER_COMPLETE {
            return Err(invalid_framebuffer_operation(what));
        }
        let read_buffer = self.state.read_buffer;
        let same_color = read == draw && (read == 0 || self.lent_read_color().is_some());
        if same_color {
            return f(self);
        }
        self.reclaim_draw();
        let held = self.renderer.take_framebuffer();
        let source = if read == 0 {
            self.fbos
                .window
                .take()
                .expect("the window's waits while an object draws")
        } else {
            match self.assemble(read, &DrawBuffers::one(read_buffer)) {
                Ok(fb) => fb,
                Err(e) => {
                    self.renderer.replace_framebuffer(held);
                    self.lend_draw()?;
                    return Err(e.into());
                }
            }
        };
        self.renderer.replace_framebuffer(source);
        let result = f(self);
        let source = self.renderer.take_framebuffer();
        if read == 0 {
            self.fbos.window = Some(source);
        } else {
            self.give_back(read, &DrawBuffers::one(read_buffer), source);
        }
        self.renderer.replace_framebuffer(held);
        self.lend_draw()?;
        result
    }

    /// GL_INVALID_FRAMEBUFFER_OPERATION for drawing into an incomplete framebuffer
    /// object (`what` names the command). A complete one is lent to the renderer here if
    /// it is not yet: an object becomes complete by changes that do not lend it (a
    /// texture image given storage while nothing was lent, a level made to exist), and
    /// Mesa checks completeness at the draw, as here.
    pub fn check_draw_framebuffer(&mut self, what: &str) -> GlResult {
        if self.framebuffer_status(self.fbos.draw) != GL_FRAMEBUFFER_COMPLETE {
            return Err(invalid_framebuffer_operation(what));
        }
        if self.fbos.draw != 0 && self.fbos.lent.is_none() {
            self.lend_draw()?;
        }
        Ok(())
    }

    /// glDrawPixels, glBitmap, glCopyPixels and glAccum into an incomplete framebuffer
    /// object: Mesa finds the buffer they write missing first, GL_INVALID_OPERATION
    /// (measured), where other drawing records GL_INVALID_FRAMEBUFFER_OPERATION.
    pub fn check_pixel_framebuffer(&mut self, what: &str) -> GlResult {
        self.check_draw_framebuffer(what)
            .map_err(|_| invalid_operation(format!("{what}: the framebuffer is not complete")))
    }

    /// GL_INVALID_OPERATION for reading colour where the read framebuffer object has
    /// none: its read buffer is GL_NONE or names a point without an attachment.
    pub fn check_read_color(&self, what: &str) -> GlResult {
        let Some(fbo) = self.fbos.object(self.fbos.read) else {
            return Ok(());
        };
        match fbo.color_at(self.state.read_buffer) {
            Some(_) => Ok(()),
            None => Err(invalid_operation(format!(
                "{what}: the read framebuffer has no colour buffer to read"
            ))),
        }
    }

    pub fn gen_renderbuffers(&mut self, n: i32) -> GlResult<Vec<u32>> {
        self.outside_begin_end()?;
        let objects = &mut self.fbos;
        gen_names(
            &mut objects.renderbuffer_names,
            &mut objects.max_renderbuffer_name,
            n,
        )
    }

    /// glDeleteRenderbuffers: a renderbuffer attached to the bound framebuffers is
    /// detached from them first; other attachments keep the object.
    pub fn delete_renderbuffers(&mut self, names: &[u32]) -> GlResult {
        self.outside_begin_end()?;
        self.reclaim_draw();
        for &name in names {
            if name == 0 {
                continue;
            }
            let Some(entry) = self.fbos.renderbuffer_names.remove(&name) else {
                continue;
            };
            self.debug.forget(GL_RENDERBUFFER, name);
            if self.fbos.renderbuffer == name {
                self.fbos.renderbuffer = 0;
            }
            let Some(id) = entry else { continue };
            for bound in [self.fbos.draw, self.fbos.read] {
                if let Some(fbo) = self.fbos.object_mut(bound) {
                    fbo.detach(Attachment::Renderbuffer(id));
                }
            }
            self.fbos.drop_if_unreferenced(id);
        }
        self.lend_draw()
    }

    pub fn is_renderbuffer(&self, name: u32) -> GlResult<bool> {
        self.outside_begin_end()?;
        Ok(self.fbos.renderbuffer_id(name).is_some())
    }

    pub fn bind_renderbuffer(&mut self, target: GLenum, name: u32) -> GlResult {
        self.outside_begin_end()?;
        if target != GL_RENDERBUFFER {
            return bad_enum("renderbuffer target", target);
        }
        if name != 0 && self.fbos.renderbuffer_id(name).is_none() {
            // GL 3.0 compatibility: any name binds, making the object.
            self.fbos.last_id += 1;
            let id = self.fbos.last_id;
            self.fbos.renderbuffers.insert(
                id,
                Renderbuffer {
                    name,
                    width: 0,
                    height: 0,
                    internal_format: GL_RGBA,
                    format: None,
                    samples: 0,
                    storage: None,
                    more_samples: Vec::new(),
                },
            );
            self.fbos.renderbuffer_names.insert(name, Some(id));
            self.fbos.max_renderbuffer_name = self.fbos.max_renderbuffer_name.max(name);
        }
        self.fbos.renderbuffer = name;
        Ok(())
    }

    /// glRenderbufferStorage (`samples` 0) and glRenderbufferStorageMultisample.
    pub fn renderbuffer_storage(
        &mut self,
        target: GLenum,
        samples: i32,
        internal_format: GLenum,
        width: i32,
        height: i32,
    ) -> GlResult {
        self.outside_begin_end()?;
        if target != GL_RENDERBUFFER {
            return bad_enum("renderbuffer target", target);
        }
        let Some(format) = RenderbufferFormat::from_gl(internal_format) else {
            return bad_enum("renderbuffer internal format", internal_format);
        };
        let limit = 0..=MAX_RENDERBUFFER_SIZE;
        if !limit.contains(&width) || !limit.contains(&height) {
            return Err(invalid_value(format!(
                "size {width}x{height} is outside 0..={MAX_RENDERBUFFER_SIZE}"
            )));
        }
        if samples < 0 {
            return Err(invalid_value(format!("negative sample count {samples}")));
        }
        if samples as usize > Multisample::SAMPLES {
            // Mesa: GL_INVALID_OPERATION past GL_MAX_SAMPLES.
            return Err(invalid_operation(format!(
                "{samples} samples is more than GL_MAX_SAMPLES ({})",
                Multisample::SAMPLES
            )));
        }
        // llvmpipe offers 1 and 4 samples: 1 to 4 get 4.
        let samples = if samples > 0 { Multisample::SAMPLES } else { 0 };
        if self.fbos.bound_renderbuffer().is_none() {
            return Err(invalid_operation("no renderbuffer is bound"));
        }
        let (w, h) = (width as usize, height as usize);
        let storage = new_storage(format, w * h)?;
        let mut more_samples = Vec::new();
        for _ in 1..samples {
            more_samples.push(new_storage(format, w * h)?);
        }
        self.reclaim_draw();
        if let Some(rb) = self.fbos.bound_renderbuffer() {
            rb.width = w;
            rb.height = h;
            rb.internal_format = internal_format;
            rb.format = Some(format);
            rb.samples = samples;
            rb.storage = Some(storage);
            rb.more_samples = more_samples;
        }
        self.lend_draw()
    }

    pub fn get_renderbuffer_parameter(&mut self, target: GLenum, pname: GLenum) -> GlResult<i32> {
        self.outside_begin_end()?;
        if target != GL_RENDERBUFFER {
            return bad_enum("renderbuffer target", target);
        }
        let Some(rb) = self.fbos.bound_renderbuffer() else {
            return Err(invalid_operation("no renderbuffer is bound"));
        };
        let bits = |k: usize| rb.format.map_or(0, |f| i32::from(f.bits[k].min(32)));
        Ok(match pname {
            GL_RENDERBUFFER_WIDTH => rb.width as i32,
            GL_RENDERBUFFER_HEIGHT => rb.height as i32,
            GL_RENDERBUFFER_INTERNAL_FORMAT => rb.internal_format as i32,
            GL_RENDERBUFFER_SAMPLES => rb.samples as i32,
            GL_RENDERBUFFER_RED_SIZE => bits(0),
            GL_RENDERBUFFER_GREEN_SIZE => bits(1),
            GL_RENDERBUFFER_BLUE_SIZE => bits(2),
            GL_RENDERBUFFER_ALPHA_SIZE => bits(3),
            GL_RENDERBUFFER_DEPTH_SIZE => bits(4),
            GL_RENDERBUFFER_STENCIL_SIZE => bits(5),
            _ => return bad_enum("renderbuffer parameter", pname),
        })
    }
}

/// The storage of one sample of a `format` renderbuffer of `pixels` pixels, cleared.
fn new_storage(format: RenderbufferFormat, pixels: usize) -> Result<Storage, OutOfMemory> {
    let zero = crate::framebuffer::zero_depth(format.depth_bits());
    Ok(match format.kind {
        Kind::Color { alpha } => Storage::Color(memory::filled(
            pixels,
            [0, 0, 0, if alpha { 0 } else { 255 }],
        )?),
        Kind::Depth => Storage::Depth(DepthBuffer {
            bits: format.depth_bits(),
            values: memory::filled(pixels, zero)?,
        }),
        Kind::Stencil => Storage::Stencil(memory::filled(pixels, 0)?),
        Kind::DepthStencil => Storage::DepthStencil(
            DepthBuffer {
                bits: format.depth_bits(),
                values: memory::filled(pixels, zero)?,
            },
            memory::filled(pixels, 0)?,
        ),
    })
}

impl Context {
    pub fn gen_framebuffers(&mut self, n: i32) -> GlResult<Vec<u32>> {
        self.outside_begin_end()?;
        let objects = &mut self.fbos;
        gen_names(
            &mut objects.framebuffers,
            &mut objects.max_framebuffer_name,
            n,
        )
    }

    /// glDeleteFramebuffers: a bound framebuffer is unbound first (its binding
    /// reverts to 0, the window's).
    pub fn delete_framebuffers(&mut self, names: &[u32]) -> GlResult {
        self.outside_begin_end()?;
        for &name in names {
            if name == 0 || !self.fbos.framebuffers.contains_key(&name) {
                continue;
            }
            let (draw, read) = (self.fbos.draw == name, self.fbos.read == name);
            if draw || read {
                let target = match (draw, read) {
                    (true, true) => GL_FRAMEBUFFER,
                    (true, false) => GL_DRAW_FRAMEBUFFER,
                    _ => GL_READ_FRAMEBUFFER,
                };
                self.bind_framebuffer(target, 0)?;
            }
            self.debug.forget(GL_FRAMEBUFFER, name);
            if let Some(Some(fbo)) = self.fbos.framebuffers.remove(&name) {
                // Renderbuffers whose names were deleted live only as long as this.
                for id in fbo.renderbuffers() {
                    self.fbos.drop_if_unreferenced(id);
                }
            }
        }
        Ok(())
    }

    pub fn is_framebuffer(&self, name: u32) -> GlResult<bool> {
        self.outside_begin_end()?;
        Ok(self.fbos.object(name).is_some())
    }

    /// glBindFramebuffer: any name binds (making its object, GL 3.0 compatibility). The
    /// draw binding's glDrawBuffer / glReadBuffer become the state's.
    pub fn bind_framebuffer(&mut self, target: GLenum, name: u32) -> GlResult {
        self.outside_begin_end()?;
        let Some((draw, read)) = target_binds(target) else {
            return bad_enum("framebuffer target", target);
        };
        if name != 0 {
            let entry = self.fbos.framebuffers.entry(name).or_insert(None);
            if entry.is_none() {
                *entry = Some(FramebufferObject::default());
            }
            self.fbos.max_framebuffer_name = self.fbos.max_framebuffer_name.max(name);
        }
        self.reclaim_draw();
        // The state's draw and read buffers are the draw framebuffer's (GL 3.0 §4.2.1:
        // each framebuffer keeps its own); the read binding's are read from it.
        self.save_buffers();
        if draw {
            self.fbos.draw = name;
        }
        if read {
            self.fbos.read = name;
        }
        self.load_buffers();
        self.lend_draw()
    }

    /// The state's draw and read buffers back into the framebuffers they belong to: the
    /// draw buffer to the draw binding's, the read buffer to the read binding's (the
    /// window's wait in `window_buffers`).
    fn save_buffers(&mut self) {
        let (d, r) = (self.state.draw_buffers, self.state.read_buffer);
        let mut window = self.fbos.window_buffers.unwrap_or((d, r));
        match self.fbos.object_mut(self.fbos.draw) {
            Some(fbo) => fbo.draw_buffers = d,
            None => window.0 = d,
        }
        match self.fbos.object_mut(self.fbos.read) {
            Some(fbo) => fbo.read_buffer = r,
            None => window.1 = r,
        }
        self.fbos.window_buffers = Some(window);
    }

    /// The bound framebuffers' draw and read buffers into the state.
    fn load_buffers(&mut self) {
        let window = self
            .fbos
            .window_buffers
            .unwrap_or((self.state.draw_buffers, self.state.read_buffer));
        let draw = self
            .fbos
            .object(self.fbos.draw)
            .map_or(window.0, |f| f.draw_buffers);
        let read = self
            .fbos
            .object(self.fbos.read)
            .map_or(window.1, |f| f.read_buffer);
        if self.state.draw_buffers != draw {
            self.state.draw_buffers = draw;
        }
        if self.state.read_buffer != read {
            self.state.read_buffer = read;
        }
        if self.fbos.draw == 0 {
            self.select_draw_buffer();
        }
    }

    /// glDrawBuffer / glReadBuffer while a framebuffer object is bound: GL_NONE or one
    /// of its colour attachment points.
    pub(super) fn object_color_buffer(&self, buffer: GLenum) -> GlResult<GLenum> {
        let attachment = (GL_COLOR_ATTACHMENT0
            ..GL_COLOR_ATTACHMENT0 + MAX_COLOR_ATTACHMENTS as GLenum)
            .contains(&buffer);
        if buffer == GL_NONE || attachment {
            return Ok(buffer);
        }
        let known = matches!(
            buffer,
            GL_FRONT
                | GL_BACK
                | GL_LEFT
                | GL_RIGHT
                | GL_FRONT_LEFT
                | GL_FRONT_RIGHT
                | GL_BACK_LEFT
                | GL_BACK_RIGHT
                | GL_FRONT_AND_BACK
                | GL_AUX0..=GL_AUX3
        ) || (GL_COLOR_ATTACHMENT0..=LAST_COLOR_POINT).contains(&buffer);
        if known {
            Err(invalid_operation(format!(
                "colour buffer 0x{buffer:04X} is not one of a framebuffer object's"
            )))
        } else {
            bad_enum("colour buffer", buffer)
        }
    }

    /// A draw buffer change while an object is drawn into: it draws into other
    /// attachments now.
    pub(super) fn object_draw_buffer_changed(&mut self, old: DrawBuffers) {
        self.reclaim_draw_from(old);
        let buffers = self.state.draw_buffers;
        if let Some(fbo) = self.fbos.object_mut(self.fbos.draw) {
            fbo.draw_buffers = buffers;
        }
        let _ = self.lend_draw();
    }

    /// glReadBuffer's setting while an object is bound for reading.
    pub(super) fn object_read_buffer_changed(&mut self) {
        let read = self.state.read_buffer;
        if let Some(fbo) = self.fbos.object_mut(self.fbos.read) {
            fbo.read_buffer = read;
        }
    }

    pub fn check_framebuffer_status(&self, target: GLenum) -> GlResult<GLenum> {
        self.outside_begin_end()?;
        let Some((draw, _)) = target_binds(target) else {
            return bad_enum("framebuffer target", target);
        };
        let name = if draw { self.fbos.draw } else { self.fbos.read };
        Ok(self.framebuffer_status(name))
    }

    /// glFramebufferRenderbuffer: `renderbuffer` 0 detaches.
    pub fn framebuffer_renderbuffer(
        &mut self,
        target: GLenum,
        attachment: GLenum,
        rb_target: GLenum,
        renderbuffer: u32,
    ) -> GlResult {
        self.outside_begin_end()?;
        let (name, point) = self.attachment_target(target, attachment)?;
        if rb_target != GL_RENDERBUFFER {
            return bad_enum("renderbuffer target", rb_target);
        }
        let attached = match renderbuffer {
            0 => None,
            n => Some(Attachment::Renderbuffer(
                self.fbos.renderbuffer_id(n).ok_or_else(|| {
                    invalid_operation(format!("{n} does not name a renderbuffer object"))
                })?,
            )),
        };
        self.attach(name, point, attached)
    }

    /// glFramebufferTexture1D / 2D / 3D and glFramebufferTextureLayer: one image of
    /// `texture` (0 detaches), `textarget` naming its target (a cube map's face for 2D;
    /// None for glFramebufferTextureLayer, which takes the texture's own), `layer` a 3D
    /// texture's slice. Mesa's checks and errors, in its order.
    pub fn framebuffer_texture(
        &mut self,
        (target, attachment): (GLenum, GLenum),
        (dims, textarget): (Dim, Option<GLenum>),
        texture: u32,
        level: i32,
        layer: i32,
    ) -> GlResult {
        self.outside_begin_end()?;
        let (name, point) = self.attachment_target(target, attachment)?;
        if texture == 0 {
            return self.attach(name, point, None);
        }
        // A target the command does not take is GL_INVALID_OPERATION (Mesa's
        // `check_textarget`), whatever the enum.
        let face = match textarget {
            Some(t) => match Dim::for_command(dims, t) {
                Some((_, false, face)) => Some(face),
                _ => {
                    return Err(invalid_operation(format!(
                        "texture target 0x{t:04X} is not one of this command's"
                    )))
                }
            },
            None => None,
        };
        let Some(object) = self.textures.object(texture) else {
            return Err(invalid_operation(format!(
                "{texture} does not name a texture object"
            )));
        };
        let dim = object.dim;
        let expected = match textarget {
            Some(t) => Dim::from_image_target(t).map(|(d, _, _)| d),
            None => Some(Dim::Three),
        };
        if dim.is_some() && dim != expected {
            return Err(invalid_operation(
                "the texture's target is not the one the attachment names",
            ));
        }
        // Mesa's `_mesa_max_texture_levels`: log2 of the largest side, plus one.
        let levels = match expected {
            Some(Dim::Three) => MAX_3D_TEXTURE_SIZE.ilog2() as usize + 1,
            Some(Dim::Rect) => 1,
            _ => MAX_LEVELS,
        };
        let Ok(level) = usize::try_from(level)
            .map_err(|_| ())
            .and_then(|l| (l < levels).then_some(l).ok_or(()))
        else {
            return Err(invalid_value(format!(
                "level {level} is outside the texture's"
            )));
        };
        if expected == Some(Dim::Three) && !(0..MAX_3D_TEXTURE_SIZE).contains(&layer) {
            return Err(invalid_value(format!(
                "layer {layer} is outside 0..{MAX_3D_TEXTURE_SIZE}"
            )));
        }
        let attached = Attachment::Texture(TextureImage {
            name: texture,
            slot: TextureObject::slot(face.unwrap_or(0), level),
            layer: if expected == Some(Dim::Three) {
                layer as usize
            } else {
                0
            },
        });
        self.attach(name, point, Some(attached))
    }

    /// The framebuffer object a target's binding names and the point `attachment`
    /// names, with Mesa's errors (framebuffer 0 has no attachments to change).
    fn attachment_target(&self, target: GLenum, attachment: GLenum) -> GlResult<(u32, Point)> {
        let Some((draw, _)) = target_binds(target) else {
            return bad_enum("framebuffer target", target);
        };
        let point = attachment_point(attachment)?;
        let name = if draw { self.fbos.draw } else { self.fbos.read };
        if name == 0 {
            return Err(invalid_operation(
                "framebuffer 0 has no attachments to change",
            ));
        }
        Ok((name, point))
    }

    /// Puts `attached` at `point` of the object `name` (a bound one).
    fn attach(&mut self, name: u32, point: Point, attached: Option<Attachment>) -> GlResult {
        self.reclaim_draw();
        let fbo = self.fbos.object_mut(name).expect("bound");
        match point {
            Point::Color(i) => fbo.color[i] = attached,
            Point::Depth => fbo.depth = attached,
            Point::Stencil => fbo.stencil = attached,
            Point::DepthStencil => {
                fbo.depth = attached;
                fbo.stencil = attached;
            }
        }
        self.lend_draw()
    }

    /// Texture `name` deleted: detached from the bound framebuffers (GL 3.0 §4.4.2.3).
    pub(super) fn detach_texture(&mut self, name: u32) {
        self.reclaim_draw();
        for bound in [self.fbos.draw, self.fbos.read] {
            if let Some(fbo) = self.fbos.object_mut(bound) {
                for slot in fbo
                    .color
                    .iter_mut()
                    .chain([&mut fbo.depth, &mut fbo.stencil])
                {
                    if matches!(slot, Some(Attachment::Texture(t)) if t.name == name) {
                        *slot = None;
                    }
                }
            }
        }
        let _ = self.lend_draw();
    }

    /// Runs `f` (which changes or reads texture images) with every lent texture image
    /// back in its texture.
    pub fn with_textures_home<R>(&mut self, f: impl FnOnce(&mut Context) -> R) -> R {
        if self.fbos.lent.is_none() {
            return f(self);
        }
        self.reclaim_draw();
        let result = f(self);
        let _ = self.lend_draw();
        result
    }

    pub fn get_framebuffer_attachment_parameter(
        &mut self,
        target: GLenum,
        attachment: GLenum,
        pname: GLenum,
    ) -> GlResult<i32> {
        self.outside_begin_end()?;
        let Some((draw, _)) = target_binds(target) else {
            return bad_enum("framebuffer target", target);
        };
        let name = if draw { self.fbos.draw } else { self.fbos.read };
        if name == 0 {
            return self.window_attachment_parameter(attachment, pname);
        }
        let point = attachment_point(attachment)?;
        let fbo = self.fbos.object(name).expect("bound");
        let attached = match point {
            Point::Color(i) => fbo.color[i],
            Point::Depth => fbo.depth,
            Point::Stencil => fbo.stencil,
            Point::DepthStencil => {
                if fbo.depth != fbo.stencil {
                    return Err(invalid_operation(
                        "depth and stencil attachments differ: GL_DEPTH_STENCIL_ATTACHMENT names no one",
                    ));
                }
                fbo.depth
            }
        };
        let Some(a) = attached else {
            return match pname {
                GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE => Ok(GL_NONE as i32),
                GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME => Ok(0),
                _ => Err(invalid_operation("nothing is attached there")),
            };
        };
        let described = self.describe(a);
        let bits = |k: usize| described.map_or(0, |d| i32::from(d.bits[k].min(32)));
        let float_depth = described.is_some_and(|d| d.bits[4] == FLOAT_DEPTH);
        let kind = described.and_then(|d| d.kind);
        let texture = match a {
            Attachment::Texture(t) => Some(t),
            Attachment::Renderbuffer(_) => None,
        };
        Ok(match pname {
            GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE => match texture {
                Some(_) => GL_TEXTURE as i32,
                None => GL_RENDERBUFFER as i32,
            },
            GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME => match a {
                Attachment::Texture(t) => t.name as i32,
                Attachment::Renderbuffer(id) => self
                    .fbos
                    .renderbuffers
                    .get(&id)
                    .map_or(0, |r| r.name as i32),
            },
            GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL if texture.is_some() => {
                TextureObject::face_level(texture.expect("checked").slot).1 as i32
            }
            GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE if texture.is_some() => {
                let t = texture.expect("checked");
                let cube = self.textures.object(t.name).and_then(|o| o.dim) == Some(Dim::Cube);
                let face = TextureObject::face_level(t.slot).0 as GLenum;
                if cube {
                    (GL_TEXTURE_CUBE_MAP_POSITIVE_X + face) as i32
                } else {
                    0
                }
            }
            GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER if texture.is_some() => {
                texture.expect("checked").layer as i32
            }
            GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE => bits(0),
            GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE => bits(1),
            GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE => bits(2),
            GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE => bits(3),
            GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE => bits(4),
            GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE => bits(5),
            GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE => match kind {
                Some(Kind::Stencil) => GL_INDEX as i32,
                Some(Kind::DepthStencil) if point == Point::Stencil => GL_INDEX as i32,
                Some(Kind::Depth | Kind::DepthStencil) if float_depth => GL_FLOAT as i32,
                _ => GL_UNSIGNED_NORMALIZED as i32,
            },
            GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING => GL_LINEAR as i32,
            _ => return bad_enum("attachment parameter", pname),
        })
    }

    /// glGetFramebufferAttachmentParameteriv of framebuffer 0 (the window's buffers), as
    /// Mesa answers it (measured on OSMesa): GL_BACK_LEFT and GL_BACK name the colour
    /// buffer of a single-buffered drawable too; GL_DEPTH and GL_STENCIL both name the
    /// one depth-stencil buffer, with its depth and stencil sizes.
    fn window_attachment_parameter(&mut self, attachment: GLenum, pname: GLenum) -> GlResult<i32> {
        let layout = self.window_layout();
        let exists = match attachment {
            GL_FRONT_LEFT | GL_BACK_LEFT | GL_FRONT | GL_BACK => true,
            GL_FRONT_RIGHT | GL_BACK_RIGHT => false,
            GL_DEPTH => layout.depth_bits > 0,
            GL_STENCIL => layout.stencil_bits > 0,
            _ => return bad_enum("attachment of framebuffer 0", attachment),
        };
        let color = matches!(
            attachment,
            GL_FRONT_LEFT | GL_BACK_LEFT | GL_FRONT | GL_BACK
        );
        if pname == GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE {
            return Ok(if exists {
                GL_FRAMEBUFFER_DEFAULT
            } else {
                GL_NONE
            } as i32);
        }
        if !exists {
            return Err(invalid_operation("framebuffer 0 has no such buffer"));
        }
        let alpha = if self.visual.no_alpha { 0 } else { 8 };
        Ok(match pname {
            GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME => 0,
            GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE
            | GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE
            | GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE => 8 * i32::from(color),
            GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE => alpha * i32::from(color),
            GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE if !color => layout.depth_bits as i32,
            GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE if !color => layout.stencil_bits as i32,
            GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE | GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE => 0,
            GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE => match attachment {
                GL_STENCIL => GL_INDEX as i32,
                _ => GL_UNSIGNED_NORMALIZED as i32,
            },
            GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING => GL_LINEAR as i32,
            _ => return bad_enum("attachment parameter", pname),
        })
    }

    /// The window framebuffer's layout, wherever it is.
    fn window_layout(&self) -> crate::renderer::Layout {
        match self.fbos.window.as_ref() {
            Some(fb) => crate::renderer::Layout::of(fb),
            None => self.renderer.layout(),
        }
    }
}
