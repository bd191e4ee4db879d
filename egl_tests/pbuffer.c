/* EGL without a window system, through libglvnd (cc pbuffer.c -lEGL -lOpenGL):
 * a display of the surfaceless or device platform (or eglGetDisplay(EGL_DEFAULT_DISPLAY)),
 * an RGBA8 / depth 24 / stencil 8 pbuffer config, a desktop GL context, a depth-tested
 * smooth-shaded scene read back with glReadPixels and written as a PPM, then the same
 * context surfaceless (EGL_KHR_surfaceless_context) and a second context made current
 * first without a surface and then on the pbuffer; debug contexts (GL_CONTEXT_FLAGS,
 * GL_DEBUG_OUTPUT on at first).
 *
 * Usage: pbuffer surfaceless|device|default OUT.ppm
 * stdout: values both implementations must agree on; stderr: the renderer and client
 * APIs, which differ. Exit status 0 when every EGL call that should succeed did. */
#define GL_GLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "egl_common.h"

#define W 200
#define H 150

#include "egl_check.h"

/* GL_CONTEXT_FLAGS, GL_DEBUG_OUTPUT, and whether an error is logged as a message. */
static void print_debug_state(const char *what)
{
    GLint flags = -1, logged = -1;
    GLboolean output = glIsEnabled(GL_DEBUG_OUTPUT);
    glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
    glEnable(0x1234);
    glGetIntegerv(GL_DEBUG_LOGGED_MESSAGES, &logged);
    printf("%s: context flags 0x%x, debug output %d, synchronous %d, error 0x%04x logged %d\n",
           what, flags, output, glIsEnabled(GL_DEBUG_OUTPUT_SYNCHRONOUS), glGetError(), logged);
}

static EGLDisplay open_display(const char *platform)
{
    if (strcmp(platform, "default") == 0)
        return eglGetDisplay(EGL_DEFAULT_DISPLAY);
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    if (!get_platform_display)
        return EGL_NO_DISPLAY;
    if (strcmp(platform, "surfaceless") == 0)
        return get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    EGLint count = 0;
    EGLDeviceEXT chosen = egl_software_device(&count);
    check(chosen != NULL, "eglQueryDevicesEXT, eglQueryDeviceStringEXT(EGL_EXTENSIONS)");
    fprintf(stderr, "devices: %d\n", count);
    return get_platform_display(EGL_PLATFORM_DEVICE_EXT, chosen, NULL);
}

/* The RGBA8 / depth 24 / stencil 8 config, described. */
static EGLConfig choose_config(EGLDisplay dpy)
{
    EGLConfig config = egl_rgba8_config(dpy, 24, 8);
    if (config) {
        EGLint surface_type, renderable, samples;
        eglGetConfigAttrib(dpy, config, EGL_SURFACE_TYPE, &surface_type);
        eglGetConfigAttrib(dpy, config, EGL_RENDERABLE_TYPE, &renderable);
        eglGetConfigAttrib(dpy, config, EGL_SAMPLES, &samples);
        printf("config: rgba 8888 depth 24 stencil 8, pbuffer %d, opengl %d, samples %d\n",
               (surface_type & EGL_PBUFFER_BIT) != 0, (renderable & EGL_OPENGL_BIT) != 0,
               samples);
    }
    return config;
}

static void print_gl_state(const char *when)
{
    GLint viewport[4], draw_buffer, read_buffer, bits[3];
    glGetIntegerv(GL_VIEWPORT, viewport);
    glGetIntegerv(GL_DRAW_BUFFER, &draw_buffer);
    glGetIntegerv(GL_READ_BUFFER, &read_buffer);
    glGetIntegerv(GL_DEPTH_BITS, &bits[0]);
    glGetIntegerv(GL_STENCIL_BITS, &bits[1]);
    glGetIntegerv(GL_ALPHA_BITS, &bits[2]);
    printf("%s: viewport %d %d %d %d, draw buffer 0x%04x, read buffer 0x%04x, depth %d "
           "stencil %d alpha %d, glGetError 0x%04x\n",
           when, viewport[0], viewport[1], viewport[2], viewport[3], draw_buffer, read_buffer,
           bits[0], bits[1], bits[2], glGetError());
}

static void print_pixel(const char *what, int x, int y)
{
    unsigned char p[4] = {0, 0, 0, 0};
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    printf("%s: (%d, %d) = %d %d %d %d\n", what, x, y, p[0], p[1], p[2], p[3]);
}

