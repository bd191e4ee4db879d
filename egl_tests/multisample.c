/* 4-sample EGL configs (cc multisample.c -lEGL -lOpenGL -lX11): on the X11 platform a
 * window config with EGL_SAMPLES 4 on the default visual, its window drawn and shown
 * with eglSwapBuffers (`window`: the window's pixels by XGetImage) or read back with
 * glReadPixels (`read`); on the surfaceless platform a 4-sample RGBA8 pbuffer read back
 * with glReadPixels (`pbuffer_read`) and copied with glCopyTexImage2D (`pbuffer_copy`,
 * then glGetTexImage). The drawing: smooth triangles with the depth test, lines of
 * widths 1 and 3, points of sizes 1 and 5, a scissored clear.
 *
 * Usage: multisample window|read|pbuffer_read|pbuffer_copy OUT.pam
 * stdout: values both implementations must agree on (the config's and the context's
 * sample counts); stderr: the renderer. Exit status 0 when every call that should
 * succeed did. */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 96
#define H 72

#include "egl_check.h"

static void draw(void)
{
    glViewport(0, 0, W, H);
    glClearColor(0.1f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(5.3f, 4.1f, 0.5f);
    glColor3f(0, 1, 0); glVertex3f(60.7f, 12.4f, -0.5f);
    glColor3f(0, 0, 1); glVertex3f(30.2f, 66.9f, 0.0f);
    glColor3f(1, 1, 0); glVertex3f(20.5f, 50.5f, -0.8f);
    glColor3f(0, 1, 1); glVertex3f(90.1f, 40.3f, 0.8f);
    glColor3f(1, 0, 1); glVertex3f(50.4f, 2.2f, 0.2f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    glLineWidth(1.0f);
    glBegin(GL_LINES);
    glColor3f(1, 1, 1); glVertex2f(2.5f, 70.0f);
    glColor3f(0.5f, 0.2f, 0.9f); glVertex2f(93.0f, 55.3f);
    glEnd();
    glLineWidth(3.0f);
    glBegin(GL_LINES);
    glColor3f(0.9f, 0.8f, 0.1f); glVertex2f(70.2f, 3.0f);
    glColor3f(0.1f, 0.8f, 0.9f); glVertex2f(82.7f, 68.5f);
    glEnd();
    glPointSize(1.0f);
    glBegin(GL_POINTS);
    glColor3f(1, 1, 1); glVertex2f(10.3f, 60.6f);
    glEnd();
    glPointSize(5.0f);
    glBegin(GL_POINTS);
    glColor3f(0.2f, 1.0f, 0.3f); glVertex2f(15.6f, 40.2f);
    glEnd();
    glEnable(GL_SCISSOR_TEST);
    glScissor(84, 4, 8, 6);
    glClearColor(0.8f, 0.1f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
}

static void write_pam(const char *path, const unsigned char *top_first)
{
    FILE *f = fopen(path, "wb");
    check(f != NULL, "open the output");
    if (!f)
        return;
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", W, H);
    fwrite(top_first, 4, (size_t)W * H, f);
    fclose(f);
}

/* Bottom-first RGBA (glReadPixels, glGetTexImage) written top row first, alpha 255. */
static void write_gl_pixels(const char *path, const unsigned char *pixels)
{
    static unsigned char out[W * H * 4];
    for (int y = 0; y < H; y++)
        memcpy(out + (size_t)y * W * 4, pixels + (size_t)(H - 1 - y) * W * 4, (size_t)W * 4);
    for (int i = 0; i < W * H; i++)
        out[i * 4 + 3] = 255;
    write_pam(path, out);
}

static void print_samples(EGLDisplay dpy, EGLConfig config)
{
    EGLint buffers = -1, samples = -1;
    GLint gl_buffers = -1, gl_samples = -1;
    eglGetConfigAttrib(dpy, config, EGL_SAMPLE_BUFFERS, &buffers);
    eglGetConfigAttrib(dpy, config, EGL_SAMPLES, &samples);
    glGetIntegerv(GL_SAMPLE_BUFFERS, &gl_buffers);
    glGetIntegerv(GL_SAMPLES, &gl_samples);
    printf("config: EGL_SAMPLE_BUFFERS %d, EGL_SAMPLES %d; context: GL_SAMPLE_BUFFERS %d, "
           "GL_SAMPLES %d, GL_MULTISAMPLE %d\n",
           buffers, samples, gl_buffers, gl_samples, (int)glIsEnabled(GL_MULTISAMPLE));
}

/* The first config of `attribs` with 4 samples and no alpha (window) or alpha 8 (pbuffer)
 * and, when vid is not 0, that visual. */
static EGLConfig pick(EGLDisplay dpy, const EGLint *attribs, EGLint alpha, EGLint vid)
{
    EGLConfig configs[256];
    EGLint n = 0;
    check(eglChooseConfig(dpy, attribs, configs, 256, &n) && n > 0, "eglChooseConfig");
    for (EGLint i = 0; i < n; i++) {
        EGLint v = 0, samples = -1, a = -1, r = -1;
        eglGetConfigAttrib(dpy, configs[i], EGL_NATIVE_VISUAL_ID, &v);
        eglGetConfigAttrib(dpy, configs[i], EGL_SAMPLES, &samples);
        eglGetConfigAttrib(dpy, configs[i], EGL_ALPHA_SIZE, &a);
        eglGetConfigAttrib(dpy, configs[i], EGL_RED_SIZE, &r);
        if ((vid == 0 || v == vid) && samples == 4 && a == alpha && r == 8)
            return configs[i];
    }
    return NULL;
}

/* A desktop GL context of `config` made current on `surface`, the sample counts printed
 * and the drawing drawn. */
static EGLContext draw_on(EGLDisplay dpy, EGLConfig config, EGLSurface surface)
{
    check(surface != EGL_NO_SURFACE, "surface");
    check(eglBindAPI(EGL_OPENGL_API), "eglBindAPI");
    EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, NULL);
    check(ctx != EGL_NO_CONTEXT && eglMakeCurrent(dpy, surface, surface, ctx), "current");
    fprintf(stderr, "GL_RENDERER: %s\n", (const char *)glGetString(GL_RENDERER));
    print_samples(dpy, config);
    draw();
    return ctx;
}

static void tear_down(EGLDisplay dpy, EGLContext ctx, EGLSurface surface)
{
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(dpy, ctx);
    eglDestroySurface(dpy, surface);
    eglTerminate(dpy);
}

static int window(const char *mode, const char *out)
{
    Display *x = XOpenDisplay(NULL);
    static unsigned char pixels[W * H * 4];
    if (!x) {
        fprintf(stderr, "no X display\n");
        return 2;
    }
    EGLDisplay dpy = eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, x, NULL);
    check(eglInitialize(dpy, NULL, NULL), "eglInitialize");
    Visual *visual = DefaultVisual(x, DefaultScreen(x));
    const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_WINDOW_BIT, EGL_RENDERABLE_TYPE,
                              EGL_OPENGL_BIT, EGL_DEPTH_SIZE, 24, EGL_SAMPLE_BUFFERS, 1,
                              EGL_SAMPLES, 4, EGL_NONE};
    EGLConfig config = pick(dpy, attribs, 0, (EGLint)XVisualIDFromVisual(visual));
    check(config != NULL, "a 4-sample window config on the default visual");
    if (!config)
        return 1;
    Window root = RootWindow(x, DefaultScreen(x));
    XSetWindowAttributes wa;
    memset(&wa, 0, sizeof wa);
    wa.colormap = XCreateColormap(x, root, visual, AllocNone);
    wa.event_mask = StructureNotifyMask;
    Window win = XCreateWindow(x, root, 0, 0, W, H, 0, DefaultDepth(x, DefaultScreen(x)),
                               InputOutput, visual, CWColormap | CWEventMask, &wa);
    XEvent event;
    XMapWindow(x, win);
    do
        XWindowEvent(x, win, StructureNotifyMask, &event);
    while (event.type != MapNotify);
    EGLSurface surface = eglCreatePlatformWindowSurface(dpy, config, &win, NULL);
    EGLContext ctx = draw_on(dpy, config, surface);
    if (strcmp(mode, "read") == 0) {
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
        check(glGetError() == GL_NO_ERROR, "glReadPixels");
        write_gl_pixels(out, pixels);
    } else {
        check(eglSwapBuffers(dpy, surface), "eglSwapBuffers");
        glFinish();
        XSync(x, False);
        XImage *image = XGetImage(x, win, 0, 0, W, H, AllPlanes, ZPixmap);
        check(image != NULL, "XGetImage");
        if (!image)
            return 1;
        for (int y = 0; y < H; y++)
            for (int i = 0; i < W; i++) {
                unsigned long p = XGetPixel(image, i, y);
                unsigned char *o = pixels + ((size_t)y * W + i) * 4;
                o[0] = (unsigned char)((p & image->red_mask) >> 16);
                o[1] = (unsigned char)((p & image->green_mask) >> 8);
                o[2] = (unsigned char)(p & image->blue_mask);
                o[3] = 255;
            }
        XDestroyImage(image);
        write_pam(out, pixels);
    }
    tear_down(dpy, ctx, surface);
    XDestroyWindow(x, win);
    XCloseDisplay(x);
    return failures != 0;
}

