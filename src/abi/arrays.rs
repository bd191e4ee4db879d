//! Vertex-array entry points. Array elements live in the program's memory or in buffer
//! objects, so fetching them is boundary work: each draw reads its elements here (once,
//! also when a display list records the draw, as the spec says) and replays them into
//! the core as immediate-mode attributes and vertices.
//!
//! Reads past a buffer's end are defined: an element whose bytes are not all inside
//! its buffer reads as zero components, as llvmpipe fetches it; an index in an element
//! buffer past its end reads as 0, and a draw whose indices start past the end or at an
//! offset that is not a multiple of the index size draws nothing (Mesa 22.3).

use super::{command, gl, gl_or, Component};
use crate::enums::*;
use crate::state::buffers::Buffers;
use crate::state::client::{type_size, ArrayKind, ArrayPointer, Arrays};
use crate::state::lists::Call;
use crate::state::{bad_enum, invalid_value, Context, GlResult};
use crate::types::*;

/// One element fetched from the enabled arrays.
#[derive(Clone, Copy, Debug, Default)]
struct Element {
    edge_flag: Option<bool>,
    /// Each texture unit's, for the units in `tex_units` (one bit each).
    tex_coords: [[f32; 4]; crate::texture::UNITS],
    tex_units: u8,
    color: Option<[f32; 4]>,
    normal: Option<[f32; 3]>,
    secondary_color: Option<[f32; 3]>,
    fog_coord: Option<f32>,
    position: Option<[f32; 4]>,
}

/// Reads the component of type `ty` at `p` as a float (normalised for colours and
/// normals).
///
/// # Safety
/// `p` points to a readable value of type `ty`.
unsafe fn component(p: *const u8, ty: GLenum, normalized: bool) -> f32 {
    let convert = |v: f32, n: f32| if normalized { n } else { v };
    // SAFETY: p points into the program's array (caller contract); reads are unaligned.
    unsafe {
        match ty {
            GL_BYTE => {
                let v = p.cast::<i8>().read_unaligned();
                convert(v.value(), v.normalized())
            }
            GL_UNSIGNED_BYTE => {
                let v = p.read_unaligned();
                convert(v.value(), v.normalized())
            }
            GL_SHORT => {
                let v = p.cast::<i16>().read_unaligned();
                convert(v.value(), v.normalized())
            }
            GL_UNSIGNED_SHORT => {
                let v = p.cast::<u16>().read_unaligned();
                convert(v.value(), v.normalized())
            }
            GL_INT => {
                let v = p.cast::<i32>().read_unaligned();
                convert(v.value(), v.normalized())
            }
            GL_UNSIGNED_INT => {
                let v = p.cast::<u32>().read_unaligned();
                convert(v.value(), v.normalized())
            }
            GL_DOUBLE => p.cast::<f64>().read_unaligned() as f32,
            _ => p.cast::<f32>().read_unaligned(),
        }
    }
}

/// Where element `i` of a buffer array starts, when all its `bytes` lie in its store.
#[inline(always)]
fn in_buffer(array: &ArrayPointer, store: &[u8], i: usize, bytes: usize) -> Option<*const u8> {
    let start = array.address.checked_add(i.checked_mul(array.step())?)?;
    let end = start.checked_add(bytes)?;
    (end <= store.len()).then(|| store[start..].as_ptr())
}

/// The stores of the enabled arrays that read buffer objects, looked up once a draw
/// (a lookup per vertex and array was a tenth of spheres_vbo); None for client arrays
/// and for a buffer that does not exist.
struct Stores<'a> {
    tex_coords: [Option<&'a [u8]>; crate::texture::UNITS],
    edge_flag: Option<&'a [u8]>,
    color: Option<&'a [u8]>,
    normal: Option<&'a [u8]>,
    secondary_color: Option<&'a [u8]>,
    fog_coord: Option<&'a [u8]>,
    vertex: Option<&'a [u8]>,
}

impl<'a> Stores<'a> {
    fn of(arrays: &Arrays, buffers: &'a Buffers) -> Self {
        let store = |a: &ArrayPointer| {
            (a.enabled && a.buffer != 0)
                .then(|| buffers.get(a.buffer).map(|b| b.store()))
                .flatten()
        };
        Stores {
            tex_coords: std::array::from_fn(|u| store(&arrays.tex_coords[u])),
            edge_flag: store(&arrays.edge_flag),
            color: store(&arrays.color),
            normal: store(&arrays.normal),
            secondary_color: store(&arrays.secondary_color),
            fog_coord: store(&arrays.fog_coord),
            vertex: store(&arrays.vertex),
        }
    }
}

