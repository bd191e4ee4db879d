//! MIT-SHM presentation: a frame is written into a shared-memory XImage and sent with
//! XShmPutImage, so the X server reads the pixels from the segment instead of receiving
//! them through the socket (glxgears at 300×300 under Xvfb: see the GLX test's frame
//! rate). Used when the server offers MIT-SHM and attaching a segment succeeds (a remote
//! display refuses it); otherwise, or with `SOFTGL_NO_SHM=1`, softgl sends XPutImage.
//! libXext is loaded at run time, like libX11.
//!
//! The segment is marked for removal right after the server attaches it, so it is freed
//! when both sides detach, even if the program dies. Each put is followed by a round trip
//! (the caller's XGetGeometry), so the server has read the segment before the next frame
//! overwrites it.

use super::xlib::{self, DisplayId, Trap};
use std::ffi::{c_int, c_uint, c_ulong};
use std::sync::OnceLock;
use x11_dl::xlib::{Display, XImage, Xlib};
use x11_dl::xshm::{XShmSegmentInfo, Xext};

fn xext() -> Option<&'static Xext> {
    static XEXT: OnceLock<Option<Xext>> = OnceLock::new();
    XEXT.get_or_init(|| Xext::open().ok()).as_ref()
}

/// Whether `SOFTGL_NO_SHM` turns MIT-SHM off.
fn disabled() -> bool {
    static OFF: OnceLock<bool> = OnceLock::new();
    *OFF.get_or_init(|| std::env::var("SOFTGL_NO_SHM").is_ok_and(|v| !v.is_empty() && v != "0"))
}

/// A shared-memory XImage attached to one display.
pub struct ShmImage {
    x: &'static Xlib,
    xext: &'static Xext,
    display: DisplayId,
    /// Boxed: the XImage keeps a pointer to it (`obdata`), which XShmPutImage reads.
    info: Box<XShmSegmentInfo>,
    image: *mut XImage,
    pub width: u32,
    pub height: u32,
    pub depth: u32,
}

// SAFETY: the image and segment are owned by this value alone; they are used only through
// `&mut self` by whichever thread presents, under the display's trap lock.
unsafe impl Send for ShmImage {}

impl ShmImage {
    /// A `width`×`height` image of `depth` in a new segment attached to `dpy`; None when
    /// MIT-SHM is off, missing or refused.
    ///
    /// # Safety
    /// `dpy` is an open display (the one `display` names); no trap is active on it.
    pub unsafe fn new(
        x: &'static Xlib,
        dpy: *mut Display,
        display: DisplayId,
        depth: u32,
        width: u32,
        height: u32,
    ) -> Option<ShmImage> {
        if disabled() || width == 0 || height == 0 {
            return None;
        }
        let xext = xext()?;
        // SAFETY: dpy is open (caller contract).
        if unsafe { (xext.XShmQueryExtension)(dpy) } == 0 {
            return None;
        }
        let mut info = Box::new(XShmSegmentInfo {
            shmseg: 0,
            shmid: -1,
            shmaddr: std::ptr::null_mut(),
            readOnly: 0,
        });
        // SAFETY: dpy is open; with a NULL data pointer the image only gets its layout.
        let image = unsafe {
            (xext.XShmCreateImage)(
                dpy,
                std::ptr::null_mut(),
                depth as c_uint,
                x11_dl::xlib::ZPixmap,
                std::ptr::null_mut(),
                &mut *info,
                width,
                height,
            )
        };
        if image.is_null() {
            return None;
        }
        // SAFETY: XShmCreateImage returned a valid image.
        let bytes = unsafe { (*image).bytes_per_line as usize * height as usize };
        // SAFETY: plain System V calls; the result is checked.
        let id = unsafe { libc::shmget(libc::IPC_PRIVATE, bytes, libc::IPC_CREAT | 0o600) };
        // SAFETY: shmat of the segment just made (checked below).
        let addr = (id >= 0).then(|| unsafe { libc::shmat(id, std::ptr::null(), 0) });
        let addr = addr.filter(|&a| a as isize != -1);
        let Some(addr) = addr else {
            if id >= 0 {
                // SAFETY: removes the segment just made.
                unsafe { libc::shmctl(id, libc::IPC_RMID, std::ptr::null_mut()) };
            }
            // SAFETY: the image has no data; Xlib frees only the structure.
            unsafe { (x.XDestroyImage)(image) };
            return None;
        };
        info.shmid = id;
        info.shmaddr = addr.cast();
        // SAFETY: the image's data is the attached segment, `bytes` long.
        unsafe { (*image).data = addr.cast() };
        let attached = {
            // SAFETY: dpy is open; the attach and its round trip run inside the trap.
            let trap = unsafe { Trap::new(x, dpy) };
            // SAFETY: dpy is open; `info` names our segment.
            let ok = unsafe { (xext.XShmAttach)(dpy, &mut *info) };
            // SAFETY: dpy is open; the round trip delivers a refusal into the trap.
            unsafe { (x.XSync)(dpy, 0) };
            ok != 0 && trap.error() == 0
        };
        // SAFETY: marks the segment for removal once the server and we have detached.
        unsafe { libc::shmctl(id, libc::IPC_RMID, std::ptr::null_mut()) };
        let mut shm = ShmImage {
            x,
            xext,
            display,
            info,
            image,
            width,
            height,
            depth,
        };
        if !attached {
            xlib::note("glXSwapBuffers", "MIT-SHM refused: using XPutImage");
            shm.info.shmseg = 0; // never attached: Drop must not detach
            return None;
        }
        Some(shm)
    }

    /// The image's layout: bytes per line, bits per pixel, most significant byte first.
    pub fn layout(&self) -> (usize, c_int, bool) {
        // SAFETY: `image` is a valid XImage for the life of self.
        let i = unsafe { &*self.image };
        (
            i.bytes_per_line as usize,
            i.bits_per_pixel,
            i.byte_order == x11_dl::xlib::MSBFirst,
        )
    }

    /// The segment's bytes, to fill with a frame.
    pub fn data(&mut self) -> &mut [u8] {
        let (bpl, ..) = self.layout();
        // SAFETY: the segment is bytes_per_line × height bytes, mapped for the life of
        // self, and only this value writes it (the server reads it during a put).
        unsafe {
            std::slice::from_raw_parts_mut(self.info.shmaddr.cast(), bpl * self.height as usize)
        }
    }

    /// XShmPutImage of the whole image to `drawable`; the caller traps and round-trips.
    ///
    /// # Safety
    /// `dpy` is the open display the image is attached to; `gc` is a GC of it.
    pub unsafe fn put(&mut self, dpy: *mut Display, drawable: c_ulong, gc: x11_dl::xlib::GC) {
        // SAFETY: caller contract; the image and segment are ours and attached.
        unsafe {
            (self.xext.XShmPutImage)(
                dpy,
                drawable,
                gc,
                self.image,
                0,
                0,
                0,
                0,
                self.width,
                self.height,
                0,
            );
        }
    }
}

impl Drop for ShmImage {
    fn drop(&mut self) {
        if self.info.shmseg != 0 && xlib::is_open(self.display) {
            let dpy = self.display.address as *mut Display;
            // SAFETY: the display is open and the segment attached to it.
            unsafe { (self.xext.XShmDetach)(dpy, &mut *self.info) };
        }
        // SAFETY: the image structure is ours; its data pointer is cleared first so Xlib
        // does not free the segment, which shmdt unmaps.
        unsafe {
            (*self.image).data = std::ptr::null_mut();
            (self.x.XDestroyImage)(self.image);
            libc::shmdt(self.info.shmaddr.cast());
        }
    }
}
