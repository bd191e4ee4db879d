//! An OSMesa context made current in this process, for tests that call softgl's entry
//! points directly (`softgl::abi`), and the readback they compare.

use softgl::abi::*;
use softgl::enums::*;
use softgl::types::GLenum;
use softgl::winsys::{self, osmesa::ContextAttribs, osmesa::OsMesaContext};

/// A current context drawing into its own `width`×`height` RGBA buffer; not current
/// once dropped.
pub struct Current {
    pub width: i32,
    pub height: i32,
    _context: OsMesaContext,
    _buffer: Vec<u8>,
}

impl Current {
    /// A context with `depth_bits` and `stencil_bits`, rasterizing on `threads`
    /// threads (None: as many as softgl takes by default).
    pub fn new(
        width: i32,
        height: i32,
        (depth_bits, stencil_bits): (i32, i32),
        threads: Option<usize>,
    ) -> Self {
        let context = ContextAttribs {
            depth_bits,
            stencil_bits,
            ..Default::default()
        }
        .create()
        .expect("context");
        let mut buffer = vec![0u8; (width * height * 4) as usize];
        context
            .bind(
                buffer.as_mut_ptr() as usize,
                GL_UNSIGNED_BYTE,
                width,
                height,
            )
            .expect("bound");
        winsys::set_current(Some(context.context.clone()));
        if let Some(threads) = threads {
            winsys::with_current(|c| c.renderer.set_threads(threads));
        }
        Current {
            width,
            height,
            _context: context,
            _buffer: buffer,
        }
    }

    /// glReadPixels of the whole buffer as `format` of `bytes` bytes a pixel (unsigned
    /// bytes, rows packed), checking that no GL error is pending.
    pub fn read(&self, format: GLenum, bytes: usize) -> Vec<u8> {
        let mut pixels = vec![0u8; (self.width * self.height) as usize * bytes];
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        // SAFETY: the buffer holds width×height pixels of `bytes` bytes, rows packed.
        unsafe {
            glReadPixels(
                0,
                0,
                self.width,
                self.height,
                format,
                GL_UNSIGNED_BYTE,
                pixels.as_mut_ptr().cast(),
            )
        };
        assert_eq!(glGetError(), GL_NO_ERROR);
        pixels
    }
}

impl Drop for Current {
    fn drop(&mut self) {
        winsys::set_current(None);
    }
}
