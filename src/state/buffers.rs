//! Buffer objects (GL 1.5, ARB_vertex_buffer_object, ARB_pixel_buffer_object): names,
//! data stores, mapping, the GL_ARRAY_BUFFER / GL_ELEMENT_ARRAY_BUFFER and
//! GL_PIXEL_PACK_BUFFER / GL_PIXEL_UNPACK_BUFFER bindings, with Mesa 22.3's errors, and
//! the checks of a pixel command's image in a pixel buffer.
//!
//! The arrays and bindings hold an object by its id, not its name: a deleted buffer
//! loses its name and every binding of the current state, but an array saved by
//! glPushClientAttrib keeps the object (and its data) until the stack lets go, as
//! Mesa's references do. A store is not reallocated while mapped, so the pointer
//! glMapBuffer hands out stays valid until glUnmapBuffer, glBufferData or deletion.

use super::{bad_enum, invalid_operation, invalid_value, Context, GlResult};
use crate::enums::*;
use crate::types::{GLbitfield, GLenum};
use std::collections::HashMap;

/// The largest store: Mesa (gallium's 32-bit resource sizes) fails above it with
/// GL_OUT_OF_MEMORY too.
pub const MAX_BUFFER_SIZE: usize = u32::MAX as usize;

/// The id of a buffer object (0: none, the arrays read client memory). Ids are never
/// reused.
pub type BufferId = u64;

#[derive(Debug)]
pub struct BufferObject {
    pub name: u32,
    /// Deleted: the name is free, the object lives on only in saved client state.
    deleted: bool,
    store: Box<[u8]>,
    usage: GLenum,
    /// The mapping, while mapped.
    mapped: Option<Mapping>,
}

/// A mapped range of a buffer's store (glMapBuffer maps all of it).
#[derive(Clone, Copy, Debug)]
struct Mapping {
    /// glMapBufferRange's access bits (glMapBuffer's access as the same bits).
    flags: GLbitfield,
    offset: usize,
    length: usize,
}

impl Mapping {
    /// GL_BUFFER_ACCESS: glMapBuffer's access that the bits amount to.
    fn access(&self) -> GLenum {
        match self.flags & (GL_MAP_READ_BIT | GL_MAP_WRITE_BIT) {
            GL_MAP_READ_BIT => GL_READ_ONLY,
            GL_MAP_WRITE_BIT => GL_WRITE_ONLY,
            _ => GL_READ_WRITE,
        }
    }
}

/// glMapBufferRange's access bits (ARB_map_buffer_range; GL 4.4's persistent and
/// coherent bits are unknown here, as in Mesa without ARB_buffer_storage).
const MAP_BITS: GLbitfield = GL_MAP_READ_BIT
    | GL_MAP_WRITE_BIT
    | GL_MAP_INVALIDATE_RANGE_BIT
    | GL_MAP_INVALIDATE_BUFFER_BIT
    | GL_MAP_FLUSH_EXPLICIT_BIT
    | GL_MAP_UNSYNCHRONIZED_BIT;

/// The errors of glMapBufferRange's `access` in Mesa's order (`map_range_error_check`).
fn check_map_bits(access: GLbitfield) -> GlResult {
    if access & !MAP_BITS != 0 {
        return Err(invalid_value(format!(
            "access 0x{access:x} has unknown bits"
        )));
    }
    if access & (GL_MAP_READ_BIT | GL_MAP_WRITE_BIT) == 0 {
        return Err(invalid_operation(
            "access has neither the read nor the write bit",
        ));
    }
    let write_only =
        GL_MAP_INVALIDATE_RANGE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT | GL_MAP_UNSYNCHRONIZED_BIT;
    if access & GL_MAP_READ_BIT != 0 && access & write_only != 0 {
        return Err(invalid_operation(
            "a read mapping cannot invalidate or be unsynchronized",
        ));
    }
    if access & GL_MAP_FLUSH_EXPLICIT_BIT != 0 && access & GL_MAP_WRITE_BIT == 0 {
        return Err(invalid_operation("explicit flushes need the write bit"));
    }
    Ok(())
}