static int pbuffer(const char *mode, const char *out)
{
    static unsigned char pixels[W * H * 4];
    EGLDisplay dpy = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                                           NULL);
    check(eglInitialize(dpy, NULL, NULL), "eglInitialize");
    const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                              EGL_OPENGL_BIT, EGL_DEPTH_SIZE, 24, EGL_SAMPLES, 4, EGL_NONE};
    EGLConfig config = pick(dpy, attribs, 8, 0);
    check(config != NULL, "a 4-sample RGBA8 pbuffer config");
    if (!config)
        return 1;
    const EGLint size[] = {EGL_WIDTH, W, EGL_HEIGHT, H, EGL_NONE};
    EGLSurface surface = eglCreatePbufferSurface(dpy, config, size);
    EGLContext ctx = draw_on(dpy, config, surface);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    if (strcmp(mode, "pbuffer_read") == 0) {
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
        check(glGetError() == GL_NO_ERROR, "glReadPixels");
    } else {
        GLuint tex;
        glGenTextures(1, &tex);
        glBindTexture(GL_TEXTURE_2D, tex);
        glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, W, H, 0);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
        check(glGetError() == GL_NO_ERROR, "glCopyTexImage2D");
        glDeleteTextures(1, &tex);
    }
    write_gl_pixels(out, pixels);
    tear_down(dpy, ctx, surface);
    return failures != 0;
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: multisample window|read|pbuffer_read|pbuffer_copy OUT.pam\n");
        return 2;
    }
    setvbuf(stdout, NULL, _IONBF, 0);
    if (strncmp(argv[1], "pbuffer", 7) == 0)
        return pbuffer(argv[1], argv[2]);
    return window(argv[1], argv[2]);
}
