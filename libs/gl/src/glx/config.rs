//! Frame-buffer configurations (GLX 1.3 FBConfigs, and the GLX 1.2 visuals they stand
//! for), made from the screen's real TrueColor visuals: for each kind of TrueColor visual
//! (depth and colour masks), every combination softgl renders with: 8 or 0 alpha bits ×
//! double-buffered or not × depth/stencil 24+8, 24, 16, none × an accumulation buffer of
//! 16 bits a channel or none (as Mesa's swrast configs come in pairs, measured with
//! `glxinfo -v` on Xvfb: every config has a twin with accum 16/16/16/16, which sorts after
//! it), and, on visuals of depth 24 and below, one with 4 samples and no accumulation
//! buffer between the two (GLX_SAMPLE_BUFFERS 1, GLX_SAMPLES 4: llvmpipe's only count
//! above 1, what Mesa's DRI configs on Xvfb offer, measured the same way; a request for
//! 2 samples gets them). softgl's colour buffer is
//! RGBA8 whatever the visual; without alpha bits alpha is never written and reads as 1.
//! Mesa's libGL on Xvfb offers both too, and picks a config without alpha when the
//! program does not ask for alpha (measured: glReadPixels of GL_ALPHA gives 1).
//!
//! Each config is given a visual ID of its own when the screen has enough visuals of its
//! kind (Xvfb with its GLX extension has ~200), else the kind's first visual is shared, as
//! Mesa's Xlib driver shares. A visual then stands for its first config, except that the
//! XVisualInfo pointer glXChooseVisual / glXGetVisualFromFBConfig returned is remembered
//! with its config (Mesa's Xlib driver does the same), so glXCreateContext(that pointer)
//! gets exactly the config chosen.
//!
//! Configs live until the process exits (they are small; GLXFBConfig pointers handed to
//! the program must stay valid); the per-display lists are dropped when the display closes.

use super::consts::*;
use super::xlib::{self, lock, DisplayId};
use std::ffi::{c_int, c_ulong};
use std::sync::Mutex;
use x11_dl::xlib::{Display, XVisualInfo, Xlib};

/// One configuration. `__GLXFBConfigRec` is its name in `<GL/glx.h>` (opaque to C).
#[derive(Debug)]
pub struct __GLXFBConfigRec {
    pub id: c_int,
    pub screen: c_int,
    pub visual_id: c_ulong,
    pub visual_depth: c_int,
    /// Red, green, blue masks of the visual (how pixels are packed for XPutImage).
    pub masks: [c_ulong; 3],
    /// Red, green, blue, alpha sizes.
    pub color: [c_int; 4],
    pub double: bool,
    pub depth_bits: u32,
    pub stencil_bits: u32,
    /// Bits of each accumulation buffer channel (16, as Mesa's), 0 without one.
    pub accum_bits: u32,
    /// Samples a pixel: 0, or [`MULTISAMPLE`] (GLX_SAMPLES).
    pub samples: usize,
}

pub type Config = __GLXFBConfigRec;

/// Depth/stencil combinations, most capable first (so a visual's first config is it).
const BUFFERS: [(u32, u32); 4] = [(24, 8), (24, 0), (16, 0), (0, 0)];
/// The accumulation buffer's bits a channel when a config has one (Mesa's RGBA16).
const ACCUM_BITS: u32 = 16;
/// A multisample config's samples (llvmpipe's, `softgl::framebuffer::Multisample`).
const MULTISAMPLE: usize = softgl::framebuffer::Multisample::SAMPLES;
/// The configs of one depth/stencil combination: (accumulation bits, samples), in Mesa's
/// order; the multisample one only on visuals of depth 24 and below.
const VARIANTS: [(u32, usize); 3] = [(0, 0), (0, MULTISAMPLE), (ACCUM_BITS, 0)];

struct ScreenConfigs {
    display: DisplayId,
    screen: c_int,
    configs: Vec<&'static Config>,
}