impl BufferObject {
    /// The data store.
    pub fn store(&self) -> &[u8] {
        &self.store
    }
}

/// The context's buffer objects.
#[derive(Debug, Default)]
pub struct Buffers {
    /// Names in use: generated (None until first bound) or naming an object.
    names: HashMap<u32, Option<BufferId>>,
    objects: HashMap<BufferId, BufferObject>,
    last_id: BufferId,
    /// The largest name generated or bound: glGenBuffers continues after it, as
    /// Mesa's name allocator does.
    max_name: u32,
}

impl Buffers {
    /// Whether `name` was generated or bound and not deleted.
    pub fn has_name(&self, name: u32) -> bool {
        name != 0 && self.names.contains_key(&name)
    }

    pub fn get(&self, id: BufferId) -> Option<&BufferObject> {
        self.objects.get(&id)
    }

    /// The name a binding query gives for `id` (0 for none).
    pub fn name(&self, id: BufferId) -> u32 {
        self.objects.get(&id).map_or(0, |o| o.name)
    }

    /// The object named `name`, created when it has none (glBindBuffer takes any
    /// name in GL 1.5).
    fn object_for(&mut self, name: u32) -> BufferId {
        if let Some(Some(id)) = self.names.get(&name) {
            return *id;
        }
        self.last_id += 1;
        let id = self.last_id;
        let object = BufferObject {
            name,
            deleted: false,
            store: Box::default(),
            usage: GL_STATIC_DRAW,
            mapped: None,
        };
        self.objects.insert(id, object);
        self.names.insert(name, Some(id));
        self.max_name = self.max_name.max(name);
        id
    }
}

/// The name Mesa's name allocator hands out next: the one after the largest used
/// (`max_name`), or the lowest free one once that runs out.
pub(super) fn free_name<V>(names: &HashMap<u32, V>, max_name: u32) -> Option<u32> {
    match max_name.checked_add(1) {
        Some(n) if !names.contains_key(&n) => Some(n),
        _ => (1..=u32::MAX).find(|n| !names.contains_key(n)),
    }
}

/// `n` new names, each entered into `names` without an object, as Mesa's name
/// allocator hands them out; GL_INVALID_VALUE for a negative `n`, GL_OUT_OF_MEMORY when
/// they do not fit.
pub(super) fn gen_names<V>(
    names: &mut HashMap<u32, Option<V>>,
    max_name: &mut u32,
    n: i32,
) -> GlResult<Vec<u32>> {
    let Ok(n) = usize::try_from(n) else {
        return Err(invalid_value(format!("n = {n} is negative")));
    };
    let mut out = crate::memory::with_capacity(n)?;
    crate::memory::reserve_map(names, n)?;
    for _ in 0..n {
        let Some(name) = free_name(names, *max_name) else {
            return Err(crate::memory::OutOfMemory.into());
        };
        names.insert(name, None);
        *max_name = (*max_name).max(name);
        out.push(name);
    }
    Ok(out)
}

/// glMapBuffer's access values.
fn map_access(access: GLenum) -> bool {
    matches!(access, GL_READ_ONLY | GL_WRITE_ONLY | GL_READ_WRITE)
}

fn usage_valid(usage: GLenum) -> bool {
    matches!(
        usage,
        GL_STREAM_DRAW
            | GL_STREAM_READ
            | GL_STREAM_COPY
            | GL_STATIC_DRAW
            | GL_STATIC_READ
            | GL_STATIC_COPY
            | GL_DYNAMIC_DRAW
            | GL_DYNAMIC_READ
            | GL_DYNAMIC_COPY
    )
}

