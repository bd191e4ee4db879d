/* Which platform eglGetDisplay(EGL_DEFAULT_DISPLAY) and eglGetPlatformDisplay(
 * EGL_PLATFORM_X11_KHR, NULL) give (cc default_display.c -lEGL): run with and without
 * $DISPLAY and EGL_PLATFORM, it prints whether a display came back, whether asking again
 * gives the same one, eglInitialize's result and error, and whether the display's
 * configs render to windows (an X11 display's do, a surfaceless one's do not).
 *
 * Usage: default_display default|x11_null
 * stdout: the values both implementations must agree on. Exit status 0. */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <stdio.h>
#include <string.h>

static EGLDisplay get(int x11_null)
{
    return x11_null ? eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, NULL, NULL)
                    : eglGetDisplay(EGL_DEFAULT_DISPLAY);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: default_display default|x11_null\n");
        return 2;
    }
    int x11_null = strcmp(argv[1], "x11_null") == 0;
    EGLDisplay dpy = get(x11_null);
    EGLint error = eglGetError();
    printf("display: %s, error 0x%04x\n", dpy == EGL_NO_DISPLAY ? "none" : "made",
           (unsigned)error);
    if (dpy == EGL_NO_DISPLAY)
        return 0;
    printf("same display again: %d\n", get(x11_null) == dpy);
    EGLBoolean ok = eglInitialize(dpy, NULL, NULL);
    error = eglGetError();
    printf("eglInitialize: %d, error 0x%04x\n", ok, (unsigned)error);
    if (!ok)
        return 0;
    EGLConfig configs[256];
    EGLint n = 0, windows = 0, pixmaps = 0, pbuffers = 0;
    eglGetConfigs(dpy, configs, 256, &n);
    for (EGLint i = 0; i < n; i++) {
        EGLint type = 0;
        eglGetConfigAttrib(dpy, configs[i], EGL_SURFACE_TYPE, &type);
        windows += (type & EGL_WINDOW_BIT) != 0;
        pixmaps += (type & EGL_PIXMAP_BIT) != 0;
        pbuffers += (type & EGL_PBUFFER_BIT) != 0;
    }
    /* Counts differ between the two (Mesa has more formats): only whether there are. */
    printf("configs: window %d, pixmap %d, pbuffer %d\n", windows > 0, pixmaps > 0,
           pbuffers > 0);
    eglTerminate(dpy);
    return 0;
}