static SCREENS: Mutex<Vec<ScreenConfigs>> = Mutex::new(Vec::new());
/// Every config ever made (their addresses), to validate GLXFBConfig pointers from C.
static ALL: Mutex<Vec<usize>> = Mutex::new(Vec::new());
/// XVisualInfo pointers handed out, with the config each stands for (newest last).
static HANDED_OUT: Mutex<Vec<(usize, c_ulong, &'static Config)>> = Mutex::new(Vec::new());
const HANDED_OUT_KEPT: usize = 256;

pub fn forget_display(address: usize) {
    lock(&SCREENS).retain(|s| s.display.address != address);
}

/// The config behind a GLXFBConfig from C, if it is one softgl made.
// The pointer is only dereferenced after it is found in ALL, so any pointer is safe here.
#[allow(clippy::not_unsafe_ptr_arg_deref)]
pub fn from_ptr(config: *const Config) -> Option<&'static Config> {
    if config.is_null() || !lock(&ALL).contains(&(config as usize)) {
        return None;
    }
    // SAFETY: the address is in ALL, so it came from Box::leak below and is never freed.
    Some(unsafe { &*config })
}

/// The configs of `screen`, made on first use.
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn configs(x: &'static Xlib, dpy: *mut Display, screen: c_int) -> Vec<&'static Config> {
    // SAFETY: dpy is open (caller contract).
    let display = unsafe { xlib::register(x, dpy) };
    // SAFETY: dpy is open.
    if screen < 0 || screen >= unsafe { (x.XScreenCount)(dpy) } {
        return Vec::new();
    }
    if let Some(s) = lock(&SCREENS)
        .iter()
        .find(|s| s.display == display && s.screen == screen)
    {
        return s.configs.clone();
    }
    // SAFETY: dpy is open and the screen exists.
    let made = unsafe { make_configs(x, dpy, screen) };
    let mut all = lock(&ALL);
    let configs: Vec<&'static Config> = made
        .into_iter()
        .map(|c| {
            let leaked: &'static Config = Box::leak(Box::new(c));
            all.push(leaked as *const Config as usize);
            leaked
        })
        .collect();
    drop(all);
    lock(&SCREENS).push(ScreenConfigs {
        display,
        screen,
        configs: configs.clone(),
    });
    configs
}

static NEXT_ID: Mutex<c_int> = Mutex::new(1);

/// # Safety
/// `dpy` is an open display with screen `screen`.
unsafe fn make_configs(x: &Xlib, dpy: *mut Display, screen: c_int) -> Vec<Config> {
    // SAFETY: a zeroed XVisualInfo is a valid template.
    let mut template: XVisualInfo = unsafe { std::mem::zeroed() };
    template.screen = screen;
    template.class = x11_dl::xlib::TrueColor;
    let mut count = 0;
    // SAFETY: dpy is open; template and count are locals.
    let list = unsafe {
        (x.XGetVisualInfo)(
            dpy,
            x11_dl::xlib::VisualScreenMask | x11_dl::xlib::VisualClassMask,
            &mut template,
            &mut count,
        )
    };
    if list.is_null() {
        return Vec::new();
    }
    // SAFETY: Xlib returned `count` XVisualInfo records at `list`.
    let visuals: Vec<XVisualInfo> =
        unsafe { std::slice::from_raw_parts(list, count.max(0) as usize) }.to_vec();
    // SAFETY: the list came from XGetVisualInfo and is freed once.
    unsafe { (x.XFree)(list.cast()) };
    // SAFETY: dpy is open and the screen exists.
    let default_visual = unsafe { (x.XVisualIDFromVisual)((x.XDefaultVisual)(dpy, screen)) };

    // Kinds of visual, the default visual's first; each with its visual IDs, default first.
    type Kind = (c_int, [c_ulong; 3]);
    let mut kinds: Vec<(Kind, Vec<c_ulong>)> = Vec::new();
    let mut sorted = visuals;
    sorted.sort_by_key(|v| (v.visualid != default_visual, v.visualid));
    for v in &sorted {
        let usable = matches!(v.depth, 16 | 24 | 30 | 32)
            && [v.red_mask, v.green_mask, v.blue_mask]
                .iter()
                .all(|m| m.count_ones() >= 5);
        if !usable {
            continue;
        }
        let key = (v.depth, [v.red_mask, v.green_mask, v.blue_mask]);
        match kinds.iter_mut().find(|(k, _)| *k == key) {
            Some((_, ids)) => ids.push(v.visualid),
            None => kinds.push((key, vec![v.visualid])),
        }
    }
    let mut next_id = lock(&NEXT_ID);
    let mut out = Vec::new();
    for ((depth, masks), ids) in kinds {
        let mut k = 0;
        for alpha in [8, 0] {
            for double in [true, false] {
                for (depth_bits, stencil_bits) in BUFFERS {
                    for (accum_bits, samples) in VARIANTS {
                        if samples > 0 && depth > 24 {
                            continue;
                        }
                        let visual_id = ids.get(k).copied().unwrap_or(ids[0]);
                        k += 1;
                        out.push(Config {
                            id: *next_id,
                            screen,
                            visual_id,
                            visual_depth: depth,
                            masks,
                            color: [8, 8, 8, alpha],
                            double,
                            depth_bits,
                            stencil_bits,
                            accum_bits,
                            samples,
                        });
                        *next_id += 1;
                    }
                }
            }
        }
    }
    out
}

impl Config {
    /// The value of a GLX attribute (glXGetFBConfigAttrib / glXGetConfig), None if unknown.
    pub fn attribute(&self, attribute: c_int) -> Option<c_int> {
        let [r, g, b, a] = self.color;
        Some(match attribute {
            GLX_USE_GL | GLX_RGBA | GLX_X_RENDERABLE => 1,
            GLX_BUFFER_SIZE => r + g + b + a,
            GLX_LEVEL | GLX_STEREO | GLX_AUX_BUFFERS => 0,
            GLX_DOUBLEBUFFER => self.double.into(),
            GLX_RED_SIZE => r,
            GLX_GREEN_SIZE => g,
            GLX_BLUE_SIZE => b,
            GLX_ALPHA_SIZE => a,
            GLX_DEPTH_SIZE => self.depth_bits as c_int,
            GLX_STENCIL_SIZE => self.stencil_bits as c_int,
            GLX_ACCUM_RED_SIZE | GLX_ACCUM_GREEN_SIZE | GLX_ACCUM_BLUE_SIZE
            | GLX_ACCUM_ALPHA_SIZE => self.accum_bits as c_int,
            GLX_CONFIG_CAVEAT => GLX_NONE,
            GLX_X_VISUAL_TYPE => GLX_TRUE_COLOR,
            GLX_TRANSPARENT_TYPE => GLX_NONE,
            GLX_TRANSPARENT_INDEX_VALUE
            | GLX_TRANSPARENT_RED_VALUE
            | GLX_TRANSPARENT_GREEN_VALUE
            | GLX_TRANSPARENT_BLUE_VALUE
            | GLX_TRANSPARENT_ALPHA_VALUE => 0,
            GLX_VISUAL_ID => self.visual_id as c_int,
            GLX_SCREEN => self.screen,
            GLX_DRAWABLE_TYPE => GLX_WINDOW_BIT | GLX_PIXMAP_BIT,
            GLX_RENDER_TYPE => GLX_RGBA_BIT,
            GLX_FBCONFIG_ID => self.id,
            GLX_MAX_PBUFFER_WIDTH | GLX_MAX_PBUFFER_HEIGHT | GLX_MAX_PBUFFER_PIXELS => 0,
            GLX_SAMPLE_BUFFERS => c_int::from(self.samples > 0),
            GLX_SAMPLES => self.samples as c_int,
            _ => return None,
        })
    }
}

/// Remembers that the XVisualInfo at `info` (handed to the program) stands for `config`.
pub fn remember_visual(info: *const XVisualInfo, config: &'static Config) {
    if info.is_null() {
        return;
    }
    let mut handed = lock(&HANDED_OUT);
    handed.retain(|(p, _, _)| *p != info as usize);
    handed.push((info as usize, config.visual_id, config));
    if handed.len() > HANDED_OUT_KEPT {
        handed.remove(0);
    }
}

/// The config an XVisualInfo from the program stands for (see the module comment).
///
/// # Safety
/// `dpy` is an open display; `info` is NULL or points to a readable XVisualInfo.
pub unsafe fn for_visual(
    x: &'static Xlib,
    dpy: *mut Display,
    info: *const XVisualInfo,
) -> Option<&'static Config> {
    if info.is_null() {
        return None;
    }
    // SAFETY: non-NULL and readable (caller contract).
    let (id, screen) = unsafe { ((*info).visualid, (*info).screen) };
    let remembered = lock(&HANDED_OUT)
        .iter()
        .rev()
        .find(|(p, v, _)| *p == info as usize && *v == id)
        .map(|(_, _, c)| *c);
    if let Some(c) = remembered.filter(|c| c.screen == screen) {
        return Some(c);
    }
    // SAFETY: dpy is open.
    unsafe { configs(x, dpy, screen) }
        .into_iter()
        .find(|c| c.visual_id == id)
}

