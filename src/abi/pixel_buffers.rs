//! Where a pixel command's image lies (ARB_pixel_buffer_object): in client memory at the
//! pointer, or, while a buffer is bound to GL_PIXEL_UNPACK_BUFFER (commands that read an
//! image) or GL_PIXEL_PACK_BUFFER (commands that write one), in that buffer's store at
//! the pointer taken as an offset. Every command that takes a client image goes through
//! here, so the buffer checks (GL_INVALID_OPERATION past the end, while mapped, at a
//! misaligned offset) are made once, and a display list compiled while an unpack buffer
//! is bound copies the image out of the buffer then, as Mesa's list compiler does (also
//! from a buffer the program has mapped: Mesa maps it for itself there).

use super::{gl, gl_cmd, gl_or, list_copy};
use crate::enums::*;
use crate::state::buffers::PixelAccess;
use crate::state::{Context, GlResult};
use crate::types::{GLenum, GLvoid};

/// The access of a command with images of pixel type `ty`: its pixel buffer offset is
/// a multiple of the bytes of one datum of it (`_mesa_sizeof_packed_type`); any offset
/// for GL_BITMAP and unknown types, which fail on their own.
pub fn datum_access(ty: GLenum) -> PixelAccess {
    PixelAccess::aligned(datum_size(ty))
}

/// The bytes of one datum of pixel type `ty`; 1 for GL_BITMAP and unknown types.
fn datum_size(ty: GLenum) -> usize {
    match ty {
        GL_SHORT
        | GL_UNSIGNED_SHORT
        | GL_UNSIGNED_SHORT_5_6_5
        | GL_UNSIGNED_SHORT_5_6_5_REV
        | GL_UNSIGNED_SHORT_4_4_4_4
        | GL_UNSIGNED_SHORT_4_4_4_4_REV
        | GL_UNSIGNED_SHORT_5_5_5_1
        | GL_UNSIGNED_SHORT_1_5_5_5_REV => 2,
        GL_INT
        | GL_UNSIGNED_INT
        | GL_FLOAT
        | GL_UNSIGNED_INT_8_8_8_8
        | GL_UNSIGNED_INT_8_8_8_8_REV
        | GL_UNSIGNED_INT_10_10_10_2
        | GL_UNSIGNED_INT_2_10_10_10_REV
        | GL_UNSIGNED_INT_24_8 => 4,
        GL_FLOAT_32_UNSIGNED_INT_24_8_REV => 8,
        _ => 1,
    }
}

/// The lowest address a program can map (Linux's `vm.mmap_min_addr`, 4096 when it
/// cannot be read): a non-NULL pointer below it is no client memory, most likely a pixel
/// buffer offset passed with no buffer bound, and is ignored as NULL is, not followed.
fn lowest_address() -> usize {
    static LOWEST: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *LOWEST.get_or_init(|| {
        std::fs::read_to_string("/proc/sys/vm/mmap_min_addr")
            .ok()
            .and_then(|s| s.trim().parse().ok())
            .unwrap_or(0)
            .max(4096)
    })
}

/// Whether client pointer `p` of command `name` may be followed (non-NULL and not in
/// the unmappable low pages; `SOFTGL_DEBUG` says why one is not).
fn followed(name: &str, p: *const GLvoid) -> bool {
    let address = p as usize;
    if address != 0 && address < lowest_address() {
        crate::state::error::note(
            name,
            &format!(
                "pointer {address:#x} is not client memory (no pixel buffer is bound): ignored"
            ),
        );
        return false;
    }
    address != 0
}

/// Runs `f` with the `size` bytes of a command's image that it reads: client memory at
/// `pointer` (None for NULL), or a copy of the bytes at offset `pointer` of the bound
/// unpack buffer, checked for `access`. None without a context or when the check
/// failed (its error recorded for `name`).
///
/// # Safety
/// With no unpack buffer bound, `pointer` is NULL or points to `size` readable bytes.
pub unsafe fn unpacked<R>(
    name: &'static str,
    pointer: *const GLvoid,
    size: usize,
    access: PixelAccess,
    f: impl FnOnce(Option<&[u8]>) -> R,
) -> Option<R> {
    let buffer = gl_or(name, None, |c: &mut Context| {
        Ok(Some(c.pixel_buffer(false)))
    })?;
    if buffer == 0 {
        let data = followed(name, pointer).then(|| {
            // SAFETY: non-NULL, and the caller provides `size` readable bytes for the
            // duration of this call.
            unsafe { std::slice::from_raw_parts(pointer as *const u8, size) }
        });
        return Some(f(data));
    }
    let mut f = Some(f);
    gl_or(name, None, |c| {
        let range = c.pixel_buffer_range(buffer, pointer as usize, size, access)?;
        let store = c
            .buffers
            .get(buffer)
            .expect("a bound buffer exists")
            .store();
        Ok(f.take().map(|f| f(Some(&store[range]))))
    })
}