/// Element `i` of an enabled array as four floats with the missing ones from `defaults`;
/// None when its address arithmetic overflows.
///
/// # Safety
/// A client array's address, stride and type describe readable memory for element `i`.
#[inline(always)]
unsafe fn fetch(
    array: &ArrayPointer,
    store: Option<&[u8]>,
    i: usize,
    normalized: bool,
    defaults: [f32; 4],
) -> Option<[f32; 4]> {
    if !array.enabled || (array.address == 0 && array.buffer == 0) {
        return None;
    }
    let (n, size) = ((array.size as usize).min(4), type_size(array.ty));
    let mut out = defaults;
    let p = if array.buffer == 0 {
        // The element's first byte, and its last component's, checked once.
        let start = array.address.checked_add(i.checked_mul(array.step())?)?;
        start.checked_add(n.saturating_sub(1) * size)?;
        start as *const u8
    } else if let Some(p) = store.and_then(|store| in_buffer(array, store, i, n * size)) {
        p
    } else {
        out[..n].fill(0.0);
        return Some(out);
    };
    if array.ty == GL_FLOAT {
        // The common case without the per-component type dispatch.
        for (c, slot) in out.iter_mut().enumerate().take(n) {
            // SAFETY: forwarded caller contract (a buffer element lies in its store);
            // the offset stays inside the element.
            *slot = unsafe { p.add(c * 4).cast::<f32>().read_unaligned() };
        }
        return Some(out);
    }
    for (c, slot) in out.iter_mut().enumerate().take(n) {
        // SAFETY: forwarded caller contract (a buffer element lies in its store);
        // the offset stays inside the element.
        *slot = unsafe { component(p.add(c * size), array.ty, normalized) };
    }
    Some(out)
}

/// Element `i` of every enabled array.
///
/// # Safety
/// The enabled client arrays describe readable memory for element `i`.
#[inline(always)]
unsafe fn fetch_element(arrays: &Arrays, stores: &Stores, i: usize) -> Element {
    let unit = [0.0, 0.0, 0.0, 1.0];
    let s = stores;
    let mut tex_coords = [unit; crate::texture::UNITS];
    let mut tex_units = 0;
    for (u, (array, out)) in arrays.tex_coords.iter().zip(&mut tex_coords).enumerate() {
        if array.enabled {
            // SAFETY: forwarded caller contract.
            if let Some(t) = unsafe { fetch(array, s.tex_coords[u], i, false, unit) } {
                *out = t;
                tex_units |= 1 << u;
            }
        }
    }
    // SAFETY: forwarded caller contract.
    unsafe {
        Element {
            edge_flag: fetch(&arrays.edge_flag, s.edge_flag, i, false, unit).map(|v| v[0] != 0.0),
            tex_coords,
            tex_units,
            color: fetch(&arrays.color, s.color, i, true, [0.0, 0.0, 0.0, 1.0]),
            normal: fetch(&arrays.normal, s.normal, i, true, unit).map(|v| [v[0], v[1], v[2]]),
            secondary_color: fetch(&arrays.secondary_color, s.secondary_color, i, true, unit)
                .map(|v| [v[0], v[1], v[2]]),
            fog_coord: fetch(&arrays.fog_coord, s.fog_coord, i, false, unit).map(|v| v[0]),
            position: fetch(&arrays.vertex, s.vertex, i, false, unit),
        }
    }
}

/// Feeds one element into the core: attributes first, the vertex last.
fn apply(c: &mut Context, e: &Element) {
    if let Some(flag) = e.edge_flag {
        c.edge_flag(flag);
    }
    let mut units = e.tex_units;
    while units != 0 {
        let unit = units.trailing_zeros() as usize;
        c.tex_coord(unit, e.tex_coords[unit]);
        units &= units - 1;
    }
    if let Some(color) = e.color {
        c.color(color);
    }
    if let Some(n) = e.normal {
        c.normal(n);
    }
    if let Some(color) = e.secondary_color {
        c.secondary_color(color);
    }
    if let Some(coord) = e.fog_coord {
        c.fog_coord([coord]);
    }
    if let Some(p) = e.position {
        c.vertex(p);
    }
}

