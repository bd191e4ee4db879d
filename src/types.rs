//! The C types of `<GL/gl.h>`, as Rust aliases (cbindgen turns them into the typedefs).

pub type GLenum = u32;
pub type GLboolean = u8;
pub type GLbitfield = u32;
pub type GLbyte = i8;
pub type GLshort = i16;
pub type GLint = i32;
pub type GLsizei = i32;
pub type GLubyte = u8;
pub type GLushort = u16;
pub type GLuint = u32;
pub type GLfloat = f32;
pub type GLclampf = f32;
pub type GLdouble = f64;
pub type GLclampd = f64;
pub type GLvoid = core::ffi::c_void;
pub type GLintptr = isize;
pub type GLsizeiptr = isize;