/// `offset` and `size` as a range of a store of `len` bytes, with Mesa's errors.
fn range(offset: isize, size: isize, len: usize) -> GlResult<std::ops::Range<usize>> {
    if size < 0 {
        return Err(invalid_value(format!("size {size} is negative")));
    }
    if offset < 0 {
        return Err(invalid_value(format!("offset {offset} is negative")));
    }
    let (offset, size) = (offset as usize, size as usize);
    match offset.checked_add(size) {
        Some(end) if end <= len => Ok(offset..end),
        _ => Err(invalid_value(format!(
            "offset {offset} + size {size} > buffer size {len}"
        ))),
    }
}

/// How a pixel command reaches into a pixel buffer: the size of one datum of its type
/// (its offset is a multiple of that, ARB_pixel_buffer_object), whether it reads or
/// writes a buffer the program has mapped (glPixelMap, glGetPixelMap and list compilation
/// do, as Mesa maps the buffer for itself there) or fails (every other command), and
/// whether a buffer with no data store fails even for an empty image (all but compressed
/// images, as Mesa's `_mesa_validate_pbo_access` and `_mesa_validate_pbo_source_compressed`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelAccess {
    pub align: usize,
    pub while_mapped: bool,
    pub empty_store_fails: bool,
    /// The bytes checked against the store when fewer than the command writes
    /// (glReadPixels of a region partly outside the framebuffer).
    pub checked: Option<usize>,
}

impl PixelAccess {
    /// An access at offsets that are multiples of `align`, failing while mapped.
    pub const fn aligned(align: usize) -> PixelAccess {
        PixelAccess {
            align,
            while_mapped: false,
            empty_store_fails: true,
            checked: None,
        }
    }

    /// A compressed image's: its bytes only.
    pub const fn compressed() -> PixelAccess {
        PixelAccess {
            empty_store_fails: false,
            ..PixelAccess::aligned(1)
        }
    }

    /// This access, with only `bytes` of the image checked against the store.
    pub const fn checking(self, bytes: usize) -> PixelAccess {
        PixelAccess {
            checked: Some(bytes),
            ..self
        }
    }

    /// This access, also while the buffer is mapped.
    pub const fn while_mapped(self) -> PixelAccess {
        PixelAccess {
            while_mapped: true,
            ..self
        }
    }
}

impl Context {
    /// The buffer bound to `target`: GL_INVALID_ENUM for another target,
    /// GL_INVALID_OPERATION when none is bound.
    fn bound_buffer(&self, target: GLenum) -> GlResult<BufferId> {
        let Some(&id) = self.binding(target) else {
            return bad_enum("buffer target", target);
        };
        if id == 0 {
            return Err(invalid_operation("no buffer is bound to the target"));
        }
        Ok(id)
    }

    /// The binding point of `target`; None for a target that is none.
    fn binding(&self, target: GLenum) -> Option<&BufferId> {
        let (arrays, pixels) = (&self.client.arrays, &self.client.pixel_buffers);
        match target {
            GL_ARRAY_BUFFER => Some(&arrays.array_buffer),
            GL_ELEMENT_ARRAY_BUFFER => Some(&arrays.element_buffer),
            GL_PIXEL_PACK_BUFFER => Some(&pixels.pack),
            GL_PIXEL_UNPACK_BUFFER => Some(&pixels.unpack),
            _ => None,
        }
    }

    fn bound_object(&mut self, target: GLenum) -> GlResult<&mut BufferObject> {
        self.outside_begin_end()?;
        let id = self.bound_buffer(target)?;
        Ok(self
            .buffers
            .objects
            .get_mut(&id)
            .expect("a bound buffer exists"))
    }

    pub fn gen_buffers(&mut self, n: i32) -> GlResult<Vec<u32>> {
        self.outside_begin_end()?;
        gen_names(&mut self.buffers.names, &mut self.buffers.max_name, n)
    }

