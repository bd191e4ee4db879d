/* EGL pixmap surfaces on X11 through libglvnd (cc x11_pixmap.c -lEGL -lOpenGL -lX11): an
 * RGB8 / depth 24 config with EGL_PIXMAP_BIT on the screen's default visual, an X pixmap
 * of the visual's depth, a pixmap surface (eglCreatePixmapSurface, or
 * eglCreatePlatformPixmapSurface with a Pixmap *), a desktop GL context drawing the
 * scene of x11_scene.h into it, finished with glFinish and eglWaitGL (EGL 1.5 §3.8: then
 * the pixmap holds the rendering), and the pixmap read back with XGetImage.
 *
 * In `copy` mode the scene is drawn into a pbuffer of the same config instead and put
 * into the pixmap by eglCopyBuffers (EGL 1.5 §3.9.2), whose errors are printed too:
 * softgl only, as Mesa 22.3's copies nothing (tests/egl.rs compares the image with
 * Mesa's `pixmap` one).
 *
 * Usage: x11_pixmap pixmap|platform|copy OUT.pam [bad_pixmaps]
 * stdout: values both implementations must agree on (the errors of the spec's bad calls
 * among them); stderr: the renderer and, with bad_pixmaps, the errors of calls Mesa 22.3
 * does not check (an XID that is no pixmap, a window, a pixmap of another depth, making
 * current a surface whose pixmap was freed), not compared. Exit status 0 when every check passed. */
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

#include "egl_check.h"
#include "x11_scene.h"
#include "x11_egl.h"

/* A call softgl answers with the spec's error and Mesa does not check: on stderr. */
static void unchecked(EGLDisplay dpy, EGLSurface s, EGLint want, const char *what)
{
    EGLint got = eglGetError();
    fprintf(stderr, "%s: 0x%04x\n", what, (unsigned)got);
    if (s != EGL_NO_SURFACE)
        eglDestroySurface(dpy, s);
    check(s == EGL_NO_SURFACE && got == want, what);
}

/* The copy mode: the scene drawn into pbuffer `surface` and copied into `pixmap` with
 * eglCopyBuffers, after its errors (a pixmap of another size, a bad XID). */
static int copy_buffers(Display *x, EGLDisplay dpy, EGLConfig config, EGLSurface surface,
                        Pixmap pixmap, const char *path)
{
    check(eglBindAPI(EGL_OPENGL_API), "eglBindAPI(EGL_OPENGL_API)");
    EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, NULL);
    check(ctx != EGL_NO_CONTEXT && eglMakeCurrent(dpy, surface, surface, ctx),
          "a context current on the pbuffer");
    fprintf(stderr, "GL_RENDERER: %s\n", (const char *)glGetString(GL_RENDERER));
    draw_scene(W, H, -30.0f);
    Pixmap small = XCreatePixmap(x, RootWindow(x, DefaultScreen(x)), W / 2, H, 24);
    XSync(x, False);
    check(!eglCopyBuffers(dpy, surface, (EGLNativePixmapType)small), "no copy to a smaller pixmap");
    expect_error(EGL_BAD_MATCH, "eglCopyBuffers(a pixmap of another size)");
    check(!eglCopyBuffers(dpy, surface, (EGLNativePixmapType)0x7ffffff0), "no copy to a bad XID");
    expect_error(EGL_BAD_NATIVE_PIXMAP, "eglCopyBuffers(bad XID)");
    XFreePixmap(x, small);
    check(eglCopyBuffers(dpy, surface, (EGLNativePixmapType)pixmap), "eglCopyBuffers");
    XSync(x, False);
    check(write_drawable(x, pixmap, W, H, path), "XGetImage of the pixmap");
    check(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT), "release");
    check(eglDestroySurface(dpy, surface) && eglDestroyContext(dpy, ctx), "destroy");
    XFreePixmap(x, pixmap);
    check(eglTerminate(dpy), "eglTerminate");
    printf("failures: %d\n", failures);
    XCloseDisplay(x);
    return failures ? 1 : 0;
}

