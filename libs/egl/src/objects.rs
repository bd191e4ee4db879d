//! EGL's objects: the two displays, their contexts and pbuffers, what is current on each
//! thread, and each thread's last error.
//!
//! softgl's core keeps the framebuffer in the GL context (as OSMesa and GLX use it), but
//! an EGL pbuffer's pixels are the surface's: a context made current on a pbuffer takes
//! the pbuffer's framebuffer in (from the surface, or from the context that last drew
//! to it), and gives its own back to the surface it last drew to ([`attach`]). With no
//! surface, its framebuffer is 0×0. Handles are the objects' addresses, looked up in their display's lists before
//! use, so a stale or foreign handle is an error, never a dereference. Destroying a
//! context or surface that is current only takes it off the lists (its handle is invalid
//! from then on); it lives until released, as EGL 1.5 §3.7.3 and §3.5.6 say.

use crate::config::Config;
use crate::consts::*;
use softgl::enums::{GL_BACK, GL_FRONT};
use softgl::framebuffer::{ColorBuffer, Framebuffer};
use softgl::state::{Context, Visual};
use softgl::winsys::{self, ContextHandle};
use std::cell::{Cell, RefCell};
use std::ffi::c_void;
use std::sync::atomic::AtomicI32;
use std::sync::{Arc, Mutex, MutexGuard, Weak};
use std::thread::ThreadId;

pub use softgl_gl::glx::context::Surface as XSurface;

impl Surface {
    /// A new surface of `config`: a window's or pixmap's (`window`, sized as the
    /// drawable is; `pixmap` says which) or a pbuffer of `width`×`height`, its
    /// attributes at their initial values.
    pub fn new(
        config: &'static Config,
        window: Option<Arc<XSurface>>,
        pixmap: bool,
        (width, height): (EGLint, EGLint),
        largest: bool,
    ) -> Surface {
        Surface {
            config,
            window,
            pixmap,
            width,
            height,
            largest,
            owner: Mutex::new(None),
            mipmap_level: AtomicI32::new(0),
            swap_behavior: AtomicI32::new(EGL_BUFFER_DESTROYED),
            multisample_resolve: AtomicI32::new(EGL_MULTISAMPLE_RESOLVE_DEFAULT),
            swap_interval: AtomicI32::new(1),
            content: Mutex::new(Content::Nothing),
        }
    }

    /// Its size now: a pbuffer's as made, a window's at the last look (None: the
    /// window is gone).
    pub fn size(&self, ask_server: bool) -> Option<(EGLint, EGLint)> {
        match &self.window {
            None => Some((self.width, self.height)),
            Some(w) => {
                let g = match ask_server {
                    true => w.query_geometry()?,
                    false => w.geometry(),
                };
                Some((g.width as EGLint, g.height as EGLint))
            }
        }
    }
}

pub fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

/// One EGLDisplay: a platform's connection (one of each headless platform, and one for
/// each X display and screen).
pub struct Display {
    pub platform: EGLenum,
    /// The X display (`Display *`) of an X11 one.
    pub x11: Option<crate::x11::Native>,
    pub state: Mutex<DisplayState>,
}

#[derive(Default)]
pub struct DisplayState {
    pub initialized: bool,
    /// An X11 display's configs, made by eglInitialize.
    pub configs: Vec<&'static Config>,
    pub contexts: Vec<Arc<EglContext>>,
    pub surfaces: Vec<Arc<Surface>>,
    pub syncs: Vec<Arc<FenceSync>>,
}

impl DisplayState {
    pub fn context(&self, handle: *mut c_void) -> Option<Arc<EglContext>> {
        find(&self.contexts, handle)
    }

    pub fn surface(&self, handle: *mut c_void) -> Option<Arc<Surface>> {
        find(&self.surfaces, handle)
    }

    pub fn sync(&self, handle: *mut c_void) -> Option<Arc<FenceSync>> {
        find(&self.syncs, handle)
    }
}

/// The object of `list` whose handle (address) is `handle`.
fn find<T>(list: &[Arc<T>], handle: *mut c_void) -> Option<Arc<T>> {
    list.iter()
        .find(|o| Arc::as_ptr(o) as *mut c_void == handle && !handle.is_null())
        .cloned()
}