    /// glDeleteBuffers: each buffer is unmapped and unbound from the current state.
    pub fn delete_buffers(&mut self, names: &[u32]) -> GlResult {
        self.outside_begin_end()?;
        for &name in names {
            if name == 0 {
                continue;
            }
            let Some(entry) = self.buffers.names.remove(&name) else {
                continue;
            };
            self.debug.forget(GL_BUFFER, name);
            let Some(id) = entry else { continue };
            self.client.arrays.unbind(id);
            let pixels = &mut self.client.pixel_buffers;
            for b in [&mut pixels.pack, &mut pixels.unpack] {
                if *b == id {
                    *b = 0;
                }
            }
            let object = self
                .buffers
                .objects
                .get_mut(&id)
                .expect("a named buffer exists");
            object.deleted = true;
            object.mapped = None;
        }
        self.collect_buffers();
        Ok(())
    }

    /// Drops the deleted buffers nothing holds any more.
    pub(crate) fn collect_buffers(&mut self) {
        let client = &self.client;
        self.buffers
            .objects
            .retain(|&id, o| !o.deleted || client.holds_buffer(id));
    }

    pub fn is_buffer(&self, name: u32) -> GlResult<bool> {
        self.outside_begin_end()?;
        Ok(name != 0 && matches!(self.buffers.names.get(&name), Some(Some(_))))
    }

    pub fn bind_buffer(&mut self, target: GLenum, name: u32) -> GlResult {
        self.outside_begin_end()?;
        if self.binding(target).is_none() {
            return bad_enum("buffer target", target);
        }
        let id = if name == 0 {
            0
        } else {
            self.buffers.object_for(name)
        };
        let (arrays, pixels) = (&mut self.client.arrays, &mut self.client.pixel_buffers);
        *match target {
            GL_ARRAY_BUFFER => &mut arrays.array_buffer,
            GL_ELEMENT_ARRAY_BUFFER => &mut arrays.element_buffer,
            GL_PIXEL_PACK_BUFFER => &mut pixels.pack,
            _ => &mut pixels.unpack,
        } = id;
        Ok(())
    }

    /// glBufferData: a new store of `size` bytes, zeroed, then filled by `fill` (the
    /// program's data, if any). A mapped buffer is unmapped first, as in Mesa. Out of
    /// memory: GL_OUT_OF_MEMORY and the buffer as it was.
    pub fn buffer_data(
        &mut self,
        target: GLenum,
        size: isize,
        usage: GLenum,
        fill: impl FnOnce(&mut [u8]),
    ) -> GlResult {
        self.bound_object(target)?;
        if size < 0 {
            return Err(invalid_value(format!("size {size} is negative")));
        }
        if !usage_valid(usage) {
            return bad_enum("buffer usage", usage);
        }
        let size = size as usize;
        if size > MAX_BUFFER_SIZE {
            return Err(crate::memory::OutOfMemory.into());
        }
        let mut store = crate::memory::filled(size, 0u8)?.into_boxed_slice();
        fill(&mut store);
        let object = self.bound_object(target)?;
        (object.store, object.usage, object.mapped) = (store, usage, None);
        Ok(())
    }

    /// glBufferSubData: `write` fills bytes `offset..offset + size` of the store.
    pub fn buffer_sub_data(
        &mut self,
        target: GLenum,
        offset: isize,
        size: isize,
        write: impl FnOnce(&mut [u8]),
    ) -> GlResult {
        let object = self.bound_object(target)?;
        let range = range(offset, size, object.store.len())?;
        if object.mapped.is_some() {
            return Err(invalid_operation("the buffer is mapped"));
        }
        if !range.is_empty() {
            write(&mut object.store[range]);
        }
        Ok(())
    }

    /// glGetBufferSubData: `read` gets bytes `offset..offset + size` of the store.
    pub fn get_buffer_sub_data(
        &mut self,
        target: GLenum,
        offset: isize,
        size: isize,
        read: impl FnOnce(&[u8]),
    ) -> GlResult {
        let object = self.bound_object(target)?;
        let range = range(offset, size, object.store.len())?;
        if object.mapped.is_some() {
            return Err(invalid_operation("the buffer is mapped"));
        }
        if !range.is_empty() {
            read(&object.store[range]);
        }
        Ok(())
    }

