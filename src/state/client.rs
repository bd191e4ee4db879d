//! Client state: the vertex arrays (pointers as addresses the C boundary reads, or
//! offsets into the buffer object bound to GL_ARRAY_BUFFER at the gl*Pointer call) and
//! glPushClientAttrib / glPopClientAttrib. The core never dereferences an array
//! address; `abi/arrays.rs` fetches elements and feeds them in as immediate-mode calls.

use super::buffers::BufferId;
use super::{bad_enum, invalid_operation, invalid_value, Context, GlError, GlResult};
use crate::enums::*;
use crate::pixels::PixelStore;
use crate::types::GLenum;

/// GL_MAX_CLIENT_ATTRIB_STACK_DEPTH.
pub const MAX_CLIENT_ATTRIB_STACK_DEPTH: usize = 16;

/// One vertex array as gl*Pointer set it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArrayPointer {
    pub enabled: bool,
    pub size: i32,
    pub ty: GLenum,
    /// The stride as given (0: tightly packed).
    pub stride: i32,
    /// The pointer as given: an address, or an offset into `buffer`.
    pub address: usize,
    /// The buffer object the array reads (0: client memory).
    pub buffer: BufferId,
    /// The elements EXT_vertex_array's pointer commands say the array holds (its
    /// GL_*_ARRAY_COUNT_EXT; the core commands leave it). Draws read as far as they
    /// reach whatever it says, as Mesa's do.
    pub count: i32,
}

impl ArrayPointer {
    const fn new(size: i32, ty: GLenum) -> Self {
        ArrayPointer {
            enabled: false,
            size,
            ty,
            stride: 0,
            address: 0,
            buffer: 0,
            count: 0,
        }
    }

    /// Bytes between consecutive elements.
    pub fn step(&self) -> usize {
        if self.stride > 0 {
            self.stride as usize
        } else {
            self.size as usize * type_size(self.ty)
        }
    }
}

/// Bytes of one component of type `ty` (0 for a type arrays do not take).
pub fn type_size(ty: GLenum) -> usize {
    match ty {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT => 2,
        GL_INT | GL_UNSIGNED_INT | GL_FLOAT => 4,
        GL_DOUBLE => 8,
        _ => 0,
    }
}

/// The arrays of GL 1.4.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Arrays {
    pub vertex: ArrayPointer,
    pub normal: ArrayPointer,
    pub color: ArrayPointer,
    /// Each texture unit's.
    pub tex_coords: [ArrayPointer; super::texture::UNITS],
    pub edge_flag: ArrayPointer,
    pub index: ArrayPointer,
    pub secondary_color: ArrayPointer,
    pub fog_coord: ArrayPointer,
    /// The unit glTexCoordPointer and the texture-coordinate array's enable and queries
    /// address (glClientActiveTexture).
    pub client_active: usize,
    /// GL_ARRAY_BUFFER and GL_ELEMENT_ARRAY_BUFFER bindings.
    pub array_buffer: BufferId,
    pub element_buffer: BufferId,
}

impl Default for Arrays {
    fn default() -> Self {
        Arrays {
            vertex: ArrayPointer::new(4, GL_FLOAT),
            normal: ArrayPointer::new(3, GL_FLOAT),
            color: ArrayPointer::new(4, GL_FLOAT),
            tex_coords: [ArrayPointer::new(4, GL_FLOAT); super::texture::UNITS],
            edge_flag: ArrayPointer::new(1, GL_UNSIGNED_BYTE),
            index: ArrayPointer::new(1, GL_FLOAT),
            secondary_color: ArrayPointer::new(3, GL_FLOAT),
            fog_coord: ArrayPointer::new(1, GL_FLOAT),
            client_active: 0,
            array_buffer: 0,
            element_buffer: 0,
        }
    }
}

/// Which array a glEnableClientState capability or a pointer query names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArrayKind {
    Vertex,
    Normal,
    Color,
    TexCoord,
    EdgeFlag,
    Index,
    SecondaryColor,
    FogCoord,
}

impl ArrayKind {
    pub fn from_capability(cap: GLenum) -> Option<Self> {
        Some(match cap {
            GL_VERTEX_ARRAY => ArrayKind::Vertex,
            GL_NORMAL_ARRAY => ArrayKind::Normal,
            GL_COLOR_ARRAY => ArrayKind::Color,
            GL_TEXTURE_COORD_ARRAY => ArrayKind::TexCoord,
            GL_EDGE_FLAG_ARRAY => ArrayKind::EdgeFlag,
            GL_INDEX_ARRAY => ArrayKind::Index,
            GL_SECONDARY_COLOR_ARRAY => ArrayKind::SecondaryColor,
            GL_FOG_COORD_ARRAY => ArrayKind::FogCoord,
            _ => return None,
        })
    }

