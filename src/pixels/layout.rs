//! Where an image's rows and pixels lie in client memory (GL 1.5 §3.6.4, figure 3.8).
//!
//! A row holds `row_length` pixels (or `width` when it is 0), padded to a multiple of
//! `alignment` bytes; the image starts `skip_rows` rows and `skip_pixels` pixels in.
//! Mesa rounds every row up to the alignment; the spec's "no padding when the element
//! size is at least the alignment" gives the same strides, since element sizes and
//! alignments are powers of two. `GL_BITMAP` rows are bits, most significant first (or
//! least significant first with `lsb_first`), padded the same way in bytes.
//!
//! All sizes are computed with checked arithmetic: an image that does not fit in `usize`
//! is `GL_INVALID_VALUE`, never a wrapped offset.

use super::{PackError, PixelStore};

/// How big one pixel is in client memory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PixelSize {
    Bytes(usize),
    /// One bit (`GL_BITMAP`).
    Bit,
}

/// The memory layout of one `width` x `height` image.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layout {
    pub pixel: PixelSize,
    /// Bytes from the start of one row to the start of the next.
    pub row_stride: usize,
    pub skip_rows: usize,
    pub skip_pixels: usize,
    /// Bytes from the start of memory to one past the last byte the image covers
    /// (0 for an empty image).
    pub size: usize,
}

const TOO_BIG: PackError = PackError::InvalidValue("image too large for the address space");

fn non_negative(v: i32) -> Result<usize, PackError> {
    usize::try_from(v).map_err(|_| PackError::InvalidValue("negative pixel-store parameter"))
}

impl Layout {
    /// The layout of a `width` x `height` image under `store`.
    pub fn new(
        store: &PixelStore,
        width: usize,
        height: usize,
        pixel: PixelSize,
    ) -> Result<Layout, PackError> {
        let alignment = match store.alignment {
            1 | 2 | 4 | 8 => store.alignment as usize,
            _ => {
                return Err(PackError::InvalidValue(
                    "pixel-store alignment must be 1, 2, 4 or 8",
                ))
            }
        };
        let row_length = match non_negative(store.row_length)? {
            0 => width,
            n => n,
        };
        let skip_rows = non_negative(store.skip_rows)?;
        let skip_pixels = non_negative(store.skip_pixels)?;

        // Bytes a row's pixels need, and the bytes the first `n` pixels of a row reach.
        let span = |n: usize| -> Option<usize> {
            match pixel {
                PixelSize::Bytes(b) => n.checked_mul(b),
                PixelSize::Bit => Some(n.div_ceil(8)),
            }
        };
        let row_stride = span(row_length)
            .and_then(|b| b.checked_next_multiple_of(alignment))
            .ok_or(TOO_BIG)?;
        let size = if width == 0 || height == 0 {
            0
        } else {
            skip_rows
                .checked_add(height - 1)
                .and_then(|rows| rows.checked_mul(row_stride))
                .zip(skip_pixels.checked_add(width).and_then(span))
                .and_then(|(rows, last)| rows.checked_add(last))
                .ok_or(TOO_BIG)?
        };
        Ok(Layout {
            pixel,
            row_stride,
            skip_rows,
            skip_pixels,
            size,
        })
    }

    /// Byte offset of the start of image row `row` (before `skip_pixels`). Cannot
    /// overflow for a row of the image: it is at most `size`, which `new` checked.
    pub fn row_start(&self, row: usize) -> usize {
        (self.skip_rows + row) * self.row_stride
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn store(alignment: i32, row_length: i32, skip_rows: i32, skip_pixels: i32) -> PixelStore {
        PixelStore {
            alignment,
            row_length,
            skip_rows,
            skip_pixels,
            ..PixelStore::default()
        }
    }

    #[test]
    fn rows_round_up_to_the_alignment() {
        let l = Layout::new(&store(4, 0, 0, 0), 3, 2, PixelSize::Bytes(3)).unwrap();
        assert_eq!((l.row_stride, l.size), (12, 12 + 9));
        let l = Layout::new(&store(1, 0, 0, 0), 3, 2, PixelSize::Bytes(3)).unwrap();
        assert_eq!((l.row_stride, l.size), (9, 18));
        let l = Layout::new(&store(8, 0, 0, 0), 3, 2, PixelSize::Bytes(4)).unwrap();
        assert_eq!((l.row_stride, l.size), (16, 28));
    }

    #[test]
    fn skips_and_row_length() {
        let l = Layout::new(&store(4, 7, 2, 3), 4, 3, PixelSize::Bytes(3)).unwrap();
        assert_eq!(l.row_stride, 24);
        assert_eq!(l.size, 4 * 24 + 7 * 3);
        assert_eq!(l.row_start(1), 3 * 24);
    }

    #[test]
    fn bitmap_rows() {
        let l = Layout::new(&store(1, 0, 0, 0), 13, 3, PixelSize::Bit).unwrap();
        assert_eq!((l.row_stride, l.size), (2, 6));
        let l = Layout::new(&store(4, 20, 1, 11), 12, 3, PixelSize::Bit).unwrap();
        assert_eq!((l.row_stride, l.size), (4, 3 * 4 + 3));
    }

    #[test]
    fn empty_and_huge() {
        let l = Layout::new(&store(4, 0, 5, 5), 0, 9, PixelSize::Bytes(4)).unwrap();
        assert_eq!(l.size, 0);
        let huge = Layout::new(
            &store(8, i32::MAX, i32::MAX, i32::MAX),
            i32::MAX as usize,
            i32::MAX as usize,
            PixelSize::Bytes(16),
        );
        if usize::BITS == 64 {
            // (2^31 * 2^35) overflows 64 bits.
            assert!(huge.is_err());
        }
        assert!(Layout::new(&store(3, 0, 0, 0), 1, 1, PixelSize::Bytes(1)).is_err());
        assert!(Layout::new(&store(4, -1, 0, 0), 1, 1, PixelSize::Bytes(1)).is_err());
    }
}
