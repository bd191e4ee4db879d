/* EGL on X11 through libglvnd (cc x11_window.c -lEGL -lOpenGL -lX11): a display of the
 * X11 platform (eglGetDisplay(Display *), eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR), or
 * eglGetDisplay(EGL_DEFAULT_DISPLAY), which opens $DISPLAY itself),
 * a window config whose EGL_NATIVE_VISUAL_ID is the screen's default visual, an X window
 * of that visual, a window surface (eglCreateWindowSurface or
 * eglCreatePlatformWindowSurface), a desktop GL context, a depth-tested smooth-shaded
 * scene shown with eglSwapBuffers, then the window resized and the scene drawn again at
 * the new size. The window's pixels are read back with XGetImage and written as a PAM.
 * The errors of bad window-surface calls are printed too.
 *
 * Usage: x11_window get_display|platform|default OUT.pam [bad_xid]
 * stdout: values both implementations must agree on; stderr: the renderer (and with
 * bad_xid, the error of a window surface on an XID that is no window). Exit status 0
 * when every EGL call that should succeed did. */
#define GL_GLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 160
#define H 120
#define W2 200
#define H2 150

#include "egl_check.h"
#include "x11_scene.h"
#include "x11_egl.h"

/* Waits for the window's MapNotify (selected with StructureNotifyMask). */
static void wait_mapped(Display *dpy, Window win)
{
    XEvent event;
    do
        XWindowEvent(dpy, win, StructureNotifyMask, &event);
    while (event.type != MapNotify);
}

