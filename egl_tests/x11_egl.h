/* x11_egl.h - what the EGL programs on X drawables share: an EGL error expected
 * (counted in egl_check.h's failures when another comes), an X error handler that
 * ignores the errors a bad native handle provokes, and the choice of their config. */
#ifndef X11_EGL_H
#define X11_EGL_H

#include <EGL/egl.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>

#include "egl_check.h"

static void expect_error(EGLint want, const char *what)
{
    EGLint got = eglGetError();
    printf("%s: 0x%04x\n", what, (unsigned)got);
    if (got != want) {
        printf("FAILED: %s: 0x%04x expected\n", what, (unsigned)want);
        failures++;
    }
}

static int ignore_x_errors(Display *dpy, XErrorEvent *event)
{
    (void)dpy;
    (void)event;
    return 0;
}

/* The first RGB8 / depth 24 config of `surface_bit` (EGL_WINDOW_BIT, EGL_PIXMAP_BIT)
 * on the default visual of `x`, without samples or alpha; NULL (a failed check) when
 * there is none. */
static EGLConfig default_visual_config(EGLDisplay dpy, Display *x, EGLint surface_bit)
{
    EGLint vid = (EGLint)XVisualIDFromVisual(DefaultVisual(x, DefaultScreen(x)));
    const EGLint attribs[] = {EGL_SURFACE_TYPE, surface_bit, EGL_RENDERABLE_TYPE,
                              EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                              EGL_BLUE_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_NONE};
    EGLConfig configs[256], config = NULL;
    EGLint n = 0;
    check(eglChooseConfig(dpy, attribs, configs, 256, &n) && n > 0, "eglChooseConfig");
    for (EGLint i = 0; i < n && !config; i++) {
        EGLint v = 0, samples = -1, alpha = -1;
        eglGetConfigAttrib(dpy, configs[i], EGL_NATIVE_VISUAL_ID, &v);
        eglGetConfigAttrib(dpy, configs[i], EGL_SAMPLES, &samples);
        eglGetConfigAttrib(dpy, configs[i], EGL_ALPHA_SIZE, &alpha);
        if (v == vid && samples == 0 && alpha == 0)
            config = configs[i];
    }
    check(config != NULL, "a config on the default visual");
    return config;
}

#endif