/// Runs a draw of the elements `indices` of the current arrays, or records it while a
/// display list is compiled (the elements fetched now, as GL requires); `indexed` for
/// glDrawElements and glDrawRangeElements. Run at once, the elements go straight from
/// the arrays into the batch: staged in a vector first, they cost a tenth of the
/// spheres_array bench.
///
/// # Safety
/// Each index names a readable element of the enabled arrays.
unsafe fn draw(
    c: &mut Context,
    name: &'static str,
    mode: GLenum,
    indices: impl Iterator<Item = usize>,
    indexed: bool,
) -> GlResult {
    let arrays = c.client.arrays;
    let end = move |c: &mut Context| {
        (c.indexed_draw, c.array_draw) = (indexed, true);
        let result = c.end();
        (c.indexed_draw, c.array_draw) = (false, false);
        result
    };
    if !c.lists.is_compiling() {
        return keeping_current(c, |c| {
            c.with_buffers(|c, buffers| {
                let stores = Stores::of(&arrays, buffers);
                c.begin(mode)?;
                for i in indices {
                    // SAFETY: forwarded caller contract.
                    apply(c, &unsafe { fetch_element(&arrays, &stores, i) });
                }
                end(c)
            })
        });
    }
    let mut elements: Vec<Element> = crate::memory::with_capacity(indices.size_hint().0)?;
    let stores = Stores::of(&arrays, &c.buffers);
    // SAFETY: forwarded caller contract.
    elements.extend(indices.map(|i| unsafe { fetch_element(&arrays, &stores, i) }));
    command(c, name, Call::Other, move |c| {
        keeping_current(c, |c| {
            c.begin(mode)?;
            for e in &elements {
                apply(c, e);
            }
            end(c)
        })
    })
}

/// Runs an array draw, which goes through glBegin/glEnd here, and puts the current
/// values back after it: Mesa's array draws (made at once or called from a list) leave
/// them as they were (measured, arrays_current; piglit draw-vertices), where
/// glArrayElement sets them as glColor would.
fn keeping_current(c: &mut Context, draw: impl FnOnce(&mut Context) -> GlResult) -> GlResult {
    let current = c.state.current;
    let result = draw(c);
    if c.state.current != current {
        c.state.current = current;
    }
    result
}

#[no_mangle]
pub extern "C" fn glArrayElement(i: GLint) {
    gl("glArrayElement", |c| {
        if i < 0 {
            return Err(invalid_value("negative index"));
        }
        let stores = Stores::of(&c.client.arrays, &c.buffers);
        // SAFETY: the program's enabled arrays hold element i (GL's contract for the call).
        let element = unsafe { fetch_element(&c.client.arrays, &stores, i as usize) };
        command(c, "glArrayElement", Call::Other, move |c| {
            apply(c, &element);
            Ok(())
        })
    })
}

#[no_mangle]
pub extern "C" fn glDrawArrays(mode: GLenum, first: GLint, count: GLsizei) {
    gl("glDrawArrays", |c| {
        c.check_draw(mode, count)?;
        if first < 0 {
            return Err(invalid_value(format!("first {first} is negative")));
        }
        let (first, count) = (first as usize, count as usize);
        // SAFETY: the program's enabled arrays hold elements first..first+count.
        unsafe {
            draw(
                c,
                "glDrawArrays",
                mode,
                first..first.saturating_add(count),
                false,
            )
        }
    })
}

