//! The frame buffer configurations softgl's EGL offers, and eglChooseConfig's matching
//! and sorting (EGL 1.5 §3.4.1).
//!
//! softgl renders into 8-bit RGBA, so the configs are Mesa surfaceless platform's 8-bit
//! ones (RGBA8 and RGB8, each with no depth, depth 16, depth 24 and depth 24 + stencil 8,
//! each once more with 4 samples: EGL_SAMPLE_BUFFERS 1, EGL_SAMPLES 4, llvmpipe's count),
//! without its 10-bit and 32-bit-depth ones: pbuffers only, desktop GL only.
//!
//! An X11 display's configs are made from its screen's TrueColor visuals instead
//! (`crate::x11`): the same eight (four depth/stencil combinations, with and without
//! samples) for each kind of visual, RGB8 on depth-24 visuals and RGBA8 on depth-32 ones
//! (as Mesa's X11 configs), with EGL_WINDOW_BIT, EGL_PIXMAP_BIT and the visual as
//! EGL_NATIVE_VISUAL_ID. There eglChooseConfig matches EGL_NATIVE_VISUAL_ID (EGL_MESA_x11_native_visual_id): a config matches every visual of
//! its kind, as any of them makes the same window.

use crate::consts::*;
use std::ffi::c_ulong;

/// One configuration; its address is its EGLConfig handle.
#[derive(Debug)]
pub struct Config {
    pub id: EGLint,
    pub alpha: EGLint,
    pub depth: EGLint,
    pub stencil: EGLint,
    /// EGL_SAMPLES: 0, or 4 (`softgl::framebuffer::Multisample::SAMPLES`).
    pub samples: EGLint,
    /// An X11 display's config: the visual its windows have.
    pub x11: Option<X11Visual>,
}

/// The kind of X visual an X11 config renders to.
#[derive(Debug)]
pub struct X11Visual {
    pub screen: i32,
    /// EGL_NATIVE_VISUAL_ID: the screen's default visual when it is of this kind, else
    /// the kind's first.
    pub id: c_ulong,
    /// Every visual of the kind (the same depth and colour masks).
    pub ids: Vec<c_ulong>,
    pub depth: i32,
    pub masks: [c_ulong; 3],
}

const fn config(id: EGLint, alpha: EGLint, (depth, stencil): (EGLint, EGLint)) -> Config {
    Config {
        id,
        alpha,
        depth,
        stencil,
        samples: if (id - 1) % 8 >= 4 { MULTISAMPLE } else { 0 },
        x11: None,
    }
}

/// A multisample config's EGL_SAMPLES.
const MULTISAMPLE: EGLint = softgl::framebuffer::Multisample::SAMPLES as EGLint;

/// The X11 configs ever made (they live as long as the process: handles stay valid).
static X11_CONFIGS: std::sync::Mutex<Vec<&'static Config>> = std::sync::Mutex::new(Vec::new());

/// The depth/stencil combinations of every kind of buffer, in CONFIG_ID order.
pub const BUFFERS: [(EGLint, EGLint); 4] = [(0, 0), (16, 0), (24, 0), (24, 8)];

/// Makes (once for the process) the configs of one kind of X visual, ids from `first_id`:
/// the depth/stencil combinations without samples, then with.
pub fn x11_configs(visual: X11Visual, first_id: EGLint) -> Vec<&'static Config> {
    let alpha = if visual.depth == 32 { 8 } else { 0 };
    let mut all = crate::objects::lock(&X11_CONFIGS);
    let kinds = [0, MULTISAMPLE].map(|samples| BUFFERS.map(|b| (b, samples)));
    kinds
        .iter()
        .flatten()
        .enumerate()
        .map(|(i, &((depth, stencil), samples))| {
            let c: &'static Config = Box::leak(Box::new(Config {
                id: first_id + i as EGLint,
                alpha,
                depth,
                stencil,
                samples,
                x11: Some(X11Visual {
                    screen: visual.screen,
                    id: visual.id,
                    ids: visual.ids.clone(),
                    depth: visual.depth,
                    masks: visual.masks,
                }),
            }));
            all.push(c);
            c
        })
        .collect()
}

/// Every configuration, in CONFIG_ID order: RGBA8's depth/stencil combinations, the same
/// with samples, then RGB8's.
pub static CONFIGS: [Config; 16] = [
    config(1, 8, BUFFERS[0]),
    config(2, 8, BUFFERS[1]),
    config(3, 8, BUFFERS[2]),
    config(4, 8, BUFFERS[3]),
    config(5, 8, BUFFERS[0]),
    config(6, 8, BUFFERS[1]),
    config(7, 8, BUFFERS[2]),
    config(8, 8, BUFFERS[3]),
    config(9, 0, BUFFERS[0]),
    config(10, 0, BUFFERS[1]),
    config(11, 0, BUFFERS[2]),
    config(12, 0, BUFFERS[3]),
    config(13, 0, BUFFERS[0]),
    config(14, 0, BUFFERS[1]),
    config(15, 0, BUFFERS[2]),
    config(16, 0, BUFFERS[3]),
];