/// Takes the object whose handle is `handle` off `list`; false when it is not there.
pub fn remove<T>(list: &mut Vec<Arc<T>>, handle: *mut c_void) -> bool {
    let before = list.len();
    list.retain(|o| Arc::as_ptr(o) as *mut c_void != handle);
    list.len() != before
}

const fn display(platform: EGLenum) -> Display {
    Display {
        platform,
        x11: None,
        state: Mutex::new(DisplayState {
            initialized: false,
            configs: Vec::new(),
            contexts: Vec::new(),
            surfaces: Vec::new(),
            syncs: Vec::new(),
        }),
    }
}

/// The surfaceless display, the device's, and the X11 display that could not connect
/// (eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, NULL) with no X server: its
/// eglInitialize fails, as Mesa's).
pub static DISPLAYS: [Display; 3] = [
    display(EGL_PLATFORM_SURFACELESS_MESA),
    display(EGL_PLATFORM_DEVICE_EXT),
    display(EGL_PLATFORM_X11_KHR),
];

impl Display {
    pub fn handle(&'static self) -> *mut c_void {
        self as *const Display as *mut c_void
    }

    pub fn from_handle(handle: *mut c_void) -> Option<&'static Display> {
        DISPLAYS
            .iter()
            .find(|d| d.handle() == handle)
            .or_else(|| crate::x11::display_from_handle(handle))
    }

    /// Its configs: the headless ones, or an X11 display's own.
    pub fn configs(&self, state: &DisplayState) -> Vec<&'static Config> {
        match self.x11 {
            Some(_) => state.configs.clone(),
            None => crate::config::CONFIGS.iter().collect(),
        }
    }

    pub fn for_platform(platform: EGLenum) -> &'static Display {
        DISPLAYS
            .iter()
            .find(|d| d.platform == platform)
            .unwrap_or(&DISPLAYS[0])
    }
}

/// The one EGLDeviceEXT: softgl's software renderer. Its address is the handle.
pub static DEVICE: u8 = 0;

pub fn device_handle() -> *mut c_void {
    &DEVICE as *const u8 as *mut c_void
}

/// One EGLContext.
pub struct EglContext {
    pub config: &'static Config,
    /// The visual made for its config (see `surface_visual` for pixmaps').
    pub visual: Visual,
    pub gl: ContextHandle,
    /// EGL_CONTEXT_MAJOR_VERSION as asked (eglQueryContext's EGL_CONTEXT_CLIENT_VERSION).
    pub major: EGLint,
    /// The thread it is current on.
    pub owner: Mutex<Option<ThreadId>>,
    /// The pbuffer whose pixels its framebuffer holds.
    pub holds: Mutex<Weak<Surface>>,
}

/// One EGL_SYNC_FENCE. softgl's rendering is complete when the fence is made (the
/// context's queued draws are drawn first), so it is created signaled.
/// (Its handle is the address of its Arc's allocation, unique while it lives.)
pub struct FenceSync;

/// One pbuffer or X11 window surface.
pub struct Surface {
    pub config: &'static Config,
    /// A window or pixmap surface's X drawable, presented as GLX presents
    /// (`softgl_gl::glx`).
    pub window: Option<Arc<XSurface>>,
    /// An X pixmap: one colour buffer (EGL_SINGLE_BUFFER), shown in the pixmap at every
    /// glFlush / glFinish / eglWaitGL, never swapped.
    pub pixmap: bool,
    pub width: EGLint,
    pub height: EGLint,
    pub largest: bool,
    /// The thread whose current context draws to it.
    pub owner: Mutex<Option<ThreadId>>,
    pub mipmap_level: AtomicI32,
    pub swap_behavior: AtomicI32,
    pub multisample_resolve: AtomicI32,
    pub swap_interval: AtomicI32,
    pub content: Mutex<Content>,
}

/// Where a pbuffer's pixels are.
#[derive(Default)]
pub enum Content {
    /// Not drawn yet.
    #[default]
    Nothing,
    /// Kept by the surface, since the context that drew them moved on (boxed: a
    /// framebuffer is many times the size of the other variants).
    Stored(Box<Framebuffer>),
    /// In this context's framebuffer.
    HeldBy(Weak<EglContext>),
}