/// The indices of a draw: `count` of `ty` at `indices`, an address or, while a buffer is
/// bound to GL_ELEMENT_ARRAY_BUFFER, an offset into it (see the module's note for the
/// indices past its end).
///
/// # Safety
/// Without an element buffer, `indices` is NULL or points to `count` values of `ty`.
unsafe fn read_indices(
    c: &Context,
    count: usize,
    ty: GLenum,
    indices: *const GLvoid,
) -> GlResult<impl Iterator<Item = usize>> {
    let size = match ty {
        GL_UNSIGNED_BYTE => 1,
        GL_UNSIGNED_SHORT => 2,
        GL_UNSIGNED_INT => 4,
        _ => return bad_enum("index type", ty),
    };
    let decode = move |b: &[u8]| match size {
        1 => b[0] as usize,
        2 => u16::from_ne_bytes([b[0], b[1]]) as usize,
        _ => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as usize,
    };
    let (bytes, total) = match c.buffers.get(c.client.arrays.element_buffer) {
        Some(buffer) => {
            let (store, offset) = (buffer.store(), indices as usize);
            if offset % size != 0 || offset > store.len() {
                (&[][..], 0)
            } else {
                let whole = (store.len() - offset) / size;
                (&store[offset..offset + whole.min(count) * size], count)
            }
        }
        None if indices.is_null() => (&[][..], 0),
        // SAFETY: count indices of `size` bytes are readable (caller contract).
        None => unsafe {
            let bytes = std::slice::from_raw_parts(indices as *const u8, count * size);
            (bytes, count)
        },
    };
    let mut out: Vec<usize> = crate::memory::with_capacity(bytes.len() / size)?;
    out.extend(bytes.chunks_exact(size).map(decode));
    let past_end = total - out.len();
    Ok(out.into_iter().chain(std::iter::repeat_n(0, past_end)))
}

/// glDrawElements and glDrawRangeElements after their own checks.
///
/// # Safety
/// `indices` is NULL or points to `count` indices of `ty` naming readable elements.
unsafe fn draw_elements(
    name: &'static str,
    mode: GLenum,
    count: GLsizei,
    ty: GLenum,
    indices: *const GLvoid,
) {
    gl(name, |c| {
        c.check_draw(mode, count)?;
        // SAFETY: forwarded caller contract.
        let list = unsafe { read_indices(c, count as usize, ty, indices) }?;
        // SAFETY: each index names an element of the enabled arrays.
        unsafe { draw(c, name, mode, list, true) }
    })
}

/// # Safety
/// `indices` is NULL or points to `count` indices of `type_` naming readable elements.
#[no_mangle]
pub unsafe extern "C" fn glDrawElements(
    mode: GLenum,
    count: GLsizei,
    type_: GLenum,
    indices: *const GLvoid,
) {
    // SAFETY: forwarded caller contract.
    unsafe { draw_elements("glDrawElements", mode, count, type_, indices) }
}

/// # Safety
/// `indices` is NULL or points to `count` indices of `type_` naming readable elements.
#[no_mangle]
pub unsafe extern "C" fn glDrawRangeElements(
    mode: GLenum,
    start: GLuint,
    end: GLuint,
    count: GLsizei,
    type_: GLenum,
    indices: *const GLvoid,
) {
    if end < start {
        return gl("glDrawRangeElements", |_| Err(invalid_value("end < start")));
    }
    // SAFETY: forwarded caller contract.
    unsafe { draw_elements("glDrawRangeElements", mode, count, type_, indices) }
}

/// The values a C array argument points to, read where they are (a huge count must not
/// allocate a copy); none for NULL.
#[derive(Clone, Copy)]
struct CArray<T> {
    p: *const T,
    n: usize,
}

impl<T: Copy> CArray<T> {
    /// # Safety
    /// `p` is NULL or points to `n` readable values (a negative `n`: none).
    unsafe fn new(p: *const T, n: GLsizei) -> Self {
        let n = if p.is_null() { 0 } else { n.max(0) as usize };
        CArray { p, n }
    }

    fn iter(self) -> impl Iterator<Item = T> {
        // SAFETY: `new`'s contract: `n` values are readable at `p` (unaligned reads
        // keep odd C pointers safe).
        (0..self.n).map(move |i| unsafe { self.p.add(i).read_unaligned() })
    }
}

/// glMultiDrawArrays (GL 1.4): each of the `primcount` draws as the glDrawArrays Mesa
/// makes of it, after Mesa's checks of them all (see [`multi_draw`]); a draw with a
/// negative first draws nothing, with no error (Mesa checks none).
///
/// # Safety
/// `first` and `count` are NULL or point to `primcount` values each, naming readable
/// elements of the enabled arrays.
#[no_mangle]
pub unsafe extern "C" fn glMultiDrawArrays(
    mode: GLenum,
    first: *const GLint,
    count: *const GLsizei,
    primcount: GLsizei,
) {
    let name = "glMultiDrawArrays";
    gl(name, |c| {
        // SAFETY: the caller passes NULL or primcount values in each.
        let (firsts, counts) =
            unsafe { (CArray::new(first, primcount), CArray::new(count, primcount)) };
        let check = |compiling: bool| {
            if compiling {
                check_mode(mode)?;
                check_primcount(primcount)?;
            } else {
                check_primcount(primcount)?;
                check_mode(mode)?;
            }
            check_counts(counts)
        };
        multi_draw(c, name, check, |c| {
            for (first, count) in firsts.iter().zip(counts.iter()) {
                let (Ok(first), Ok(count @ 1..)) = (usize::try_from(first), usize::try_from(count))
                else {
                    continue;
                };
                let indices = first..first.saturating_add(count);
                // SAFETY: the program's enabled arrays hold elements first..first+count.
                unsafe { draw(c, name, mode, indices, false) }?;
            }
            Ok(())
        })
    })
}