/// An image command (glTexImage, glDrawPixels, glBitmap, ...): runs `run` with the
/// `size` bytes of its image (None: the command fails before it reads one, so none is
/// looked for) from client memory at `pointer` or from the bound unpack buffer at offset
/// `pointer` (checked for `access`), or records it in the list being compiled with a
/// copy of them.
/// `compiled: false` runs it at once even while compiling (proxy textures).
///
/// # Safety
/// With no unpack buffer bound, `pointer` is NULL or points to `size` readable bytes.
pub unsafe fn unpack_command(
    name: &'static str,
    pointer: *const GLvoid,
    size: Option<usize>,
    access: PixelAccess,
    compiled: bool,
    run: impl Fn(&mut Context, Option<&[u8]>) -> GlResult + Send + Sync + 'static,
) {
    let Some((compiling, buffer)) = gl_or(name, None, |c: &mut Context| {
        Ok(Some((c.lists.is_compiling(), c.pixel_buffer(false))))
    }) else {
        return;
    };
    let Some(size) = size else {
        return match compiling && compiled {
            true => gl_cmd(name, move |c| run(c, None)),
            false => gl(name, |c| run(c, None)),
        };
    };
    if compiling && compiled {
        // SAFETY: forwarded caller contract.
        let data = unsafe {
            unpacked(name, pointer, size, access.while_mapped(), |d| {
                list_copy(name, d)
            })
        };
        let data = data.flatten();
        return gl_cmd(name, move |c| run(c, data.as_deref()));
    }
    if buffer == 0 {
        // SAFETY: forwarded caller contract.
        return unsafe { unpacked(name, pointer, size, access, |d| gl(name, |c| run(c, d))) }
            .unwrap_or_default();
    }
    gl(name, |c| {
        let range = c.pixel_buffer_range(buffer, pointer as usize, size, access)?;
        c.with_buffer_store(buffer, |c, store| run(c, Some(&store[range])))
    })
}

/// A command that writes an image of `size` bytes (glReadPixels, glGetTexImage, ...):
/// `write` fills them, in client memory at `pointer` (nothing for NULL) or in the bound
/// pack buffer at offset `pointer`, checked for `access`.
///
/// # Safety
/// With no pack buffer bound, `pointer` is NULL or has room for `size` bytes.
pub unsafe fn pack_into(
    c: &mut Context,
    name: &'static str,
    pointer: *mut GLvoid,
    size: usize,
    access: PixelAccess,
    write: impl FnOnce(&mut Context, &mut [u8]) -> GlResult,
) -> GlResult {
    let buffer = c.pixel_buffer(true);
    if buffer == 0 {
        if !followed(name, pointer) {
            return Ok(());
        }
        // SAFETY: non-NULL, and the caller provides `size` writable bytes.
        let dst = unsafe { std::slice::from_raw_parts_mut(pointer as *mut u8, size) };
        return write(c, dst);
    }
    let checked = access.checked.unwrap_or(size).min(size);
    let range = c.pixel_buffer_range(buffer, pointer as usize, checked, access)?;
    if checked == size {
        return c.with_buffer_store(buffer, |c, store| write(c, &mut store[range]));
    }
    // Fewer bytes checked than written (glReadPixels' clipped region, laid out as the
    // whole one): the image is written to a copy, and what lies in the store kept.
    let mut image = crate::memory::filled(size, 0u8)?;
    c.with_buffer_store(buffer, |c, store| {
        let start = range.start.min(store.len());
        let kept = (store.len() - start).min(size);
        image[..kept].copy_from_slice(&store[start..start + kept]);
        write(c, &mut image)?;
        store[start..start + kept].copy_from_slice(&image[..kept]);
        Ok(())
    })
}
