//! The C boundary: `extern "C"` GL entry points. Each one converts its arguments and calls
//! the core through [`gl`] / [`gl_or`], which catch panics, find the current context (no
//! context: a no-op returning 0 / NULL), and record the first error. No GL logic here.

mod core_api;
mod immediate;

use crate::state::{Context, GlResult};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::OnceLock;

/// Whether `SOFTGL_DEBUG` asks for each error on stderr.
fn debug_enabled() -> bool {
    static DEBUG: OnceLock<bool> = OnceLock::new();
    *DEBUG.get_or_init(|| std::env::var("SOFTGL_DEBUG").is_ok_and(|v| !v.is_empty() && v != "0"))
}

/// Calls `f` on the current context on behalf of GL function `name`; returns `default`
/// when there is no current context, on error, or if the core panicked.
pub fn gl_or<R>(name: &'static str, default: R, f: impl FnOnce(&mut Context) -> GlResult<R>) -> R {
    let result = catch_unwind(AssertUnwindSafe(|| {
        crate::winsys::with_current(|ctx| match f(ctx) {
            Ok(value) => Some(value),
            Err(error) => {
                if debug_enabled() {
                    eprintln!("softgl: {name}: {}: {}", error.code_name(), error.reason);
                }
                ctx.record(error);
                None
            }
        })
    }));
    match result {
        Ok(Some(Some(value))) => value,
        Ok(_) => default,
        Err(_) => {
            eprintln!("softgl: {name}: internal error (panic caught at the C boundary)");
            default
        }
    }
}

/// [`gl_or`] with the type's default (0, false, ()) as the fallback.
pub fn gl<R: Default>(name: &'static str, f: impl FnOnce(&mut Context) -> GlResult<R>) -> R {
    gl_or(name, R::default(), f)
}

/// Reads the `N` values a GL vector argument (`glColor3fv(v)`) points to; None for NULL.
///
/// # Safety
/// `p` is NULL or points to at least `N` readable values, which the GL spec requires of
/// the caller for the function's `pname`/arity.
pub unsafe fn read_array<T: Copy, const N: usize>(p: *const T) -> Option<[T; N]> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-NULL and N elements readable per this function's contract; unaligned
    // reads keep odd C pointers safe.
    Some(std::array::from_fn(|i| unsafe {
        p.add(i).read_unaligned()
    }))
}

/// A vertex component type of the C API and its conversions (GL 2.1 table 2.9, with
/// Mesa's macros for the signed normalised forms).
pub trait Component: Copy {
    /// The value as a float (glVertex, glTexCoord).
    fn value(self) -> f32;
    /// The value normalised to [0, 1] or [-1, 1] (integer glColor, glNormal).
    fn normalized(self) -> f32;
}

macro_rules! component {
    ($t:ty, |$x:ident| $norm:expr) => {
        impl Component for $t {
            #[inline]
            fn value(self) -> f32 {
                self as f32
            }
            #[inline]
            fn normalized(self) -> f32 {
                let $x = self;
                $norm
            }
        }
    };
}

component!(i8, |x| (2.0 * x as f32 + 1.0) * (1.0 / 255.0));
component!(u8, |x| x as f32 / 255.0);
component!(i16, |x| (2.0 * x as f32 + 1.0) * (1.0 / 65535.0));
component!(u16, |x| x as f32 / 65535.0);
component!(i32, |x| ((2.0 * x as f64 + 1.0) / 4294967295.0) as f32);
component!(u32, |x| (x as f64 / 4294967295.0) as f32);
component!(f32, |x| x);
component!(f64, |x| x as f32);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalisation_matches_mesa() {
        assert_eq!(255u8.normalized(), 1.0);
        assert_eq!(127i8.normalized(), 1.0);
        assert_eq!((-128i8).normalized(), -1.0);
        assert_eq!(u32::MAX.normalized(), 1.0);
        assert_eq!(i32::MAX.normalized(), 1.0);
        assert_eq!(65535u16.normalized(), 1.0);
    }

    #[test]
    fn no_context_is_a_no_op() {
        assert_eq!(gl("glTest", |_| Ok(7)), 0);
    }
}