/// The largest pbuffer side (softgl's largest framebuffer, as OSMesa's).
pub const MAX_PBUFFER_SIZE: EGLint = 16384;

impl Config {
    /// The handle C sees.
    pub fn handle(&'static self) -> *mut std::ffi::c_void {
        self as *const Config as *mut std::ffi::c_void
    }

    /// The config behind a handle, if it is one of ours.
    pub fn from_handle(handle: *mut std::ffi::c_void) -> Option<&'static Config> {
        CONFIGS.iter().find(|c| c.handle() == handle).or_else(|| {
            crate::objects::lock(&X11_CONFIGS)
                .iter()
                .find(|c| c.handle() == handle)
                .copied()
        })
    }

    /// eglGetConfigAttrib's value of `attribute`; None for an attribute EGL does not
    /// define for configs.
    pub fn attrib(&self, attribute: EGLint) -> Option<EGLint> {
        if let Some(v) = &self.x11 {
            match attribute {
                EGL_NATIVE_VISUAL_ID => return Some(v.id as EGLint),
                EGL_NATIVE_VISUAL_TYPE => return Some(X_TRUE_COLOR),
                // Mesa's X11 configs all render to pixmaps too (measured on Xvfb: 40 of
                // 40), as softgl's do (a pixmap of the visual's depth).
                EGL_SURFACE_TYPE => return Some(EGL_WINDOW_BIT | EGL_PIXMAP_BIT | EGL_PBUFFER_BIT),
                // OpenGL ES 1 as well, as Mesa's X11 configs say: Debian's xscreensaver
                // 6.06 asks for EGL_OPENGL_ES_BIT and then binds EGL_OPENGL_API. No ES
                // context can be made (eglBindAPI(EGL_OPENGL_ES_API) fails: libEGL
                // finds no vendor for it), so the bit only lets such programs find the
                // config they then use for desktop GL.
                EGL_RENDERABLE_TYPE => return Some(EGL_OPENGL_BIT | EGL_OPENGL_ES_BIT),
                _ => {}
            }
        }
        Some(match attribute {
            EGL_BUFFER_SIZE => 24 + self.alpha,
            EGL_RED_SIZE | EGL_GREEN_SIZE | EGL_BLUE_SIZE => 8,
            EGL_ALPHA_SIZE => self.alpha,
            EGL_DEPTH_SIZE => self.depth,
            EGL_STENCIL_SIZE => self.stencil,
            EGL_CONFIG_ID => self.id,
            EGL_CONFIG_CAVEAT | EGL_NATIVE_VISUAL_TYPE | EGL_TRANSPARENT_TYPE => EGL_NONE,
            EGL_SAMPLES => self.samples,
            EGL_SAMPLE_BUFFERS => EGLint::from(self.samples > 0),
            EGL_LEVEL
            | EGL_NATIVE_VISUAL_ID
            | EGL_LUMINANCE_SIZE
            | EGL_ALPHA_MASK_SIZE
            | EGL_TRANSPARENT_RED_VALUE
            | EGL_TRANSPARENT_GREEN_VALUE
            | EGL_TRANSPARENT_BLUE_VALUE => 0,
            EGL_MAX_PBUFFER_WIDTH | EGL_MAX_PBUFFER_HEIGHT => MAX_PBUFFER_SIZE,
            EGL_MAX_PBUFFER_PIXELS => MAX_PBUFFER_SIZE * MAX_PBUFFER_SIZE,
            EGL_NATIVE_RENDERABLE | EGL_BIND_TO_TEXTURE_RGB | EGL_BIND_TO_TEXTURE_RGBA => {
                EGL_FALSE as EGLint
            }
            // Pbuffers do not swap; Mesa's configs say 0 and 1 as well.
            EGL_MIN_SWAP_INTERVAL => 0,
            EGL_MAX_SWAP_INTERVAL => 1,
            EGL_COLOR_BUFFER_TYPE => EGL_RGB_BUFFER,
            EGL_RENDERABLE_TYPE | EGL_CONFORMANT => EGL_OPENGL_BIT,
            EGL_SURFACE_TYPE => EGL_PBUFFER_BIT,
            _ => return None,
        })
    }
}