    /// (allowed sizes, allowed types) of the array's pointer command.
    fn accepts(self) -> (&'static [i32], &'static [GLenum]) {
        const FLOATING: &[GLenum] = &[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE];
        match self {
            ArrayKind::Vertex => (&[2, 3, 4], FLOATING),
            ArrayKind::TexCoord => (&[1, 2, 3, 4], FLOATING),
            ArrayKind::Normal => (&[3], &[GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
            // Mesa 22.3 takes 4 for the secondary colour too (its alpha unused).
            ArrayKind::Color | ArrayKind::SecondaryColor => (
                &[3, 4],
                &[
                    GL_BYTE,
                    GL_UNSIGNED_BYTE,
                    GL_SHORT,
                    GL_UNSIGNED_SHORT,
                    GL_INT,
                    GL_UNSIGNED_INT,
                    GL_FLOAT,
                    GL_DOUBLE,
                ],
            ),
            ArrayKind::EdgeFlag => (&[1], &[GL_UNSIGNED_BYTE]),
            ArrayKind::FogCoord => (&[1], &[GL_FLOAT, GL_DOUBLE]),
            ArrayKind::Index => (
                &[1],
                &[GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE],
            ),
        }
    }
}

impl Arrays {
    pub fn get(&self, kind: ArrayKind) -> &ArrayPointer {
        match kind {
            ArrayKind::Vertex => &self.vertex,
            ArrayKind::Normal => &self.normal,
            ArrayKind::Color => &self.color,
            ArrayKind::TexCoord => &self.tex_coords[self.client_active],
            ArrayKind::EdgeFlag => &self.edge_flag,
            ArrayKind::Index => &self.index,
            ArrayKind::SecondaryColor => &self.secondary_color,
            ArrayKind::FogCoord => &self.fog_coord,
        }
    }

    /// Every array (each texture unit's coordinate array among them).
    fn all(&self) -> impl Iterator<Item = &ArrayPointer> {
        [
            &self.vertex,
            &self.normal,
            &self.color,
            &self.edge_flag,
            &self.index,
            &self.secondary_color,
            &self.fog_coord,
        ]
        .into_iter()
        .chain(&self.tex_coords)
    }

    fn all_mut(&mut self) -> impl Iterator<Item = &mut ArrayPointer> {
        [
            &mut self.vertex,
            &mut self.normal,
            &mut self.color,
            &mut self.edge_flag,
            &mut self.index,
            &mut self.secondary_color,
            &mut self.fog_coord,
        ]
        .into_iter()
        .chain(&mut self.tex_coords)
    }

    /// Whether an array or binding holds buffer `id`.
    fn holds(&self, id: BufferId) -> bool {
        self.array_buffer == id || self.element_buffer == id || self.all().any(|a| a.buffer == id)
    }

    /// Resets every binding of buffer `id` to 0 (the buffer is deleted).
    pub fn unbind(&mut self, id: BufferId) {
        for b in [&mut self.array_buffer, &mut self.element_buffer] {
            if *b == id {
                *b = 0;
            }
        }
        for a in self.all_mut() {
            if a.buffer == id {
                a.buffer = 0;
            }
        }
    }

    fn get_mut(&mut self, kind: ArrayKind) -> &mut ArrayPointer {
        match kind {
            ArrayKind::Vertex => &mut self.vertex,
            ArrayKind::Normal => &mut self.normal,
            ArrayKind::Color => &mut self.color,
            ArrayKind::TexCoord => &mut self.tex_coords[self.client_active],
            ArrayKind::EdgeFlag => &mut self.edge_flag,
            ArrayKind::Index => &mut self.index,
            ArrayKind::SecondaryColor => &mut self.secondary_color,
            ArrayKind::FogCoord => &mut self.fog_coord,
        }
    }
}

impl ClientState {
    /// Whether the arrays or a saved copy of them hold buffer `id`.
    pub fn holds_buffer(&self, id: BufferId) -> bool {
        let pixels = |p: &PixelBuffers| p.pack == id || p.unpack == id;
        self.arrays.holds(id)
            || pixels(&self.pixel_buffers)
            || (self.stack.iter()).any(|s| s.arrays.holds(id) || pixels(&s.pixel_buffers))
    }
}

/// The GL_PIXEL_PACK_BUFFER and GL_PIXEL_UNPACK_BUFFER bindings (ARB_pixel_buffer_object):
/// pixel-store state, saved by GL_CLIENT_PIXEL_STORE_BIT as Mesa saves them (a saved
/// buffer deleted since comes back as it was, by reference).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PixelBuffers {
    pub pack: BufferId,
    pub unpack: BufferId,
}

/// What glPushClientAttrib saved.
#[derive(Clone, Debug)]
struct SavedClient {
    mask: u32,
    arrays: Arrays,
    pack: PixelStore,
    unpack: PixelStore,
    pixel_buffers: PixelBuffers,
}

/// Client state with its attribute stack.
#[derive(Clone, Debug, Default)]
pub struct ClientState {
    pub arrays: Arrays,
    pub pixel_buffers: PixelBuffers,
    stack: Vec<SavedClient>,
}

/// glInterleavedArrays' layouts: (format, (colour size, colour type), normal?, texture
/// size, vertex size, colour offset in floats... ) computed per spec table 2.5.
struct Interleaved {
    tex: i32,
    color: Option<(i32, GLenum)>,
    normal: bool,
    vertex: i32,
}

fn interleaved(format: GLenum) -> Option<Interleaved> {
    let layout = |tex, color, normal, vertex| Interleaved {
        tex,
        color,
        normal,
        vertex,
    };
    let ub = Some((4, GL_UNSIGNED_BYTE));
    Some(match format {
        GL_V2F => layout(0, None, false, 2),
        GL_V3F => layout(0, None, false, 3),
        GL_C4UB_V2F => layout(0, ub, false, 2),
        GL_C4UB_V3F => layout(0, ub, false, 3),
        GL_C3F_V3F => layout(0, Some((3, GL_FLOAT)), false, 3),
        GL_N3F_V3F => layout(0, None, true, 3),
        GL_C4F_N3F_V3F => layout(0, Some((4, GL_FLOAT)), true, 3),
        GL_T2F_V3F => layout(2, None, false, 3),
        GL_T4F_V4F => layout(4, None, false, 4),
        GL_T2F_C4UB_V3F => layout(2, ub, false, 3),
        GL_T2F_C3F_V3F => layout(2, Some((3, GL_FLOAT)), false, 3),
        GL_T2F_N3F_V3F => layout(2, None, true, 3),
        GL_T2F_C4F_N3F_V3F => layout(2, Some((4, GL_FLOAT)), true, 3),
        GL_T4F_C4F_N3F_V4F => layout(4, Some((4, GL_FLOAT)), true, 4),
        _ => return None,
    })
}

impl Context {
    /// gl{Vertex,Normal,Color,TexCoord,EdgeFlag,Index}Pointer.
    pub fn array_pointer(
        &mut self,
        kind: ArrayKind,
        size: i32,
        ty: GLenum,
        stride: i32,
        address: usize,
    ) -> GlResult {
        // Client state too is refused inside glBegin/glEnd, as Mesa does (GL 1.0 §2.6.3:
        // any other command there is GL_INVALID_OPERATION; piglit's beginend-coverage).
        self.outside_begin_end()?;
        let (sizes, types) = kind.accepts();
        if !sizes.contains(&size) {
            return Err(invalid_value(format!("size {size} is not accepted")));
        }
        if !types.contains(&ty) {
            return bad_enum("array type", ty);
        }
        if stride < 0 {
            return Err(invalid_value(format!("stride {stride} is negative")));
        }
        let buffer = self.client.arrays.array_buffer;
        let array = self.client.arrays.get_mut(kind);
        (array.size, array.ty, array.stride) = (size, ty, stride);
        (array.address, array.buffer) = (address, buffer);
        Ok(())
    }