/// Reads a GLX attribute list: `pairs` lists take a value after every name; GLX 1.2
/// glXChooseVisual lists have value-less booleans (GLX_RGBA, GLX_DOUBLEBUFFER, GLX_STEREO,
/// GLX_USE_GL). The bound keeps a list without its terminator from running away.
///
/// # Safety
/// `list` is NULL or a None-terminated attribute list.
pub unsafe fn read_list(list: *const c_int, pairs: bool) -> Vec<(c_int, c_int)> {
    let mut out = Vec::new();
    if list.is_null() {
        return out;
    }
    let mut i = 0;
    while i < 1024 {
        // SAFETY: the list is terminated by 0 (None) at a name position (caller contract).
        let name = unsafe { list.add(i).read_unaligned() };
        if name == 0 {
            break;
        }
        let boolean =
            !pairs && matches!(name, GLX_USE_GL | GLX_RGBA | GLX_DOUBLEBUFFER | GLX_STEREO);
        if boolean {
            out.push((name, 1));
            i += 1;
        } else {
            // SAFETY: every non-boolean name is followed by its value.
            out.push((name, unsafe { list.add(i + 1).read_unaligned() }));
            i += 2;
        }
    }
    out
}

/// glXChooseVisual's choice (GLX 1.2 §3.2.2): RGBA only; single-buffered unless
/// GLX_DOUBLEBUFFER; sizes, GLX_SAMPLE_BUFFERS and GLX_SAMPLES are minimums (as Mesa's
/// GLX takes them); among matches, the fewest samples, no depth buffer when none is
/// asked for, else the largest; the smallest stencil buffer.
pub fn choose_visual(
    configs: &[&'static Config],
    list: &[(c_int, c_int)],
) -> Option<&'static Config> {
    let mut rgba = false;
    let mut double = false;
    let mut minimum = [0; 18];
    let (mut sample_buffers, mut samples) = (0, 0);
    for &(name, value) in list {
        match name {
            GLX_RGBA => rgba = true,
            GLX_DOUBLEBUFFER => double = true,
            GLX_STEREO => return None,
            GLX_USE_GL => {}
            GLX_LEVEL if value != 0 => return None,
            GLX_LEVEL => {}
            GLX_BUFFER_SIZE | GLX_AUX_BUFFERS | GLX_RED_SIZE..=GLX_ACCUM_ALPHA_SIZE => {
                minimum[name as usize] = value
            }
            GLX_SAMPLE_BUFFERS => sample_buffers = value,
            GLX_SAMPLES => samples = value,
            // Unknown attributes (GLX_X_VISUAL_TYPE_EXT, ...): refused.
            _ => return None,
        }
    }
    if !rgba {
        return None; // no colour-index visuals
    }
    let depth_wanted = minimum[GLX_DEPTH_SIZE as usize];
    configs
        .iter()
        .copied()
        .filter(|c| c.double == double)
        .filter(|c| {
            c.attribute(GLX_SAMPLE_BUFFERS) >= Some(sample_buffers)
                && c.attribute(GLX_SAMPLES) >= Some(samples)
        })
        .filter(|c| {
            (GLX_BUFFER_SIZE..=GLX_ACCUM_ALPHA_SIZE)
                .filter(|&a| a != GLX_RGBA && a != GLX_DOUBLEBUFFER && a != GLX_STEREO)
                .filter(|&a| a != GLX_LEVEL)
                .all(|a| c.attribute(a).unwrap_or(0) >= minimum[a as usize])
        })
        .min_by_key(|c| {
            let depth = if depth_wanted == 0 {
                c.depth_bits as i64
            } else {
                -(c.depth_bits as i64)
            };
            // The smallest colour buffer first: no alpha unless GLX_ALPHA_SIZE asks
            // (what Mesa's libGL picks on Xvfb).
            (
                c.attribute(GLX_BUFFER_SIZE),
                c.samples,
                depth,
                c.stencil_bits,
                c.accum_bits,
                c.id,
            )
        })
}