/// glMultiDrawElements (GL 1.4): each of the `primcount` draws as the glDrawElements
/// Mesa makes of it, after Mesa's checks (see [`multi_draw`]); without an element
/// buffer, a NULL index pointer among them draws nothing at all.
///
/// # Safety
/// `count` and `indices` are NULL or point to `primcount` values each; each index
/// pointer is NULL or points to its count of indices naming readable elements.
#[no_mangle]
pub unsafe extern "C" fn glMultiDrawElements(
    mode: GLenum,
    count: *const GLsizei,
    type_: GLenum,
    indices: *const *const GLvoid,
    primcount: GLsizei,
) {
    let name = "glMultiDrawElements";
    gl(name, |c| {
        // SAFETY: the caller passes NULL or primcount values in each.
        let (counts, lists) = unsafe {
            (
                CArray::new(count, primcount),
                CArray::new(indices, primcount),
            )
        };
        let index_type = || match type_ {
            GL_UNSIGNED_BYTE | GL_UNSIGNED_SHORT | GL_UNSIGNED_INT => Ok(()),
            _ => bad_enum("index type", type_),
        };
        let check = |compiling: bool| {
            if compiling {
                // Mesa's list compiler: nothing for a negative primcount, the counts
                // before the type.
                check_mode(mode)?;
                check_counts(counts)?;
                index_type()
            } else {
                check_primcount(primcount)?;
                check_mode(mode)?;
                index_type()?;
                check_counts(counts)
            }
        };
        if c.client.arrays.element_buffer == 0 && lists.iter().any(|p| p.is_null()) {
            return multi_draw(c, name, check, |_| Ok(()));
        }
        multi_draw(c, name, check, |c| {
            for (count, list) in counts.iter().zip(lists.iter()) {
                let Ok(count @ 1..) = usize::try_from(count) else {
                    continue;
                };
                // SAFETY: forwarded caller contract.
                let list = unsafe { read_indices(c, count, type_, list) }?;
                // SAFETY: each index names an element of the enabled arrays.
                unsafe { draw(c, name, mode, list, true) }?;
            }
            Ok(())
        })
    })
}

/// A multi-draw after `check` (given whether a list is being compiled) accepts its
/// arguments, as Mesa 22.3 makes it: between glBegin and glEnd GL_INVALID_OPERATION
/// first; while a list is being compiled an error is recorded in the list and raised
/// when it runs (as well as now under GL_COMPILE_AND_EXECUTE), and `draws` records the
/// single draws.
fn multi_draw(
    c: &mut Context,
    name: &'static str,
    check: impl FnOnce(bool) -> GlResult,
    draws: impl FnOnce(&mut Context) -> GlResult,
) -> GlResult {
    let compiling = c.lists.is_compiling();
    if !compiling {
        c.outside_begin_end()?;
    }
    match check(compiling) {
        Err(error) if compiling => command(c, name, Call::Other, move |_| Err(error.clone())),
        Err(error) => Err(error),
        Ok(()) => draws(c),
    }
}

fn check_primcount(primcount: GLsizei) -> GlResult {
    if primcount < 0 {
        return Err(invalid_value(format!("primcount {primcount} is negative")));
    }
    Ok(())
}

fn check_mode(mode: GLenum) -> GlResult {
    match crate::primitive::Mode::from_gl(mode) {
        Some(_) => Ok(()),
        None => bad_enum("primitive mode", mode),
    }
}

/// GL_INVALID_VALUE for a negative count among a multi-draw's.
fn check_counts(counts: CArray<GLsizei>) -> GlResult {
    match counts.iter().enumerate().find(|&(_, n)| n < 0) {
        Some((i, n)) => Err(invalid_value(format!("count[{i}] {n} is negative"))),
        None => Ok(()),
    }
}