/// How eglChooseConfig compares a requested value with a config's (Table 3.4).
#[derive(Clone, Copy, PartialEq, Eq)]
enum Rule {
    AtLeast,
    Exact,
    Mask,
    /// Not compared: EGL_MAX_PBUFFER_*, EGL_MATCH_NATIVE_PIXMAP (as Mesa's eglconfig.c,
    /// which ignores it).
    Ignored,
    /// EGL_NATIVE_VISUAL_ID: any visual of an X11 config's kind (ignored elsewhere).
    Visual,
}

/// Each attribute eglChooseConfig accepts, with its rule and default.
const CRITERIA: [(EGLint, Rule, EGLint); 33] = [
    (EGL_BUFFER_SIZE, Rule::AtLeast, 0),
    (EGL_RED_SIZE, Rule::AtLeast, 0),
    (EGL_GREEN_SIZE, Rule::AtLeast, 0),
    (EGL_BLUE_SIZE, Rule::AtLeast, 0),
    (EGL_LUMINANCE_SIZE, Rule::AtLeast, 0),
    (EGL_ALPHA_SIZE, Rule::AtLeast, 0),
    (EGL_ALPHA_MASK_SIZE, Rule::AtLeast, 0),
    (EGL_BIND_TO_TEXTURE_RGB, Rule::Exact, EGL_DONT_CARE),
    (EGL_BIND_TO_TEXTURE_RGBA, Rule::Exact, EGL_DONT_CARE),
    (EGL_COLOR_BUFFER_TYPE, Rule::Exact, EGL_RGB_BUFFER),
    (EGL_CONFIG_CAVEAT, Rule::Exact, EGL_DONT_CARE),
    (EGL_CONFIG_ID, Rule::Exact, EGL_DONT_CARE),
    (EGL_CONFORMANT, Rule::Mask, 0),
    (EGL_DEPTH_SIZE, Rule::AtLeast, 0),
    (EGL_LEVEL, Rule::Exact, 0),
    (EGL_MATCH_NATIVE_PIXMAP, Rule::Ignored, EGL_NONE),
    (EGL_MAX_SWAP_INTERVAL, Rule::Exact, EGL_DONT_CARE),
    (EGL_MIN_SWAP_INTERVAL, Rule::Exact, EGL_DONT_CARE),
    (EGL_NATIVE_RENDERABLE, Rule::Exact, EGL_DONT_CARE),
    (EGL_NATIVE_VISUAL_TYPE, Rule::Exact, EGL_DONT_CARE),
    (EGL_RENDERABLE_TYPE, Rule::Mask, EGL_OPENGL_ES_BIT),
    (EGL_SAMPLE_BUFFERS, Rule::AtLeast, 0),
    (EGL_SAMPLES, Rule::AtLeast, 0),
    (EGL_STENCIL_SIZE, Rule::AtLeast, 0),
    (EGL_SURFACE_TYPE, Rule::Mask, EGL_WINDOW_BIT),
    (EGL_TRANSPARENT_TYPE, Rule::Exact, EGL_NONE),
    (EGL_TRANSPARENT_RED_VALUE, Rule::Exact, EGL_DONT_CARE),
    (EGL_TRANSPARENT_GREEN_VALUE, Rule::Exact, EGL_DONT_CARE),
    (EGL_TRANSPARENT_BLUE_VALUE, Rule::Exact, EGL_DONT_CARE),
    (EGL_MAX_PBUFFER_WIDTH, Rule::Ignored, 0),
    (EGL_MAX_PBUFFER_HEIGHT, Rule::Ignored, 0),
    (EGL_MAX_PBUFFER_PIXELS, Rule::Ignored, 0),
    (EGL_NATIVE_VISUAL_ID, Rule::Visual, EGL_DONT_CARE),
];