/// glXChooseFBConfig (GLX 1.4 §3.3.3): the matching configs, best first (table 3.4).
pub fn choose_fbconfig(
    configs: &[&'static Config],
    list: &[(c_int, c_int)],
) -> Option<Vec<&'static Config>> {
    const DONT_CARE: c_int = GLX_DONT_CARE as c_int;
    // Defaults the spec gives that are not "minimum 0".
    let mut exact: Vec<(c_int, c_int)> = vec![
        (GLX_LEVEL, 0),
        (GLX_STEREO, 0),
        (GLX_TRANSPARENT_TYPE, GLX_NONE),
    ];
    let mut masks: Vec<(c_int, c_int)> = vec![
        (GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT),
        (GLX_RENDER_TYPE, GLX_RGBA_BIT),
    ];
    let mut minimums: Vec<(c_int, c_int)> = Vec::new();
    let mut color_requested = [false; 4];
    for &(name, value) in list {
        let set = |v: &mut Vec<(c_int, c_int)>| {
            v.retain(|(n, _)| *n != name);
            if value != DONT_CARE {
                v.push((name, value));
            }
        };
        match name {
            GLX_FBCONFIG_ID if value != DONT_CARE => {
                return Some(configs.iter().copied().filter(|c| c.id == value).collect());
            }
            GLX_FBCONFIG_ID => {}
            GLX_DOUBLEBUFFER | GLX_STEREO | GLX_LEVEL | GLX_X_VISUAL_TYPE | GLX_CONFIG_CAVEAT
            | GLX_TRANSPARENT_TYPE | GLX_X_RENDERABLE => set(&mut exact),
            GLX_DRAWABLE_TYPE | GLX_RENDER_TYPE => set(&mut masks),
            GLX_BUFFER_SIZE
            | GLX_AUX_BUFFERS
            | GLX_RED_SIZE..=GLX_ACCUM_ALPHA_SIZE
            | GLX_SAMPLE_BUFFERS
            | GLX_SAMPLES => {
                if (GLX_RED_SIZE..=GLX_ALPHA_SIZE).contains(&name) {
                    color_requested[(name - GLX_RED_SIZE) as usize] =
                        value != 0 && value != DONT_CARE;
                }
                set(&mut minimums)
            }
            // Transparent values only matter for transparent configs (none here).
            GLX_TRANSPARENT_INDEX_VALUE..=GLX_TRANSPARENT_ALPHA_VALUE => {}
            // GLX_VISUAL_ID and friends are not selection criteria: ignored, as Mesa does.
            GLX_VISUAL_ID
            | GLX_SCREEN
            | GLX_MAX_PBUFFER_WIDTH
            | GLX_MAX_PBUFFER_HEIGHT
            | GLX_MAX_PBUFFER_PIXELS => {}
            _ => return None, // BadAttribute
        }
    }
    let mut matching: Vec<&'static Config> = configs
        .iter()
        .copied()
        .filter(|c| {
            exact.iter().all(|&(n, v)| c.attribute(n) == Some(v))
                && masks
                    .iter()
                    .all(|&(n, v)| c.attribute(n).is_some_and(|have| have & v == v))
                && minimums
                    .iter()
                    .all(|&(n, v)| c.attribute(n).is_some_and(|have| have >= v))
        })
        .collect();
    // Table 3.4: caveat; larger total of the requested colour sizes; smaller buffer size;
    // single-buffered first; fewer aux buffers; fewer samples; smaller depth; smaller
    // stencil; larger accum, but none first (Mesa's PREFER_LARGER_OR_ZERO; softgl's
    // configs have 0 or 16 bits: none first); visual type; then (unspecified) the ID.
    matching.sort_by_key(|c| {
        let color: c_int = (0..4)
            .filter(|&i| color_requested[i])
            .map(|i| c.color[i])
            .sum();
        (
            -color,
            c.attribute(GLX_BUFFER_SIZE),
            c.double,
            c.samples,
            c.depth_bits,
            c.stencil_bits,
            c.accum_bits,
            c.id,
        )
    });
    Some(matching)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn config(id: c_int, double: bool, depth_bits: u32, stencil_bits: u32) -> &'static Config {
        Box::leak(Box::new(Config {
            id,
            screen: 0,
            visual_id: 0x21,
            visual_depth: 24,
            masks: [0xff0000, 0xff00, 0xff],
            color: [8, 8, 8, 8],
            double,
            depth_bits,
            stencil_bits,
            accum_bits: if id % 2 == 0 { ACCUM_BITS } else { 0 },
            samples: 0,
        }))
    }

    fn all() -> Vec<&'static Config> {
        let mut v = Vec::new();
        let mut id = 1;
        for double in [true, false] {
            for (d, s) in BUFFERS {
                for _accum in 0..2 {
                    v.push(config(id, double, d, s));
                    id += 1;
                }
            }
        }
        v
    }

    #[test]
    fn choose_visual_follows_glx_1_2() {
        let configs = all();
        let c = choose_visual(
            &configs,
            &[(GLX_RGBA, 1), (GLX_DOUBLEBUFFER, 1), (GLX_DEPTH_SIZE, 1)],
        )
        .unwrap();
        assert!(c.double && c.depth_bits == 24 && c.stencil_bits == 0);
        let c = choose_visual(&configs, &[(GLX_RGBA, 1)]).unwrap();
        assert!(!c.double && c.depth_bits == 0);
        let c = choose_visual(&configs, &[(GLX_RGBA, 1), (GLX_STENCIL_SIZE, 1)]).unwrap();
        assert_eq!(c.stencil_bits, 8);
        assert!(choose_visual(&configs, &[(GLX_DOUBLEBUFFER, 1)]).is_none());
        assert_eq!(c.accum_bits, 0, "no accumulation buffer unless asked");
        let c = choose_visual(&configs, &[(GLX_RGBA, 1), (GLX_ACCUM_RED_SIZE, 1)]).unwrap();
        assert_eq!((c.accum_bits, c.depth_bits), (ACCUM_BITS, 0));
        assert!(choose_visual(&configs, &[(GLX_RGBA, 1), (GLX_ACCUM_RED_SIZE, 17)]).is_none());
    }

    #[test]
    fn choose_fbconfig_sorts_as_table_3_4() {
        let configs = all();
        let list = [
            (GLX_DOUBLEBUFFER, 1),
            (GLX_DEPTH_SIZE, 1),
            (GLX_RED_SIZE, 8),
        ];
        let got = choose_fbconfig(&configs, &list).unwrap();
        assert_eq!(got.len(), 6);
        assert_eq!((got[0].depth_bits, got[0].stencil_bits), (16, 0));
        assert_eq!((got[0].accum_bits, got[1].accum_bits), (0, ACCUM_BITS));
        let got = choose_fbconfig(&configs, &[]).unwrap();
        assert_eq!(got.len(), 16);
        assert!(
            !got[0].double && got[0].depth_bits == 0,
            "single-buffered, no depth first"
        );
        let got =
            choose_fbconfig(&configs, &[(GLX_FBCONFIG_ID, 3), (GLX_DOUBLEBUFFER, 0)]).unwrap();
        assert_eq!(got.len(), 1);
        assert_eq!(got[0].id, 3);
        assert!(choose_fbconfig(&configs, &[(0x7777, 1)]).is_none());
        let dont_care = GLX_DONT_CARE as c_int;
        let got = choose_fbconfig(&configs, &[(GLX_DOUBLEBUFFER, dont_care)]).unwrap();
        assert_eq!(got.len(), 16);
        let got = choose_fbconfig(&configs, &[(GLX_ACCUM_RED_SIZE, 1)]).unwrap();
        assert!(got.iter().all(|c| c.accum_bits == ACCUM_BITS) && got.len() == 8);
    }

    #[test]
    fn samples_are_minimums_and_fewer_sort_first() {
        let mut configs = all();
        let multisample = |id, double| {
            let c = config(id, double, 24, 8);
            &*Box::leak(Box::new(Config {
                accum_bits: 0,
                samples: MULTISAMPLE,
                ..*c
            }))
        };
        configs.push(multisample(17, true));
        configs.push(multisample(18, false));
        let two = [(GLX_SAMPLE_BUFFERS, 1), (GLX_SAMPLES, 2)];
        let got = choose_fbconfig(&configs, &two).unwrap();
        assert_eq!(got.iter().map(|c| c.id).collect::<Vec<_>>(), [18, 17]);
        assert_eq!(got[0].attribute(GLX_SAMPLES), Some(4));
        assert_eq!(got[0].attribute(GLX_SAMPLE_BUFFERS), Some(1));
        let got = choose_fbconfig(&configs, &[(GLX_DEPTH_SIZE, 24), (GLX_STENCIL_SIZE, 8)]);
        let got = got.unwrap();
        assert_eq!(got.len(), 6);
        let order: Vec<_> = got.iter().map(|c| (c.double, c.samples)).collect();
        assert_eq!(
            order,
            [
                (false, 0),
                (false, 0),
                (false, 4),
                (true, 0),
                (true, 0),
                (true, 4)
            ],
            "single-buffered first, then fewer samples"
        );
        assert!(choose_fbconfig(&configs, &[(GLX_SAMPLES, 5)])
            .unwrap()
            .is_empty());
        let list = [(GLX_RGBA, 1), (GLX_DOUBLEBUFFER, 1)];
        let c = choose_visual(&configs, &[&list[..], &two[..]].concat()).unwrap();
        assert_eq!((c.id, c.samples), (17, MULTISAMPLE));
        assert_eq!(choose_visual(&configs, &list).unwrap().samples, 0);
    }
}