/// A copy of `surface`'s colour buffer (a window's back buffer; multisampled, its
/// samples' mean) as a single-buffered framebuffer of `width`×`height`, for eglCopyBuffers
/// to show in a pixmap; black where nothing was drawn. Queued draws are drawn first.
/// Err(EGL_BAD_ACCESS) when the context holding the pixels is current on another thread,
/// Err(EGL_BAD_ALLOC) without the memory.
pub fn color_copy(
    surface: &Surface,
    (width, height): (usize, usize),
) -> Result<Framebuffer, EGLint> {
    let mut out = Framebuffer::new(width, height, 0, 0).ok_or(EGL_BAD_ALLOC)?;
    let copy = |out: &mut Framebuffer, fb: &Framebuffer| -> Result<(), EGLint> {
        if (fb.width, fb.height) == (width, height) {
            let pixels = fb.resolved(ColorBuffer::BACK).map_err(|_| EGL_BAD_ALLOC)?;
            out.color.copy_from_slice(&pixels);
        }
        Ok(())
    };
    let holder = match &*lock(&surface.content) {
        Content::Nothing => None,
        Content::Stored(fb) => {
            copy(&mut out, fb)?;
            None
        }
        Content::HeldBy(context) => context.upgrade(),
    };
    // The context is asked outside the surface's lock (make-current takes them the
    // other way round).
    if let Some(context) = holder {
        winsys::with_context(&context.gl, |gl| copy(&mut out, gl.window_framebuffer()))
            .ok_or(EGL_BAD_ACCESS)??;
    }
    Ok(out)
}

/// Takes a context's window framebuffer out of it (drawing what is queued first),
/// leaving an empty one that keeps its occlusion sample count. None without the memory.
fn take_framebuffer(gl: &mut Context) -> Option<Framebuffer> {
    let visual = gl.visual;
    let empty = Framebuffer::new(0, 0, visual.depth_bits, visual.stencil_bits)?;
    let window = gl.window_framebuffer();
    empty.samples.set(window.samples.get());
    Some(std::mem::replace(window, empty))
}

/// Gives `context` the framebuffer of `surface` (None: a 0×0 one), as
/// [`Content`] says where it is; the framebuffer the context had goes back to the
/// surface it was drawing to. Err(EGL_BAD_ACCESS) when a context involved is current
/// on another thread, Err(EGL_BAD_ALLOC) without the memory.
pub fn attach(context: &Arc<EglContext>, surface: Option<&Arc<Surface>>) -> Result<(), EGLint> {
    let held = lock(&context.holds).upgrade();
    let same = matches!((&held, surface), (Some(h), Some(s)) if Arc::ptr_eq(h, s));
    // A window's size is asked of the server at every make-current, as GLX does.
    let (width, height) = match surface {
        None => (0, 0),
        Some(s) if s.pixmap => s.size(true).ok_or(EGL_BAD_NATIVE_PIXMAP)?,
        Some(s) => s.size(true).ok_or(EGL_BAD_NATIVE_WINDOW)?,
    };
    let (width, height) = (width as usize, height as usize);
    if !same {
        if let Some(previous) = held {
            let fb = winsys::with_context(&context.gl, take_framebuffer).ok_or(EGL_BAD_ACCESS)?;
            *lock(&previous.content) =
                fb.map_or(Content::Nothing, |fb| Content::Stored(Box::new(fb)));
        }
        *lock(&context.holds) = Weak::new();
        // A pixmap has one colour buffer, a window two: the framebuffer is made anew
        // when the kind changes (what was drawn stays with the surface it was drawn to).
        let visual = surface_visual(context, surface);
        winsys::with_context(&context.gl, |gl| {
            if gl.visual != visual {
                gl.visual = visual;
                gl.resize(0, 0);
                // Mesa reads a one-buffer framebuffer's front: GL_READ_BUFFER is
                // GL_FRONT on a pixmap, GL_DRAW_BUFFER stays the config's GL_BACK
                // (measured, as on its pbuffers).
                if visual.back_is_front && gl.state.read_buffer == GL_BACK {
                    gl.state.read_buffer = GL_FRONT;
                }
            }
        })
        .ok_or(EGL_BAD_ACCESS)?;
        let incoming = match surface.map(|s| std::mem::take(&mut *lock(&s.content))) {
            Some(Content::Stored(fb)) => Some(*fb),
            Some(Content::HeldBy(other)) => other.upgrade().and_then(|other| {
                *lock(&other.holds) = Weak::new();
                winsys::with_context(&other.gl, take_framebuffer).flatten()
            }),
            _ => None,
        };
        if let Some(fb) = incoming.filter(|fb| (fb.width, fb.height) == (width, height)) {
            winsys::with_context(&context.gl, |gl| gl.replace_window_framebuffer(fb))
                .ok_or(EGL_BAD_ACCESS)?;
        }
    }
    let window = surface.and_then(|s| s.window.clone());
    let resized = winsys::with_context(&context.gl, |gl| {
        if !same || window.is_none() {
            // Frames go to the window drawn to, and nowhere from a pbuffer.
            gl.presenter = window.as_ref().map(softgl_gl::glx::context::presenter);
        }
        gl.resize(width, height)
    });
    match resized {
        None => return Err(EGL_BAD_ACCESS),
        Some(false) => return Err(EGL_BAD_ALLOC),
        Some(true) => {}
    }
    if let Some(s) = surface {
        *lock(&s.content) = Content::HeldBy(Arc::downgrade(context));
        *lock(&context.holds) = Arc::downgrade(s);
    }
    Ok(())
}

