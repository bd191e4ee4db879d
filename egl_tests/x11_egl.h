/* x11_errors.h - what the EGL programs on X drawables share to check errors: an EGL
 * error expected (counted in egl_check.h's failures when another comes) and an X
 * error handler that ignores the errors a bad native handle provokes. */
#ifndef X11_ERRORS_H
#define X11_ERRORS_H

#include <EGL/egl.h>
#include <X11/Xlib.h>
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

#endif