    /// EXT_vertex_array's count of an array its pointer command has just set.
    pub fn set_array_count(&mut self, kind: ArrayKind, count: i32) {
        self.client.arrays.get_mut(kind).count = count;
    }

    pub fn enable_client_state(&mut self, cap: GLenum, on: bool) -> GlResult {
        self.outside_begin_end()?;
        let Some(kind) = ArrayKind::from_capability(cap) else {
            return bad_enum("client capability", cap);
        };
        self.client.arrays.get_mut(kind).enabled = on;
        Ok(())
    }

    /// glInterleavedArrays: enables and points the arrays the format names.
    pub fn interleaved_arrays(&mut self, format: GLenum, stride: i32, address: usize) -> GlResult {
        self.outside_begin_end()?;
        let Some(layout) = interleaved(format) else {
            return bad_enum("interleaved format", format);
        };
        if stride < 0 {
            return Err(invalid_value(format!("stride {stride} is negative")));
        }
        let float = 4usize;
        let color_bytes = layout.color.map_or(0, |(size, ty)| {
            if ty == GL_UNSIGNED_BYTE {
                4
            } else {
                size as usize * float
            }
        });
        let tex_bytes = layout.tex as usize * float;
        let normal_bytes = if layout.normal { 3 * float } else { 0 };
        let total = tex_bytes + color_bytes + normal_bytes + layout.vertex as usize * float;
        let stride = if stride == 0 { total as i32 } else { stride };
        let arrays = &mut self.client.arrays;
        let buffer = arrays.array_buffer;
        let at = |offset: usize| address.wrapping_add(offset);
        // Each array it sets keeps its EXT_vertex_array count.
        arrays.edge_flag.enabled = false;
        arrays.index.enabled = false;
        arrays.tex_coords[arrays.client_active].enabled = layout.tex > 0;
        if layout.tex > 0 {
            arrays.tex_coords[arrays.client_active] = ArrayPointer {
                enabled: true,
                size: layout.tex,
                ty: GL_FLOAT,
                stride,
                address,
                buffer,
                ..arrays.tex_coords[arrays.client_active]
            };
        }
        arrays.color.enabled = layout.color.is_some();
        if let Some((size, ty)) = layout.color {
            arrays.color = ArrayPointer {
                enabled: true,
                size,
                ty,
                stride,
                address: at(tex_bytes),
                buffer,
                ..arrays.color
            };
        }
        arrays.normal.enabled = layout.normal;
        if layout.normal {
            arrays.normal = ArrayPointer {
                enabled: true,
                size: 3,
                ty: GL_FLOAT,
                stride,
                address: at(tex_bytes + color_bytes),
                buffer,
                ..arrays.normal
            };
        }
        arrays.vertex = ArrayPointer {
            enabled: true,
            size: layout.vertex,
            ty: GL_FLOAT,
            stride,
            address: at(tex_bytes + color_bytes + normal_bytes),
            buffer,
            ..arrays.vertex
        };
        Ok(())
    }