static void draw_scene(void)
{
    glClearColor(0.1f, 0.15f, 0.2f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.75, 0.75, 1.5, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);

    /* Two triangles crossing in depth. */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(-1.5f, -1.0f, -0.8f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(1.5f, -1.0f, 0.8f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(0.0f, 1.3f, 0.0f);
    glColor3f(1.0f, 1.0f, 0.0f); glVertex3f(-1.5f, 0.8f, 0.9f);
    glColor3f(0.0f, 1.0f, 1.0f); glVertex3f(1.4f, 0.9f, -0.9f);
    glColor3f(1.0f, 0.0f, 1.0f); glVertex3f(0.2f, -1.4f, 0.1f);
    glEnd();

    /* A smooth-shaded quad strip floor behind them, with alpha. */
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 8; i++) {
        float x = -2.0f + 0.5f * (float)i;
        glColor4f(0.2f + 0.1f * (float)i, 0.5f, 0.9f - 0.1f * (float)i, 0.5f);
        glVertex3f(x, -1.2f, -2.0f);
        glColor4f(0.9f, 0.3f + 0.07f * (float)i, 0.2f, 1.0f);
        glVertex3f(x, -1.2f, 2.0f);
    }
    glEnd();

    /* Lines and points in front. */
    glDisable(GL_DEPTH_TEST);
    glBegin(GL_LINE_LOOP);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(-1.0f, -1.0f, 1.0f);
    glColor3f(0.5f, 0.5f, 0.5f); glVertex3f(1.0f, -1.0f, 1.0f);
    glColor3f(1.0f, 0.5f, 0.0f); glVertex3f(1.0f, 1.0f, 1.0f);
    glEnd();
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 10; i++) {
        glColor3f(0.1f * (float)i, 1.0f, 0.3f);
        glVertex3f(-1.2f + 0.25f * (float)i, 1.1f, 0.5f);
    }
    glEnd();
    glEnable(GL_DEPTH_TEST);
}