    /// glMapBuffer: the store's address. The access is checked before the target,
    /// and an empty buffer cannot be mapped (GL_INVALID_OPERATION), as in Mesa.
    pub fn map_buffer(&mut self, target: GLenum, access: GLenum) -> GlResult<usize> {
        self.outside_begin_end()?;
        if !map_access(access) {
            return bad_enum("map access", access);
        }
        let object = self.bound_object(target)?;
        if object.mapped.is_some() {
            return Err(invalid_operation("the buffer is already mapped"));
        }
        if object.store.is_empty() {
            return Err(invalid_operation("the buffer has no data store"));
        }
        let flags = match access {
            GL_READ_ONLY => GL_MAP_READ_BIT,
            GL_WRITE_ONLY => GL_MAP_WRITE_BIT,
            _ => GL_MAP_READ_BIT | GL_MAP_WRITE_BIT,
        };
        let length = object.store.len();
        object.mapped = Some(Mapping {
            flags,
            offset: 0,
            length,
        });
        Ok(object.store.as_mut_ptr() as usize)
    }

    /// glMapBufferRange (ARB_map_buffer_range): the address of bytes `offset..offset +
    /// length` of the store, with Mesa's errors in its order. The store is the
    /// mapping's memory, so invalidating leaves the old contents (the spec allows any)
    /// and flushes have nothing to do.
    pub fn map_buffer_range(
        &mut self,
        target: GLenum,
        offset: isize,
        length: isize,
        access: GLbitfield,
    ) -> GlResult<usize> {
        self.outside_begin_end()?;
        let object = self.bound_object(target)?;
        if offset < 0 {
            return Err(invalid_value(format!("offset {offset} is negative")));
        }
        if length < 0 {
            return Err(invalid_value(format!("length {length} is negative")));
        }
        if length == 0 {
            return Err(invalid_operation("length is 0"));
        }
        check_map_bits(access)?;
        let range = range(offset, length, object.store.len())?;
        if object.mapped.is_some() {
            return Err(invalid_operation("the buffer is already mapped"));
        }
        object.mapped = Some(Mapping {
            flags: access,
            offset: range.start,
            length: range.len(),
        });
        Ok(object.store[range].as_mut_ptr() as usize)
    }

    /// glFlushMappedBufferRange: checks the range against the mapping, which must have
    /// been made with GL_MAP_FLUSH_EXPLICIT_BIT (the writes are in the store already).
    pub fn flush_mapped_buffer_range(
        &mut self,
        target: GLenum,
        offset: isize,
        length: isize,
    ) -> GlResult {
        self.outside_begin_end()?;
        let object = self.bound_object(target)?;
        if offset < 0 {
            return Err(invalid_value(format!("offset {offset} is negative")));
        }
        if length < 0 {
            return Err(invalid_value(format!("length {length} is negative")));
        }
        let Some(mapping) = object.mapped else {
            return Err(invalid_operation("the buffer is not mapped"));
        };
        if mapping.flags & GL_MAP_FLUSH_EXPLICIT_BIT == 0 {
            return Err(invalid_operation(
                "the mapping was made without GL_MAP_FLUSH_EXPLICIT_BIT",
            ));
        }
        range(offset, length, mapping.length)?;
        Ok(())
    }

    pub fn unmap_buffer(&mut self, target: GLenum) -> GlResult<bool> {
        let object = self.bound_object(target)?;
        if object.mapped.take().is_none() {
            return Err(invalid_operation("the buffer is not mapped"));
        }
        Ok(true)
    }