/// eglChooseConfig: the configs matching the (name, value) pairs, best first; Err(the
/// EGL error) for an attribute it does not take or a value out of range.
pub fn choose(
    configs: &[&'static Config],
    pairs: &[(EGLint, EGLint)],
) -> Result<Vec<&'static Config>, EGLint> {
    let mut wanted: Vec<(EGLint, Rule, EGLint)> = CRITERIA.to_vec();
    for &(name, value) in pairs {
        let entry = wanted
            .iter_mut()
            .find(|(n, ..)| *n == name)
            .ok_or(EGL_BAD_ATTRIBUTE)?;
        let dont_care_refused = matches!(name, EGL_LEVEL | EGL_MATCH_NATIVE_PIXMAP);
        if value == EGL_DONT_CARE && dont_care_refused {
            return Err(EGL_BAD_ATTRIBUTE);
        }
        entry.2 = value;
    }
    let requested = |name: EGLint| {
        wanted
            .iter()
            .find(|(n, ..)| *n == name)
            .map_or(EGL_DONT_CARE, |w| w.2)
    };
    let by_id = requested(EGL_CONFIG_ID);
    let mut matching: Vec<&'static Config> = configs
        .iter()
        .copied()
        .filter(|c| {
            if by_id != EGL_DONT_CARE {
                // "all other attributes are ignored" when EGL_CONFIG_ID is given.
                return c.id == by_id;
            }
            wanted.iter().all(|&(name, rule, value)| {
                let have = c.attrib(name).unwrap_or(0);
                value == EGL_DONT_CARE
                    || match rule {
                        Rule::AtLeast => have >= value,
                        Rule::Exact => have == value,
                        Rule::Mask => have & value == value,
                        Rule::Ignored => true,
                        Rule::Visual => c
                            .x11
                            .as_ref()
                            .is_none_or(|v| v.ids.contains(&(value as c_ulong))),
                    }
            })
        })
        .collect();
    // §3.4.1.2: colour bits counted for the channels asked for with a value above 0
    // (more first), then a smaller buffer, samples, depth, stencil, alpha mask, id.
    let counted: Vec<EGLint> = [EGL_RED_SIZE, EGL_GREEN_SIZE, EGL_BLUE_SIZE, EGL_ALPHA_SIZE]
        .into_iter()
        .filter(|&n| requested(n) > 0)
        .collect();
    let colour_bits =
        |c: &Config| -> EGLint { counted.iter().map(|&n| c.attrib(n).unwrap_or(0)).sum() };
    matching.sort_by_key(|c| {
        (
            std::cmp::Reverse(colour_bits(c)),
            c.attrib(EGL_BUFFER_SIZE),
            c.samples,
            c.depth,
            c.stencil,
            c.id,
        )
    });
    Ok(matching)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn choose(pairs: &[(EGLint, EGLint)]) -> Result<Vec<&'static Config>, EGLint> {
        let all: Vec<&'static Config> = CONFIGS.iter().collect();
        super::choose(&all, pairs)
    }

    fn ids(pairs: &[(EGLint, EGLint)]) -> Vec<EGLint> {
        choose(pairs).unwrap().iter().map(|c| c.id).collect()
    }

    #[test]
    fn defaults_ask_for_es_windows() {
        // The defaults are EGL_RENDERABLE_TYPE EGL_OPENGL_ES_BIT and EGL_SURFACE_TYPE
        // EGL_WINDOW_BIT, which no softgl config has.
        assert!(ids(&[]).is_empty());
    }

    #[test]
    fn sorting_follows_the_spec() {
        let gl = [
            (EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT),
            (EGL_SURFACE_TYPE, EGL_PBUFFER_BIT),
        ];
        // Nothing asked of colour: the smaller buffer (RGB) first, then fewer samples,
        // then less depth.
        let rgb_then_rgba = [9, 10, 11, 12, 13, 14, 15, 16, 1, 2, 3, 4, 5, 6, 7, 8];
        assert_eq!(ids(&gl), rgb_then_rgba);
        let mut alpha = gl.to_vec();
        alpha.extend([(EGL_ALPHA_SIZE, 1), (EGL_DEPTH_SIZE, 16)]);
        assert_eq!(ids(&alpha), [2, 3, 4, 6, 7, 8]);
        let mut rgb = gl.to_vec();
        rgb.push((EGL_RED_SIZE, 8));
        assert_eq!(ids(&rgb), rgb_then_rgba);
        let mut samples = gl.to_vec();
        samples.extend([(EGL_SAMPLE_BUFFERS, 1), (EGL_SAMPLES, 2)]);
        assert_eq!(ids(&samples), [13, 14, 15, 16, 5, 6, 7, 8]);
        assert_eq!(CONFIGS[4].attrib(EGL_SAMPLES), Some(4));
        assert_eq!(CONFIGS[4].attrib(EGL_SAMPLE_BUFFERS), Some(1));
        assert_eq!(CONFIGS[0].attrib(EGL_SAMPLE_BUFFERS), Some(0));
        assert_eq!(
            ids(&[(EGL_CONFIG_ID, 4), (EGL_SURFACE_TYPE, EGL_WINDOW_BIT)]),
            [4]
        );
    }

    #[test]
    fn bad_attributes() {
        assert_eq!(choose(&[(0x1234, 0)]).unwrap_err(), EGL_BAD_ATTRIBUTE);
        assert_eq!(
            choose(&[(EGL_LEVEL, EGL_DONT_CARE)]).unwrap_err(),
            EGL_BAD_ATTRIBUTE
        );
    }
}