static int write_ppm(const char *path)
{
    static unsigned char pixels[W * H * 4];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    FILE *f = fopen(path, "wb");
    if (!f)
        return 0;
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", W, H);
    for (int y = H - 1; y >= 0; y--)
        fwrite(pixels + (size_t)y * W * 4, 4, W, f);
    return fclose(f) == 0;
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: %s surfaceless|device|default OUT.pam\n", argv[0]);
        return 2;
    }
    EGLDisplay dpy = open_display(argv[1]);
    check(dpy != EGL_NO_DISPLAY, "display");
    if (dpy == EGL_NO_DISPLAY)
        return 1;
    EGLint major = 0, minor = 0;
    check(eglInitialize(dpy, &major, &minor), "eglInitialize");
    printf("EGL %d.%d\n", major, minor);
    fprintf(stderr, "vendor: %s\nclient APIs: %s\n", eglQueryString(dpy, EGL_VENDOR),
            eglQueryString(dpy, EGL_CLIENT_APIS));
    const char *ext = eglQueryString(dpy, EGL_EXTENSIONS);
    printf("EGL_KHR_create_context %d, EGL_KHR_surfaceless_context %d\n",
           ext && strstr(ext, "EGL_KHR_create_context") != NULL,
           ext && strstr(ext, "EGL_KHR_surfaceless_context") != NULL);
    check(eglBindAPI(EGL_OPENGL_API), "eglBindAPI(EGL_OPENGL_API)");
    printf("eglQueryAPI 0x%04x\n", eglQueryAPI());

    EGLConfig config = choose_config(dpy);
    check(config != NULL, "an RGBA8 D24S8 config");
    if (!config)
        return 1;
    static const EGLint pbuffer_attribs[] = {EGL_WIDTH, W, EGL_HEIGHT, H, EGL_NONE};
    EGLSurface pbuffer = eglCreatePbufferSurface(dpy, config, pbuffer_attribs);
    check(pbuffer != EGL_NO_SURFACE, "eglCreatePbufferSurface");
    EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, NULL);
    check(ctx != EGL_NO_CONTEXT, "eglCreateContext");
    EGLint v = 0;
    check(eglQueryContext(dpy, ctx, EGL_CONTEXT_CLIENT_TYPE, &v), "eglQueryContext");
    printf("context client type 0x%04x\n", v);
    check(eglQueryContext(dpy, ctx, EGL_RENDER_BUFFER, &v), "eglQueryContext");
    printf("render buffer before make current 0x%04x\n", v);

    check(eglMakeCurrent(dpy, pbuffer, pbuffer, ctx), "eglMakeCurrent(pbuffer)");
    printf("current: context %d draw %d read %d display %d\n", eglGetCurrentContext() == ctx,
           eglGetCurrentSurface(EGL_DRAW) == pbuffer, eglGetCurrentSurface(EGL_READ) == pbuffer,
           eglGetCurrentDisplay() == dpy);
    fprintf(stderr, "GL_RENDERER: %s\nGL_VERSION: %s\n", (const char *)glGetString(GL_RENDERER),
            (const char *)glGetString(GL_VERSION));
    check(eglQueryContext(dpy, ctx, EGL_RENDER_BUFFER, &v), "eglQueryContext");
    printf("render buffer on a pbuffer 0x%04x\n", v);
    EGLint w = 0, h = 0, rb = 0;
    check(eglQuerySurface(dpy, pbuffer, EGL_WIDTH, &w), "eglQuerySurface(EGL_WIDTH)");
    check(eglQuerySurface(dpy, pbuffer, EGL_HEIGHT, &h), "eglQuerySurface(EGL_HEIGHT)");
    check(eglQuerySurface(dpy, pbuffer, EGL_RENDER_BUFFER, &rb), "eglQuerySurface");
    printf("pbuffer %dx%d, render buffer 0x%04x\n", w, h, rb);
    print_gl_state("on the pbuffer");

    draw_scene();
    check(eglSwapBuffers(dpy, pbuffer), "eglSwapBuffers(pbuffer)");
    check(eglSwapInterval(dpy, 0), "eglSwapInterval");
    check(eglWaitClient(), "eglWaitClient");
    check(eglWaitGL(), "eglWaitGL");
    check(write_ppm(argv[2]), "write the image");
    printf("glGetError after the scene 0x%04x\n", glGetError());

    /* The same context without a surface keeps its state. */
    check(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx), "eglMakeCurrent(surfaceless)");
    printf("surfaceless: current context %d, draw surface none %d\n", eglGetCurrentContext() == ctx,
           eglGetCurrentSurface(EGL_DRAW) == EGL_NO_SURFACE);
    GLint viewport[4];
    glGetIntegerv(GL_VIEWPORT, viewport);
    printf("surfaceless: viewport kept %d %d %d %d\n", viewport[0], viewport[1], viewport[2],
           viewport[3]);
    /* With no surface, framebuffer 0 is GL_FRAMEBUFFER_UNDEFINED (what MuJoCo asks to
     * find out that there is no window) and drawing records
     * GL_INVALID_FRAMEBUFFER_OPERATION. */
    printf("surfaceless: framebuffer status 0x%04x\n", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    printf("surfaceless glClear: glGetError 0x%04x\n", glGetError());
    glBegin(GL_TRIANGLES);
    glVertex2f(0.0f, 0.0f); glVertex2f(1.0f, 0.0f); glVertex2f(0.0f, 1.0f);
    glEnd();
    printf("surfaceless glBegin: glGetError 0x%04x\n", glGetError());
    {
        GLubyte px[4];
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        printf("surfaceless glReadPixels: glGetError 0x%04x\n", glGetError());
    }
    glFinish();

    /* A second context, first made current with no surface. */
    EGLContext ctx2 = eglCreateContext(dpy, config, EGL_NO_CONTEXT, NULL);
    check(ctx2 != EGL_NO_CONTEXT, "eglCreateContext(second)");
    check(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx2), "eglMakeCurrent(second, surfaceless)");
    glGetIntegerv(GL_VIEWPORT, viewport);
    printf("second, surfaceless first: viewport %d %d %d %d\n", viewport[0], viewport[1],
           viewport[2], viewport[3]);
    check(eglMakeCurrent(dpy, pbuffer, pbuffer, ctx2), "eglMakeCurrent(second, pbuffer)");
    print_gl_state("second, then on the pbuffer");
    /* The pbuffer's pixels are the surface's: the second context reads what the first
     * drew, draws over a corner, and the first context then sees that corner. */
    print_pixel("second context reads the first's scene", 100, 75);
    glClearColor(1.0f, 0.5f, 0.25f, 1.0f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 10, 10);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    check(eglMakeCurrent(dpy, pbuffer, pbuffer, ctx), "eglMakeCurrent(first again)");
    print_pixel("first context reads the second's corner", 5, 5);
    print_pixel("first context reads its scene", 100, 75);

    print_debug_state("first context");

    /* Debug contexts (EGL 1.5's EGL_CONTEXT_OPENGL_DEBUG, EGL_KHR_create_context's flag):
     * GL_CONTEXT_FLAG_DEBUG_BIT, and debug output on from the start, as Mesa makes them. */
    {
        static const EGLint debug15[] = {EGL_CONTEXT_OPENGL_DEBUG, EGL_TRUE, EGL_NONE};
        static const EGLint debug_khr[] = {EGL_CONTEXT_FLAGS_KHR,
                                           EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR, EGL_NONE};
        const EGLint *lists[2] = {debug15, debug_khr};
        const char *names[2] = {"EGL_CONTEXT_OPENGL_DEBUG", "EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR"};
        int i;
        for (i = 0; i < 2; i++) {
            EGLContext debug = eglCreateContext(dpy, config, EGL_NO_CONTEXT, lists[i]);
            check(debug != EGL_NO_CONTEXT, "eglCreateContext(debug)");
            check(eglMakeCurrent(dpy, pbuffer, pbuffer, debug), "eglMakeCurrent(debug)");
            print_debug_state(names[i]);
            check(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT),
                  "release(debug)");
            check(eglDestroyContext(dpy, debug), "eglDestroyContext(debug)");
        }
    }
    check(eglMakeCurrent(dpy, pbuffer, pbuffer, ctx), "eglMakeCurrent(first, after debug)");
    check(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT), "release");
    printf("released: current context none %d\n", eglGetCurrentContext() == EGL_NO_CONTEXT);
    check(eglDestroyContext(dpy, ctx2), "eglDestroyContext(second)");
    check(eglDestroyContext(dpy, ctx), "eglDestroyContext");
    check(eglDestroySurface(dpy, pbuffer), "eglDestroySurface");
    check(eglReleaseThread(), "eglReleaseThread");
    check(eglTerminate(dpy), "eglTerminate");
    printf("failures %d\n", failures);
    return failures != 0;
}