    pub fn push_client_attrib(&mut self, mask: u32) -> GlResult {
        self.outside_begin_end()?;
        if self.client.stack.len() >= MAX_CLIENT_ATTRIB_STACK_DEPTH {
            return Err(GlError::new(
                GL_STACK_OVERFLOW,
                "client attribute stack is full",
            ));
        }
        let entry = SavedClient {
            mask,
            arrays: self.client.arrays,
            pack: self.state.pack,
            unpack: self.state.unpack,
            pixel_buffers: self.client.pixel_buffers,
        };
        self.client.stack.push(entry);
        Ok(())
    }

    pub fn pop_client_attrib(&mut self) -> GlResult {
        self.outside_begin_end()?;
        let Some(SavedClient {
            mask,
            arrays,
            pack,
            unpack,
            pixel_buffers,
        }) = self.client.stack.pop()
        else {
            return Err(GlError::new(
                GL_STACK_UNDERFLOW,
                "client attribute stack is empty",
            ));
        };
        if mask & GL_CLIENT_VERTEX_ARRAY_BIT != 0 {
            self.client.arrays = arrays;
            let bound = &self.client.arrays;
            let (array, element) = (bound.array_buffer, bound.element_buffer);
            self.client.arrays.array_buffer = self.rebind_deleted(array);
            self.client.arrays.element_buffer = self.rebind_deleted(element);
        }
        if mask & GL_CLIENT_PIXEL_STORE_BIT != 0 {
            self.state.pack = pack;
            self.state.unpack = unpack;
            self.client.pixel_buffers = pixel_buffers;
        }
        self.collect_buffers();
        Ok(())
    }

    pub fn client_attrib_depth(&self) -> usize {
        self.client.stack.len()
    }

    /// Validates glDrawArrays / glDrawElements arguments before the boundary fetches.
    pub fn check_draw(&self, mode: GLenum, count: i32) -> GlResult {
        if crate::primitive::Mode::from_gl(mode).is_none() {
            return bad_enum("primitive mode", mode);
        }
        if count < 0 {
            return Err(invalid_value(format!("count {count} is negative")));
        }
        // While compiling, the draw is recorded anyway: its glBegin raises the error
        // when it runs (GL_COMPILE_AND_EXECUTE, and every glCallList), as in Mesa.
        if self.immediate.is_open() && !self.lists.is_compiling() {
            return Err(invalid_operation("not allowed between glBegin and glEnd"));
        }
        Ok(())
    }
}
