//! Rasterization: window-space primitives to fragments, following llvmpipe's conventions
//! (DESIGN.md, "Rules that decide pixels"): vertex positions snap to 1/256 pixel, pixel
//! centres at +½, a centre exactly on a left or bottom edge is drawn. Attributes are plane
//! equations evaluated at pixel centres; colour is perspective-correct, depth linear.

pub mod fixed;
pub mod line;
pub mod pixel_rect;
pub mod point;
pub mod sprite;
pub mod triangle;

/// A vertex after clipping, perspective divide and viewport transform.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RasterVertex {
    /// Window x, y (pixels, origin bottom-left, pixel centres at +0.5), window z in [0,1],
    /// and 1/w_clip.
    pub pos: [f32; 4],
    /// RGBA colour in [0,1] (already clamped; for flat shading all vertices already carry
    /// the provoking colour).
    pub color: [f32; 4],
}

/// Half-open pixel rectangle fragments must lie in (framebuffer ∩ scissor);
/// x0 <= x < x1, y0 <= y < y1.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClipRect {
    pub x0: i32,
    pub y0: i32,
    pub x1: i32,
    pub y1: i32,
}

impl ClipRect {
    pub fn is_empty(&self) -> bool {
        self.x0 >= self.x1 || self.y0 >= self.y1
    }

    /// The pixels in both rectangles.
    pub fn intersect(self, other: ClipRect) -> ClipRect {
        ClipRect {
            x0: self.x0.max(other.x0),
            y0: self.y0.max(other.y0),
            x1: self.x1.min(other.x1),
            y1: self.y1.min(other.y1),
        }
    }
}