    /// glGetBufferParameteriv. GL_BUFFER_ACCESS is the mapping's access while mapped
    /// and GL_READ_WRITE otherwise, as Mesa reports it.
    pub fn buffer_parameter(&mut self, target: GLenum, pname: GLenum) -> GlResult<i32> {
        let object = self.bound_object(target)?;
        Ok(match pname {
            GL_BUFFER_SIZE => object.store.len() as i32,
            GL_BUFFER_USAGE => object.usage as i32,
            GL_BUFFER_ACCESS => object.mapped.map_or(GL_READ_WRITE, |m| m.access()) as i32,
            GL_BUFFER_MAPPED => i32::from(object.mapped.is_some()),
            GL_BUFFER_ACCESS_FLAGS => object.mapped.map_or(0, |m| m.flags) as i32,
            GL_BUFFER_MAP_OFFSET => object.mapped.map_or(0, |m| m.offset) as i32,
            GL_BUFFER_MAP_LENGTH => object.mapped.map_or(0, |m| m.length) as i32,
            _ => return bad_enum("buffer parameter", pname),
        })
    }

    /// glGetBufferPointerv: the mapped address, or 0 (NULL) when not mapped.
    pub fn buffer_pointer(&mut self, target: GLenum, pname: GLenum) -> GlResult<usize> {
        self.outside_begin_end()?;
        if pname != GL_BUFFER_MAP_POINTER {
            return bad_enum("buffer pointer name", pname);
        }
        let object = self.bound_object(target)?;
        Ok(match object.mapped {
            Some(mapping) => object.store[mapping.offset..].as_mut_ptr() as usize,
            None => 0,
        })
    }