int main(int argc, char **argv)
{
    if (argc != 3 && argc != 4) {
        fprintf(stderr, "usage: x11_window get_display|platform|default OUT.pam [bad_xid]\n");
        return 2;
    }
    int bad_xid = argc == 4 && strcmp(argv[3], "bad_xid") == 0;
    setvbuf(stdout, NULL, _IONBF, 0);
    int platform = strcmp(argv[1], "platform") == 0;
    int by_default = strcmp(argv[1], "default") == 0;
    Display *x = XOpenDisplay(NULL);
    if (!x) {
        fprintf(stderr, "no X display\n");
        return 2;
    }
    const char *client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    check(client && strstr(client, "EGL_KHR_platform_x11") && strstr(client, "EGL_EXT_platform_x11"),
          "client extensions name EGL_KHR_platform_x11 and EGL_EXT_platform_x11");
    /* EGL_DEFAULT_DISPLAY: the implementation's own connection to $DISPLAY; the window
     * is made on this program's, as X windows can be shared between connections. */
    EGLNativeDisplayType native = by_default ? EGL_DEFAULT_DISPLAY : (EGLNativeDisplayType)x;
    EGLDisplay dpy = platform ? eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, x, NULL)
                              : eglGetDisplay(native);
    check(dpy != EGL_NO_DISPLAY, "display");
    EGLDisplay again = platform ? eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, x, NULL)
                                : eglGetDisplay(native);
    printf("same display again: %d\n", again == dpy);
    EGLint major = 0, minor = 0;
    check(eglInitialize(dpy, &major, &minor), "eglInitialize");
    printf("EGL %d.%d\n", major, minor);

    /* The first RGB8 / depth 24 window config on the default visual. */
    Visual *default_visual = DefaultVisual(x, DefaultScreen(x));
    EGLConfig config = default_visual_config(dpy, x, EGL_WINDOW_BIT);
    if (!config)
        return 1;
    EGLint surface_type = 0, visual_type = 0;
    eglGetConfigAttrib(dpy, config, EGL_SURFACE_TYPE, &surface_type);
    eglGetConfigAttrib(dpy, config, EGL_NATIVE_VISUAL_TYPE, &visual_type);
    printf("config: window %d, pbuffer %d, visual type %d\n",
           (surface_type & EGL_WINDOW_BIT) != 0, (surface_type & EGL_PBUFFER_BIT) != 0,
           visual_type);

    Window root = RootWindow(x, DefaultScreen(x));
    XSetWindowAttributes wa;
    memset(&wa, 0, sizeof wa);
    wa.colormap = XCreateColormap(x, root, default_visual, AllocNone);
    wa.event_mask = StructureNotifyMask;
    Window win = XCreateWindow(x, root, 0, 0, W, H, 0, DefaultDepth(x, DefaultScreen(x)),
                               InputOutput, default_visual, CWColormap | CWEventMask, &wa);
    XMapWindow(x, win);
    wait_mapped(x, win);

    /* Errors first: not a window, a NULL Window *, no config. */
    XSetErrorHandler(ignore_x_errors);
    EGLSurface bad;
    if (bad_xid) {
        /* Mesa 22.3 crashes here (it does not check the XID), so only on request, and
         * on stderr: not compared. */
        bad = eglCreateWindowSurface(dpy, config, (EGLNativeWindowType)0x7ffffff0, NULL);
        EGLint error = eglGetError();
        fprintf(stderr, "eglCreateWindowSurface(bad XID): 0x%04x\n", (unsigned)error);
        check(bad == EGL_NO_SURFACE && error == EGL_BAD_NATIVE_WINDOW,
              "EGL_BAD_NATIVE_WINDOW for a bad XID");
    }
    bad = eglCreatePlatformWindowSurface(dpy, config, NULL, NULL);
    check(bad == EGL_NO_SURFACE, "no surface on NULL");
    expect_error(EGL_BAD_NATIVE_WINDOW, "eglCreatePlatformWindowSurface(NULL)");
    bad = eglCreateWindowSurface(dpy, NULL, (EGLNativeWindowType)win, NULL);
    expect_error(EGL_BAD_CONFIG, "eglCreateWindowSurface(no config)");

    EGLSurface surface;
    if (platform)
        surface = eglCreatePlatformWindowSurface(dpy, config, &win, NULL);
    else
        surface = eglCreateWindowSurface(dpy, config, (EGLNativeWindowType)win, NULL);
    check(surface != EGL_NO_SURFACE, "window surface");
    bad = eglCreateWindowSurface(dpy, config, (EGLNativeWindowType)win, NULL);
    check(bad == EGL_NO_SURFACE, "no second surface on the window");
    expect_error(EGL_BAD_ALLOC, "eglCreateWindowSurface(the same window again)");

    check(eglBindAPI(EGL_OPENGL_API), "eglBindAPI(EGL_OPENGL_API)");
    EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, NULL);
    check(ctx != EGL_NO_CONTEXT, "eglCreateContext");
    check(eglSwapBuffers(dpy, surface) == EGL_FALSE, "swap before make-current fails");
    expect_error(EGL_BAD_SURFACE, "eglSwapBuffers(not current)");
    check(eglMakeCurrent(dpy, surface, surface, ctx), "eglMakeCurrent");
    fprintf(stderr, "GL_RENDERER: %s\n", (const char *)glGetString(GL_RENDERER));

    EGLint w = 0, h = 0, render_buffer = 0;
    eglQuerySurface(dpy, surface, EGL_WIDTH, &w);
    eglQuerySurface(dpy, surface, EGL_HEIGHT, &h);
    eglQuerySurface(dpy, surface, EGL_RENDER_BUFFER, &render_buffer);
    printf("surface %dx%d, render buffer 0x%04x\n", w, h, (unsigned)render_buffer);
    GLint viewport[4], draw_buffer = 0;
    glGetIntegerv(GL_VIEWPORT, viewport);
    glGetIntegerv(GL_DRAW_BUFFER, &draw_buffer);
    printf("viewport %d %d %d %d, draw buffer 0x%04x\n", viewport[0], viewport[1],
           viewport[2], viewport[3], (unsigned)draw_buffer);
    check(eglSwapInterval(dpy, 0), "eglSwapInterval(0)");
    check(eglSwapInterval(dpy, 1), "eglSwapInterval(1)");

    draw_scene(W, H, -30.0f);
    check(eglSwapBuffers(dpy, surface), "eglSwapBuffers");

    /* Resized: the next swap or make-current follows the window's size. */
    XResizeWindow(x, win, W2, H2);
    XSync(x, False);
    draw_scene(W, H, 20.0f);
    check(eglSwapBuffers(dpy, surface), "eglSwapBuffers after the resize");
    eglQuerySurface(dpy, surface, EGL_WIDTH, &w);
    eglQuerySurface(dpy, surface, EGL_HEIGHT, &h);
    printf("after resize and swap: surface %dx%d\n", w, h);
    draw_scene(w, h, -30.0f);
    check(eglSwapBuffers(dpy, surface), "eglSwapBuffers at the new size");
    glFinish();
    XSync(x, False);
    check(write_drawable(x, win, W2, H2, argv[2]), "XGetImage of the window");

    check(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT), "release");
    check(eglDestroySurface(dpy, surface), "eglDestroySurface");
    check(eglDestroyContext(dpy, ctx), "eglDestroyContext");
    XDestroyWindow(x, win);
    check(eglTerminate(dpy), "eglTerminate");
    printf("failures: %d\n", failures);
    XCloseDisplay(x);
    return failures ? 1 : 0;
}