fn pointer(
    name: &'static str,
    kind: ArrayKind,
    size: GLint,
    ty: GLenum,
    stride: GLsizei,
    ptr: *const GLvoid,
) {
    let address = ptr as usize;
    gl(name, |c| c.array_pointer(kind, size, ty, stride, address))
}

#[no_mangle]
pub extern "C" fn glVertexPointer(
    size: GLint,
    type_: GLenum,
    stride: GLsizei,
    pointer_: *const GLvoid,
) {
    pointer(
        "glVertexPointer",
        ArrayKind::Vertex,
        size,
        type_,
        stride,
        pointer_,
    )
}

#[no_mangle]
pub extern "C" fn glNormalPointer(type_: GLenum, stride: GLsizei, pointer_: *const GLvoid) {
    pointer(
        "glNormalPointer",
        ArrayKind::Normal,
        3,
        type_,
        stride,
        pointer_,
    )
}

#[no_mangle]
pub extern "C" fn glColorPointer(
    size: GLint,
    type_: GLenum,
    stride: GLsizei,
    pointer_: *const GLvoid,
) {
    pointer(
        "glColorPointer",
        ArrayKind::Color,
        size,
        type_,
        stride,
        pointer_,
    )
}

#[no_mangle]
pub extern "C" fn glTexCoordPointer(
    size: GLint,
    type_: GLenum,
    stride: GLsizei,
    pointer_: *const GLvoid,
) {
    pointer(
        "glTexCoordPointer",
        ArrayKind::TexCoord,
        size,
        type_,
        stride,
        pointer_,
    )
}

#[no_mangle]
pub extern "C" fn glSecondaryColorPointer(
    size: GLint,
    type_: GLenum,
    stride: GLsizei,
    pointer_: *const GLvoid,
) {
    pointer(
        "glSecondaryColorPointer",
        ArrayKind::SecondaryColor,
        size,
        type_,
        stride,
        pointer_,
    )
}

#[no_mangle]
pub extern "C" fn glFogCoordPointer(type_: GLenum, stride: GLsizei, pointer_: *const GLvoid) {
    pointer(
        "glFogCoordPointer",
        ArrayKind::FogCoord,
        1,
        type_,
        stride,
        pointer_,
    )
}

#[no_mangle]
pub extern "C" fn glEdgeFlagPointer(stride: GLsizei, pointer_: *const GLvoid) {
    pointer(
        "glEdgeFlagPointer",
        ArrayKind::EdgeFlag,
        1,
        GL_UNSIGNED_BYTE,
        stride,
        pointer_,
    )
}

#[no_mangle]
pub extern "C" fn glIndexPointer(type_: GLenum, stride: GLsizei, pointer_: *const GLvoid) {
    pointer(
        "glIndexPointer",
        ArrayKind::Index,
        1,
        type_,
        stride,
        pointer_,
    )
}

#[no_mangle]
pub extern "C" fn glInterleavedArrays(format: GLenum, stride: GLsizei, pointer_: *const GLvoid) {
    let address = pointer_ as usize;
    gl("glInterleavedArrays", |c| {
        c.interleaved_arrays(format, stride, address)
    })
}

#[no_mangle]
pub extern "C" fn glEnableClientState(cap: GLenum) {
    gl("glEnableClientState", |c| c.enable_client_state(cap, true))
}

#[no_mangle]
pub extern "C" fn glDisableClientState(cap: GLenum) {
    gl("glDisableClientState", |c| {
        c.enable_client_state(cap, false)
    })
}

#[no_mangle]
pub extern "C" fn glPushClientAttrib(mask: GLbitfield) {
    gl("glPushClientAttrib", |c| c.push_client_attrib(mask))
}

#[no_mangle]
pub extern "C" fn glPopClientAttrib() {
    gl("glPopClientAttrib", Context::pop_client_attrib)
}