    /// Runs `f` with the buffer objects lent out of the context (a draw reads their
    /// stores while it feeds vertices into the context); they are back afterwards,
    /// also when `f` panics.
    pub fn with_buffers<R>(&mut self, f: impl FnOnce(&mut Context, &Buffers) -> R) -> R {
        let buffers = std::mem::take(&mut self.buffers);
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| f(self, &buffers)));
        self.buffers = buffers;
        result.unwrap_or_else(|panic| std::panic::resume_unwind(panic))
    }

    /// The buffer bound to GL_PIXEL_PACK_BUFFER (`pack`) or GL_PIXEL_UNPACK_BUFFER; 0 for
    /// none (the pixel commands then take client memory).
    pub fn pixel_buffer(&self, pack: bool) -> BufferId {
        let pixels = &self.client.pixel_buffers;
        if pack {
            pixels.pack
        } else {
            pixels.unpack
        }
    }

    /// The bytes `offset..offset + size` of pixel buffer `id` that a pixel command's
    /// image covers (`size`: from its first byte to just past its last pixel, as Mesa's
    /// `_mesa_validate_pbo_access` counts), GL_INVALID_OPERATION when they reach past the
    /// store's end, `offset` is not a multiple of `access.align`, or the buffer is mapped
    /// (unless `access.while_mapped`). An empty image is checked for the offset, an empty
    /// store and the mapping.
    pub fn pixel_buffer_range(
        &self,
        id: BufferId,
        offset: usize,
        size: usize,
        access: PixelAccess,
    ) -> GlResult<std::ops::Range<usize>> {
        let align = access.align;
        let object = self.buffers.get(id).expect("a bound buffer exists");
        let len = object.store.len();
        // Mesa's order (`_mesa_validate_pbo_access`, then the mapping): the datum rule
        // holds for an empty image too.
        if !offset.is_multiple_of(align.max(1)) {
            return Err(invalid_operation(format!(
                "offset {offset} into the pixel buffer is not a multiple of {align}"
            )));
        }
        if len == 0 && access.empty_store_fails {
            return Err(invalid_operation("the pixel buffer has no data store"));
        }
        let range = match offset.checked_add(size) {
            _ if size == 0 => 0..0,
            Some(end) if end <= len => offset..end,
            _ => {
                return Err(invalid_operation(format!(
                    "the image ({size} bytes at offset {offset}) reaches past the pixel \
                     buffer's {len} bytes"
                )))
            }
        };
        if object.mapped.is_some() && !access.while_mapped {
            return Err(invalid_operation("the pixel buffer is mapped"));
        }
        Ok(range)
    }

    /// Runs `f` with the store of buffer `id` lent out of the context (a pixel command
    /// reads or writes it while it works on the context); it is back afterwards, also
    /// when `f` panics.
    pub fn with_buffer_store<R>(
        &mut self,
        id: BufferId,
        f: impl FnOnce(&mut Context, &mut [u8]) -> R,
    ) -> R {
        let object = self.buffers.objects.get_mut(&id);
        let mut store = object
            .map(|o| std::mem::take(&mut o.store))
            .unwrap_or_default();
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| f(self, &mut store)));
        if let Some(object) = self.buffers.objects.get_mut(&id) {
            object.store = store;
        }
        result.unwrap_or_else(|panic| std::panic::resume_unwind(panic))
    }

    /// glPopClientAttrib's bindings: a saved binding of a buffer deleted since is
    /// bound again by its name (a new, empty buffer), as Mesa does.
    pub(crate) fn rebind_deleted(&mut self, id: BufferId) -> BufferId {
        match self.buffers.objects.get(&id) {
            Some(o) if o.deleted => self.buffers.object_for(o.name),
            Some(_) => id,
            None => 0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::Visual;

    #[test]
    fn names_continue_after_the_largest() {
        let mut c = Context::new(Visual::default());
        assert_eq!(c.gen_buffers(3).unwrap(), [1, 2, 3]);
        c.delete_buffers(&[2]).unwrap();
        assert_eq!(c.gen_buffers(2).unwrap(), [4, 5]);
        c.bind_buffer(GL_ARRAY_BUFFER, 77).unwrap();
        assert_eq!(c.gen_buffers(1).unwrap(), [78]);
        assert!(c.is_buffer(77).unwrap());
        assert!(!c.is_buffer(78).unwrap(), "generated, not yet bound");
    }

    #[test]
    fn out_of_memory_keeps_the_store() {
        let mut c = Context::new(Visual::default());
        c.bind_buffer(GL_ARRAY_BUFFER, 1).unwrap();
        c.buffer_data(GL_ARRAY_BUFFER, 4, GL_STREAM_DRAW, |s| s.fill(7))
            .unwrap();
        let huge = c.buffer_data(GL_ARRAY_BUFFER, isize::MAX, GL_STATIC_DRAW, |_| {});
        assert_eq!(huge.unwrap_err().code, GL_OUT_OF_MEMORY);
        assert_eq!(c.buffer_parameter(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), Ok(4));
        let mut read = Vec::new();
        c.get_buffer_sub_data(GL_ARRAY_BUFFER, 0, 4, |s| read.extend_from_slice(s))
            .unwrap();
        assert_eq!(read, [7; 4]);
    }

    #[test]
    fn a_pushed_array_keeps_a_deleted_buffer() {
        let mut c = Context::new(Visual::default());
        c.bind_buffer(GL_ARRAY_BUFFER, 5).unwrap();
        c.buffer_data(GL_ARRAY_BUFFER, 8, GL_STATIC_DRAW, |s| s.fill(1))
            .unwrap();
        let kind = crate::state::client::ArrayKind::Vertex;
        c.array_pointer(kind, 2, GL_FLOAT, 0, 0).unwrap();
        c.push_client_attrib(GL_CLIENT_VERTEX_ARRAY_BIT).unwrap();
        c.delete_buffers(&[5]).unwrap();
        assert_eq!(c.client.arrays.vertex.buffer, 0);
        assert!(!c.is_buffer(5).unwrap());
        c.pop_client_attrib().unwrap();
        let id = c.client.arrays.vertex.buffer;
        assert_eq!(c.buffers.get(id).map(|o| o.store().len()), Some(8));
        assert!(c.is_buffer(5).unwrap(), "the binding is restored by name");
        assert_ne!(c.client.arrays.array_buffer, id);
        c.delete_buffers(&[5]).unwrap();
        c.array_pointer(kind, 2, GL_FLOAT, 0, 0).unwrap();
        c.collect_buffers();
        assert!(c.buffers.objects.is_empty());
    }
}
