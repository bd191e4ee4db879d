//! glReadPixels, glFlush and glFinish: the commands that hand the framebuffer's contents
//! out, to the program's memory or to the window system.

use super::{invalid_enum, invalid_operation, invalid_value, Context, GlError, GlResult};
use crate::pixels::{self, PackError, ReadSource};
use crate::types::GLenum;

pub(crate) fn pack_error(e: PackError) -> GlError {
    match e {
        PackError::InvalidEnum(why) => invalid_enum(why),
        PackError::InvalidValue(why) => invalid_value(why),
        PackError::InvalidOperation(why) => invalid_operation(why),
    }
}

impl Context {
    fn read_source(&self) -> ReadSource<'_> {
        let fb = &self.framebuffer;
        ReadSource {
            width: fb.width,
            height: fb.height,
            color: fb.color_buffer(self.read_color_buffer()),
            depth: fb.depth.as_ref().map(|d| (&d.values[..], d.bits)),
            stencil: fb.stencil.as_deref(),
        }
    }

    /// The bytes glReadPixels will write for these arguments (validating them).
    pub fn read_pixels_size(
        &self,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
    ) -> GlResult<usize> {
        self.outside_begin_end()?;
        pixels::packed_size(
            width,
            height,
            format,
            ty,
            &self.state.pack,
            &self.read_source(),
        )
        .map_err(pack_error)
    }

    #[allow(clippy::too_many_arguments)]
    pub fn read_pixels(
        &mut self,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
        dst: &mut [u8],
    ) -> GlResult {
        self.outside_begin_end()?;
        pixels::pack(
            x,
            y,
            width,
            height,
            format,
            ty,
            &self.state.pack,
            &self.read_source(),
            dst,
        )
        .map_err(pack_error)
    }

    /// glFlush: deliver the frame to the window system.
    pub fn flush(&mut self) -> GlResult {
        self.outside_begin_end()?;
        self.present();
        Ok(())
    }

    /// glFinish: as glFlush, and for a single-buffered drawable (OSMesa's) the frame
    /// counts as presented for SOFTGL_DUMP; double-buffered ones present at swaps.
    pub fn finish(&mut self) -> GlResult {
        self.flush()?;
        if !self.framebuffer.double_buffered() {
            crate::framebuffer::dump::dump_frame(&self.framebuffer);
        }
        Ok(())
    }

    /// Hands the framebuffer to the presenter, if the window system installed one.
    pub fn present(&mut self) {
        if let Some(presenter) = self.presenter.as_mut() {
            presenter.present(&self.framebuffer);
        }
    }
}
