/* egl_check.h - the EGL programs' checks: each failed one printed on stdout (with EGL's
 * error) and counted, the count deciding the exit status. */
#ifndef EGL_CHECK_H
#define EGL_CHECK_H

#include <EGL/egl.h>
#include <stdio.h>

static int failures = 0;

static void check(int ok, const char *what)
{
    if (!ok) {
        printf("FAILED: %s (eglGetError 0x%04x)\n", what, (unsigned)eglGetError());
        failures++;
    }
}

#endif