/// # Safety
/// `params` is NULL or points to one writable pointer.
#[no_mangle]
pub unsafe extern "C" fn glGetPointerv(pname: GLenum, params: *mut *mut GLvoid) {
    let address = gl_or("glGetPointerv", None, |c| {
        c.outside_begin_end()?;
        if let Some(address) = c.debug.pointer(pname) {
            return Ok(Some(address));
        }
        let kind = match pname {
            GL_VERTEX_ARRAY_POINTER => ArrayKind::Vertex,
            GL_NORMAL_ARRAY_POINTER => ArrayKind::Normal,
            GL_COLOR_ARRAY_POINTER => ArrayKind::Color,
            GL_TEXTURE_COORD_ARRAY_POINTER => ArrayKind::TexCoord,
            GL_EDGE_FLAG_ARRAY_POINTER => ArrayKind::EdgeFlag,
            GL_INDEX_ARRAY_POINTER => ArrayKind::Index,
            GL_SECONDARY_COLOR_ARRAY_POINTER => ArrayKind::SecondaryColor,
            GL_FOG_COORD_ARRAY_POINTER => ArrayKind::FogCoord,
            GL_FEEDBACK_BUFFER_POINTER => return Ok(Some(c.render.feedback.address)),
            GL_SELECTION_BUFFER_POINTER => return Ok(Some(c.render.select.address)),
            _ => return bad_enum("pointer name", pname),
        };
        Ok(Some(c.client.arrays.get(kind).address))
    });
    if let (Some(address), false) = (address, params.is_null()) {
        // SAFETY: params points to one writable pointer (caller contract).
        unsafe { params.write_unaligned(address as *mut GLvoid) };
    }
}

/// An EXT_vertex_array pointer command: the core one with `count`, the elements the
/// program says the array holds. Arrays are read as far as draws reach, as Mesa's
/// (which ignores `count`); a negative count is the extension's GL_INVALID_VALUE,
/// which Mesa does not record.
fn pointer_with_count(
    name: &'static str,
    kind: ArrayKind,
    (size, ty, stride): (GLint, GLenum, GLsizei),
    count: GLsizei,
    ptr: *const GLvoid,
) {
    let address = ptr as usize;
    gl(name, |c| {
        if count < 0 {
            return Err(invalid_value(format!("count {count} is negative")));
        }
        c.array_pointer(kind, size, ty, stride, address)?;
        c.set_array_count(kind, count);
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glVertexPointerEXT(
    size: GLint,
    type_: GLenum,
    stride: GLsizei,
    count: GLsizei,
    pointer_: *const GLvoid,
) {
    let layout = (size, type_, stride);
    pointer_with_count(
        "glVertexPointerEXT",
        ArrayKind::Vertex,
        layout,
        count,
        pointer_,
    )
}

#[no_mangle]
pub extern "C" fn glNormalPointerEXT(
    type_: GLenum,
    stride: GLsizei,
    count: GLsizei,
    pointer_: *const GLvoid,
) {
    let layout = (3, type_, stride);
    pointer_with_count(
        "glNormalPointerEXT",
        ArrayKind::Normal,
        layout,
        count,
        pointer_,
    )
}

#[no_mangle]
pub extern "C" fn glColorPointerEXT(
    size: GLint,
    type_: GLenum,
    stride: GLsizei,
    count: GLsizei,
    pointer_: *const GLvoid,
) {
    let layout = (size, type_, stride);
    pointer_with_count(
        "glColorPointerEXT",
        ArrayKind::Color,
        layout,
        count,
        pointer_,
    )
}

#[no_mangle]
pub extern "C" fn glIndexPointerEXT(
    type_: GLenum,
    stride: GLsizei,
    count: GLsizei,
    pointer_: *const GLvoid,
) {
    let layout = (1, type_, stride);
    pointer_with_count(
        "glIndexPointerEXT",
        ArrayKind::Index,
        layout,
        count,
        pointer_,
    )
}

#[no_mangle]
pub extern "C" fn glTexCoordPointerEXT(
    size: GLint,
    type_: GLenum,
    stride: GLsizei,
    count: GLsizei,
    pointer_: *const GLvoid,
) {
    let layout = (size, type_, stride);
    pointer_with_count(
        "glTexCoordPointerEXT",
        ArrayKind::TexCoord,
        layout,
        count,
        pointer_,
    )
}

#[no_mangle]
pub extern "C" fn glEdgeFlagPointerEXT(
    stride: GLsizei,
    count: GLsizei,
    pointer_: *const GLboolean,
) {
    let layout = (1, GL_UNSIGNED_BYTE, stride);
    let pointer_ = pointer_ as *const GLvoid;
    pointer_with_count(
        "glEdgeFlagPointerEXT",
        ArrayKind::EdgeFlag,
        layout,
        count,
        pointer_,
    )
}