int main(int argc, char **argv)
{
    if (argc != 3 && argc != 4) {
        fprintf(stderr, "usage: x11_pixmap pixmap|platform|copy OUT.pam [bad_pixmaps]\n");
        return 2;
    }
    int platform = strcmp(argv[1], "platform") == 0;
    int copy = strcmp(argv[1], "copy") == 0;
    int bad_pixmaps = argc == 4 && strcmp(argv[3], "bad_pixmaps") == 0;
    setvbuf(stdout, NULL, _IONBF, 0);
    Display *x = XOpenDisplay(NULL);
    if (!x) {
        fprintf(stderr, "no X display\n");
        return 2;
    }
    int screen = DefaultScreen(x);
    EGLDisplay dpy = eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, x, NULL);
    check(dpy != EGL_NO_DISPLAY, "display");
    check(eglInitialize(dpy, NULL, NULL), "eglInitialize");

    EGLConfig config = default_visual_config(dpy, x, EGL_PIXMAP_BIT);
    if (!config)
        return 1;
    EGLint surface_type = 0;
    eglGetConfigAttrib(dpy, config, EGL_SURFACE_TYPE, &surface_type);
    printf("config: window %d, pixmap %d, pbuffer %d\n", (surface_type & EGL_WINDOW_BIT) != 0,
           (surface_type & EGL_PIXMAP_BIT) != 0, (surface_type & EGL_PBUFFER_BIT) != 0);

    Window root = RootWindow(x, screen);
    Pixmap pixmap = XCreatePixmap(x, root, W, H, (unsigned)DefaultDepth(x, screen));
    XSync(x, False);

    /* The spec's errors that both check. */
    XSetErrorHandler(ignore_x_errors);
    EGLSurface bad = eglCreatePixmapSurface(dpy, NULL, pixmap, NULL);
    expect_error(EGL_BAD_CONFIG, "eglCreatePixmapSurface(no config)");
    bad = eglCreatePlatformPixmapSurface(dpy, config, NULL, NULL);
    check(bad == EGL_NO_SURFACE, "no surface on NULL");
    expect_error(EGL_BAD_NATIVE_PIXMAP, "eglCreatePlatformPixmapSurface(NULL)");
    const EGLint render_buffer_attrib[] = {EGL_RENDER_BUFFER, EGL_BACK_BUFFER, EGL_NONE};
    bad = eglCreatePixmapSurface(dpy, config, pixmap, render_buffer_attrib);
    check(bad == EGL_NO_SURFACE, "no surface with EGL_RENDER_BUFFER");
    expect_error(EGL_BAD_ATTRIBUTE, "eglCreatePixmapSurface(EGL_RENDER_BUFFER)");
    if (bad_pixmaps) {
        bad = eglCreatePixmapSurface(dpy, config, (EGLNativePixmapType)0x7ffffff0, NULL);
        unchecked(dpy, bad, EGL_BAD_NATIVE_PIXMAP, "eglCreatePixmapSurface(bad XID)");
        bad = eglCreatePixmapSurface(dpy, config, (EGLNativePixmapType)root, NULL);
        unchecked(dpy, bad, EGL_BAD_NATIVE_PIXMAP, "eglCreatePixmapSurface(a window)");
        Pixmap shallow = XCreatePixmap(x, root, W, H, 16);
        XSync(x, False);
        bad = eglCreatePixmapSurface(dpy, config, shallow, NULL);
        unchecked(dpy, bad, EGL_BAD_MATCH, "eglCreatePixmapSurface(depth 16)");
        XFreePixmap(x, shallow);
    }

    EGLSurface surface;
    if (copy) {
        const EGLint size[] = {EGL_WIDTH, W, EGL_HEIGHT, H, EGL_NONE};
        surface = eglCreatePbufferSurface(dpy, config, size);
        check(surface != EGL_NO_SURFACE, "pbuffer");
        return copy_buffers(x, dpy, config, surface, pixmap, argv[2]);
    }
    if (platform)
        surface = eglCreatePlatformPixmapSurface(dpy, config, &pixmap, NULL);
    else
        surface = eglCreatePixmapSurface(dpy, config, pixmap, NULL);
    check(surface != EGL_NO_SURFACE, "pixmap surface");
    bad = eglCreatePixmapSurface(dpy, config, pixmap, NULL);
    check(bad == EGL_NO_SURFACE, "no second surface on the pixmap");
    expect_error(EGL_BAD_ALLOC, "eglCreatePixmapSurface(the same pixmap again)");

    check(eglBindAPI(EGL_OPENGL_API), "eglBindAPI(EGL_OPENGL_API)");
    EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, NULL);
    check(ctx != EGL_NO_CONTEXT, "eglCreateContext");
    check(eglMakeCurrent(dpy, surface, surface, ctx), "eglMakeCurrent");
    fprintf(stderr, "GL_RENDERER: %s\n", (const char *)glGetString(GL_RENDERER));

    EGLint w = 0, h = 0, render_buffer = 0, context_buffer = 0;
    eglQuerySurface(dpy, surface, EGL_WIDTH, &w);
    eglQuerySurface(dpy, surface, EGL_HEIGHT, &h);
    eglQuerySurface(dpy, surface, EGL_RENDER_BUFFER, &render_buffer);
    eglQueryContext(dpy, ctx, EGL_RENDER_BUFFER, &context_buffer);
    printf("surface %dx%d, render buffer 0x%04x, context's 0x%04x\n", w, h,
           (unsigned)render_buffer, (unsigned)context_buffer);
    GLint viewport[4], draw_buffer = 0, read_buffer = 0;
    GLboolean doublebuffer = 2;
    glGetIntegerv(GL_VIEWPORT, viewport);
    glGetIntegerv(GL_DRAW_BUFFER, &draw_buffer);
    glGetIntegerv(GL_READ_BUFFER, &read_buffer);
    glGetBooleanv(GL_DOUBLEBUFFER, &doublebuffer);
    printf("viewport %d %d %d %d, draw buffer 0x%04x, read buffer 0x%04x, doublebuffer %d\n",
           viewport[0], viewport[1], viewport[2], viewport[3], (unsigned)draw_buffer,
           (unsigned)read_buffer, doublebuffer);

    draw_scene(W, H, -30.0f);
    /* A pixmap has no back buffer: eglSwapBuffers has no effect (EGL 1.5 §3.10.1). */
    check(eglSwapBuffers(dpy, surface), "eglSwapBuffers on a pixmap");
    glFinish();
    check(eglWaitGL(), "eglWaitGL");
    GLubyte centre[4] = {0};
    glReadPixels(W / 2, H / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, centre);
    printf("glReadPixels centre: %d %d %d %d\n", centre[0], centre[1], centre[2], centre[3]);
    XSync(x, False);
    check(write_drawable(x, pixmap, W, H, argv[2]), "XGetImage of the pixmap");
    if (bad_pixmaps) {
        /* A surface whose pixmap was freed cannot be made current; what was current
         * stays current. */
        Pixmap gone = XCreatePixmap(x, root, W, H, (unsigned)DefaultDepth(x, screen));
        EGLSurface orphan = eglCreatePixmapSurface(dpy, config, gone, NULL);
        check(orphan != EGL_NO_SURFACE, "a second pixmap surface");
        XFreePixmap(x, gone);
        XSync(x, False);
        EGLBoolean made = eglMakeCurrent(dpy, orphan, orphan, ctx);
        EGLint error = eglGetError();
        fprintf(stderr, "eglMakeCurrent(freed pixmap): 0x%04x\n", (unsigned)error);
        check(!made && error == EGL_BAD_NATIVE_PIXMAP, "EGL_BAD_NATIVE_PIXMAP for a freed pixmap");
        check(eglGetCurrentSurface(EGL_DRAW) == surface, "the pixmap surface still current");
        check(eglDestroySurface(dpy, orphan), "eglDestroySurface(freed pixmap's)");
    }

    check(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT), "release");
    check(eglDestroySurface(dpy, surface), "eglDestroySurface");
    check(eglDestroyContext(dpy, ctx), "eglDestroyContext");
    XFreePixmap(x, pixmap);
    check(eglTerminate(dpy), "eglTerminate");
    printf("failures: %d\n", failures);
    XCloseDisplay(x);
    return failures ? 1 : 0;
}