/// The visual `context` renders `surface` with: its own (made from its config by
/// eglCreateContext), but single-buffered on a pixmap, whose one colour buffer both
/// GL_FRONT and GL_BACK name (as a pbuffer's).
fn surface_visual(context: &EglContext, surface: Option<&Arc<Surface>>) -> Visual {
    let mut visual = context.visual;
    if surface.is_some_and(|s| s.pixmap) {
        visual.double_buffered = false;
        visual.back_is_front = true;
    }
    visual
}

/// What is current on a thread. Dropping it (release, or the thread's exit) frees the
/// context and surface for other threads.
pub struct Bound {
    pub display: &'static Display,
    pub context: Arc<EglContext>,
    pub surface: Option<Arc<Surface>>,
}

impl Drop for Bound {
    fn drop(&mut self) {
        *lock(&self.context.owner) = None;
        if let Some(surface) = &self.surface {
            *lock(&surface.owner) = None;
        }
    }
}

thread_local! {
    static CURRENT: RefCell<Option<Bound>> = const { RefCell::new(None) };
    static LAST_ERROR: Cell<EGLint> = const { Cell::new(EGL_SUCCESS) };
}

/// Runs `f` on this thread's binding (None when nothing is current or the thread's
/// locals are gone).
pub fn with_bound<R>(f: impl FnOnce(Option<&Bound>) -> R) -> R {
    let mut f = Some(f);
    let result = CURRENT.try_with(|c| (f.take().expect("called once"))(c.borrow().as_ref()));
    match result {
        Ok(r) => r,
        Err(_) => (f.take().expect("not called"))(None),
    }
}

/// Makes `bound` this thread's (None: releases the current context). The GL side must
/// already be made current (or released) by the caller.
pub fn set_bound(bound: Option<Bound>) {
    let old = CURRENT.try_with(|c| std::mem::replace(&mut *c.borrow_mut(), bound));
    // The old binding drops here, outside the borrow (its Drop takes locks).
    drop(old);
}

/// Releases this thread's current context, GL side and EGL side.
pub fn release_current() {
    winsys::set_current(None);
    set_bound(None);
}

pub fn set_error(code: EGLint) {
    let _ = LAST_ERROR.try_with(|e| e.set(code));
}

/// eglGetError: the last error of this thread, reset to EGL_SUCCESS.
pub fn take_error() -> EGLint {
    LAST_ERROR
        .try_with(|e| e.replace(EGL_SUCCESS))
        .unwrap_or(EGL_SUCCESS)
}
