//! The current raster position (glRasterPos / glWindowPos) and pixel zoom, used by
//! glBitmap and glDrawPixels.

/// Raster-position state (GL 1.5 §2.13) and glPixelZoom factors.
#[derive(Clone, Debug, PartialEq)]
pub struct RasterState {
    /// Window coordinates x, y, z and the clip w of the current raster position.
    pub position: [f32; 4],
    pub valid: bool,
    pub color: [f32; 4],
    pub tex_coord: [f32; 4],
    pub distance: f32,
    pub zoom: [f32; 2],
}

impl Default for RasterState {
    fn default() -> Self {
        RasterState {
            position: [0.0, 0.0, 0.0, 1.0],
            valid: true,
            color: [1.0; 4],
            tex_coord: [0.0, 0.0, 0.0, 1.0],
            distance: 0.0,
            zoom: [1.0, 1.0],
        }
    }
}
