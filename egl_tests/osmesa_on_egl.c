/* The OSMesa calls of c_tests/common.h (OSMesaCreateContext(Ext), OSMesaMakeCurrent,
 * OSMesaDestroyContext, OSMesaGetCurrentContext, OSMesaGetProcAddress) on EGL through
 * libglvnd: a headless display, an RGBA8 pbuffer config with the depth and stencil
 * OSMesa would choose, a pbuffer of the buffer's size. The scenes read their image back
 * with glReadPixels (ct_save), so the caller's buffer itself is never written.
 * An EGL pbuffer is back-buffered (its EGL_RENDER_BUFFER is EGL_BACK_BUFFER, and there is
 * no single-buffered one to ask for), where an OSMesa buffer is single (GL_DRAW_BUFFER
 * and GL_READ_BUFFER GL_FRONT at first): a context made current the first time gets
 * OSMesa's GL_FRONT for both, the one colour buffer GL_FRONT and GL_BACK both name.
 *
 * The display's platform is the environment's OSMESA_ON_EGL_PLATFORM:
 * - `surfaceless` (or unset): eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA,
 *   EGL_DEFAULT_DISPLAY);
 * - `device`: EGL_EXT_platform_device, eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT)
 *   on the first device eglQueryDevicesEXT lists (the software one where Mesa lists
 *   hardware devices too: egl_software_device).
 * Any other value fails OSMesaCreateContext(Ext) with a note on stderr.
 *
 * tests/egl.rs builds each c_tests scene that uses only these with this file
 * (cc scene.c osmesa_on_egl.c -lEGL -lOpenGL -lm), runs it on softgl's EGL on both
 * platforms, where its image must be byte-identical to the scene's through softgl's
 * libOSMesa, and compares softgl's EGL with Mesa's. */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "egl_common.h"

struct osmesa_context {
    EGLConfig config;
    EGLContext ctx;
    EGLSurface surface;
    int width, height;
    int made_current; /* whether OSMesa's draw and read buffers have been set */
};

static EGLDisplay dpy = EGL_NO_DISPLAY;
static OSMesaContext current = NULL;

/* The display of OSMESA_ON_EGL_PLATFORM's platform (see above), not yet initialized;
 * EGL_NO_DISPLAY with a note when there is none. */
static EGLDisplay platform_display(void)
{
    const char *platform = getenv("OSMESA_ON_EGL_PLATFORM");
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    if (!get_platform_display)
        return EGL_NO_DISPLAY;
    if (!platform || strcmp(platform, "surfaceless") == 0)
        return get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    if (strcmp(platform, "device") == 0) {
        EGLint count;
        EGLDeviceEXT device = egl_software_device(&count);
        if (device)
            return get_platform_display(EGL_PLATFORM_DEVICE_EXT, device, NULL);
        fprintf(stderr, "osmesa_on_egl: no EGL device (%d listed)\n", count);
        return EGL_NO_DISPLAY;
    }
    fprintf(stderr, "osmesa_on_egl: OSMESA_ON_EGL_PLATFORM=%s is neither surfaceless nor device\n",
            platform);
    return EGL_NO_DISPLAY;
}

static EGLDisplay display(void)
{
    if (dpy == EGL_NO_DISPLAY) {
        dpy = platform_display();
        if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, NULL, NULL) ||
            !eglBindAPI(EGL_OPENGL_API)) {
            fprintf(stderr, "osmesa_on_egl: no EGL display (0x%04x)\n", (unsigned)eglGetError());
            dpy = EGL_NO_DISPLAY;
        }
    }
    return dpy;
}

OSMesaContext OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits,
                                     GLint accumBits, OSMesaContext sharelist)
{
    if (format != OSMESA_RGBA || accumBits > 0 || sharelist || display() == EGL_NO_DISPLAY)
        return NULL;
    /* OSMesa's choice: Z24S8 with stencil, else Z24 from 24 bits, Z16 from 16. */
    EGLint depth = stencilBits > 0 ? 24 : depthBits >= 24 ? 24 : depthBits >= 16 ? 16 : 0;
    EGLint stencil = stencilBits > 0 ? 8 : 0;
    if (stencilBits > 0 && depthBits <= 0)
        return NULL; /* no stencil-only EGL config */
    EGLConfig config = egl_rgba8_config(dpy, depth, stencil);
    if (!config)
        return NULL;
    struct osmesa_context *c = calloc(1, sizeof *c);
    if (!c)
        return NULL;
    c->config = config;
    c->ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, NULL);
    c->surface = EGL_NO_SURFACE;
    if (c->ctx == EGL_NO_CONTEXT) {
        free(c);
        return NULL;
    }
    return c;
}

OSMesaContext OSMesaCreateContext(GLenum format, OSMesaContext sharelist)
{
    return OSMesaCreateContextExt(format, 24, 8, 0, sharelist);
}

GLboolean OSMesaMakeCurrent(OSMesaContext c, void *buffer, GLenum type, GLsizei width,
                            GLsizei height)
{
    if (!c) {
        current = NULL;
        return eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    if (!buffer || type != GL_UNSIGNED_BYTE || width < 1 || height < 1)
        return GL_FALSE;
    if (c->surface == EGL_NO_SURFACE || c->width != width || c->height != height) {
        const EGLint size[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
        EGLSurface surface = eglCreatePbufferSurface(dpy, c->config, size);
        if (surface == EGL_NO_SURFACE)
            return GL_FALSE;
        if (c->surface != EGL_NO_SURFACE)
            eglDestroySurface(dpy, c->surface);
        c->surface = surface;
        c->width = width;
        c->height = height;
    }
    if (!eglMakeCurrent(dpy, c->surface, c->surface, c->ctx))
        return GL_FALSE;
    if (!c->made_current) {
        glDrawBuffer(GL_FRONT);
        glReadBuffer(GL_FRONT);
        c->made_current = 1;
    }
    current = c;
    return GL_TRUE;
}

void OSMesaDestroyContext(OSMesaContext c)
{
    if (!c)
        return;
    if (current == c) {
        eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        current = NULL;
    }
    eglDestroyContext(dpy, c->ctx);
    if (c->surface != EGL_NO_SURFACE)
        eglDestroySurface(dpy, c->surface);
    free(c);
}

OSMesaContext OSMesaGetCurrentContext(void)
{
    return current;
}

OSMESAproc OSMesaGetProcAddress(const char *funcName)
{
    return (OSMESAproc)eglGetProcAddress(funcName);
}
