//! softgl: fixed-function OpenGL 1.x in software. The pipeline stages live one per folder
//! (see DESIGN.md): `abi` (the C boundary) → `state` → `vertex` → `primitive` → `raster`
//! → `fragment` → `framebuffer`, with `pixels` for readback and `winsys` for OSMesa.

pub mod abi;
pub mod enums;
pub mod fragment;
pub mod framebuffer;
pub mod pixels;
pub mod primitive;
pub mod raster;
pub mod state;
pub mod types;
pub mod vertex;
pub mod winsys;
