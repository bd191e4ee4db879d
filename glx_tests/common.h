/* Shared helpers of the GLX test programs (tests/glx.rs builds and runs them): opening
 * a window for a visual, a small depth-tested scene of smooth-shaded triangles, and
 * writing images as binary PAM (RGBA, top row first). */
#ifndef GLX_TESTS_COMMON_H
#define GLX_TESTS_COMMON_H

#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CHECK(cond, ...)                                                             \
    do {                                                                             \
        if (!(cond)) {                                                               \
            fprintf(stderr, "FAILED %s:%d: %s: ", __FILE__, __LINE__, #cond);        \
            fprintf(stderr, __VA_ARGS__);                                            \
            fprintf(stderr, "\n");                                                   \
            exit(1);                                                                 \
        }                                                                            \
    } while (0)

/* A mapped top-level window of the visual at (x, y), waited for until it is viewable. */
static inline Window open_window(Display *dpy, XVisualInfo *vi, int x, int y, int w, int h)
{
    XSetWindowAttributes attr;
    Window root = RootWindow(dpy, vi->screen);
    XEvent ev;
    Window win;
    memset(&attr, 0, sizeof attr);
    attr.colormap = XCreateColormap(dpy, root, vi->visual, AllocNone);
    attr.border_pixel = 0;
    attr.background_pixel = 0;
    attr.event_mask = StructureNotifyMask | ExposureMask;
    attr.override_redirect = True;
    win = XCreateWindow(dpy, root, x, y, (unsigned)w, (unsigned)h, 0, vi->depth, InputOutput,
                        vi->visual, CWColormap | CWBorderPixel | CWBackPixel | CWEventMask |
                        CWOverrideRedirect, &attr);
    XMapWindow(dpy, win);
    do {
        XNextEvent(dpy, &ev);
    } while (ev.type != MapNotify || ev.xmap.window != win);
    return win;
}

/* open_window at (0, 0) with a direct context of the visual made current on it. */
static inline GLXContext open_current_window(Display *dpy, XVisualInfo *vi, int w, int h,
                                             Window *win)
{
    GLXContext ctx;
    *win = open_window(dpy, vi, 0, 0, w, h);
    ctx = glXCreateContext(dpy, vi, NULL, True);
    CHECK(ctx != NULL && glXMakeCurrent(dpy, *win, ctx), "context");
    return ctx;
}

/* Three overlapping smooth-shaded triangles at different depths, and a quad that
 * pierces them, so the depth test decides visible pixels. */
static inline void draw_scene(int width, int height, float spin)
{
    glViewport(0, 0, width, height);
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0 * width / height, 1.0 * width / height, -1.0, 1.0, 2.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(spin, 0.0f, 0.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-1.5f, -1.0f, 0.0f);
    glColor3f(0, 1, 0); glVertex3f(1.0f, -1.2f, -0.5f);
    glColor3f(0, 0, 1); glVertex3f(0.0f, 1.3f, 0.5f);

    glColor3f(1, 1, 0); glVertex3f(-1.2f, 0.8f, -1.0f);
    glColor3f(0, 1, 1); glVertex3f(1.4f, 0.6f, 0.8f);
    glColor3f(1, 0, 1); glVertex3f(0.2f, -1.4f, 0.2f);
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(1, 1, 1); glVertex3f(-0.6f, -0.6f, -0.3f);
    glColor3f(0.5f, 0.5f, 0.5f); glVertex3f(0.6f, -0.6f, 0.3f);
    glColor3f(0.2f, 0.8f, 0.4f); glVertex3f(0.6f, 0.6f, 0.3f);
    glColor3f(0.9f, 0.3f, 0.1f); glVertex3f(-0.6f, 0.6f, -0.3f);
    glEnd();
}

/* OUTDIR/NAME.pam, for the programs that write their images into OUTDIR (their argv[1]). */
static inline const char *image_path(const char *outdir, const char *name)
{
    static char path[4096];
    snprintf(path, sizeof path, "%s/%s.pam", outdir, name);
    return path;
}

static inline void write_pam(const char *path, int w, int h, const unsigned char *rgba_top_first)
{
    FILE *f = fopen(path, "wb");
    CHECK(f != NULL, "cannot write %s", path);
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", w, h);
    fwrite(rgba_top_first, 4, (size_t)w * (size_t)h, f);
    fclose(f);
}

/* glReadPixels of the whole buffer, written top row first. */
static inline void write_read_pixels(const char *path, int w, int h)
{
    unsigned char *pixels = malloc((size_t)w * h * 4), *flipped = malloc((size_t)w * h * 4);
    int y;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    CHECK(glGetError() == GL_NO_ERROR, "glReadPixels");
    for (y = 0; y < h; y++)
        memcpy(flipped + (size_t)y * w * 4, pixels + (size_t)(h - 1 - y) * w * 4, (size_t)w * 4);
    write_pam(path, w, h, flipped);
    free(pixels);
    free(flipped);
}

static inline int mask_shift(unsigned long m)
{
    int s = 0;
    if (!m) return 0;
    while (!(m & 1)) { m >>= 1; s++; }
    return s;
}

/* The window's contents as the X server has them (XGetImage), alpha set to 255. Prints
 * "GL_RENDERER: ..." of the current context first (which implementation drew it: the
 * glvnd test checks that libglvnd chose softgl). */
static inline void write_window(Display *dpy, Window win, XVisualInfo *vi, const char *path)
{
    XWindowAttributes wa;
    XImage *img;
    unsigned char *out;
    int x, y;
    const GLubyte *renderer = glGetString(GL_RENDERER);
    if (renderer) {
        printf("GL_RENDERER: %s\n", (const char *)renderer);
        fflush(stdout);
    }
    XSync(dpy, False);
    XGetWindowAttributes(dpy, win, &wa);
    img = XGetImage(dpy, win, 0, 0, (unsigned)wa.width, (unsigned)wa.height, AllPlanes, ZPixmap);
    CHECK(img != NULL, "XGetImage");
    out = malloc((size_t)wa.width * wa.height * 4);
    for (y = 0; y < wa.height; y++)
        for (x = 0; x < wa.width; x++) {
            unsigned long p = XGetPixel(img, x, y);
            unsigned char *o = out + ((size_t)y * wa.width + x) * 4;
            o[0] = (unsigned char)((p & vi->red_mask) >> mask_shift(vi->red_mask));
            o[1] = (unsigned char)((p & vi->green_mask) >> mask_shift(vi->green_mask));
            o[2] = (unsigned char)((p & vi->blue_mask) >> mask_shift(vi->blue_mask));
            o[3] = 255;
        }
    write_pam(path, wa.width, wa.height, out);
    free(out);
    XDestroyImage(img);
}

/* For GLUT programs: the current drawable's contents (found through glXGetCurrentDisplay
 * and glXGetCurrentDrawable), written with write_window. */
static inline void write_current_window(const char *path)
{
    Display *dpy = glXGetCurrentDisplay();
    Window win = (Window)glXGetCurrentDrawable();
    XWindowAttributes wa;
    XVisualInfo template, *vi;
    int n;
    CHECK(dpy != NULL && win != 0, "current display and drawable");
    XGetWindowAttributes(dpy, win, &wa);
    template.visualid = XVisualIDFromVisual(wa.visual);
    vi = XGetVisualInfo(dpy, VisualIDMask, &template, &n);
    CHECK(vi != NULL, "visual");
    write_window(dpy, win, vi, path);
    XFree(vi);
}

static inline void wait_configure(Display *dpy, Window win, int w, int h)
{
    XEvent ev;
    do {
        XNextEvent(dpy, &ev);
    } while (!(ev.type == ConfigureNotify && ev.xconfigure.window == win &&
               ev.xconfigure.width == w && ev.xconfigure.height == h));
}

#ifdef FREEGLUT
/* Where the GLUT programs write their captured window (argv[1]). */
static const char *out_path;

/* The main of a GLUT program: one window of w x h at (600, 0) whose display callback
 * draws, captures the window to out_path and exits. */
static inline int glut_main(int argc, char **argv, const char *title, unsigned int mode, int w,
                            int h, void (*display)(void))
{
    CHECK(argc == 2, "usage: PROGRAM OUT.pam");
    out_path = argv[1];
    argc = 1;
    glutInit(&argc, argv);
    glutInitDisplayMode(mode);
    glutInitWindowSize(w, h);
    glutInitWindowPosition(600, 0);
    glutCreateWindow(title);
    glutDisplayFunc(display);
    glutMainLoop();
    return 1;
}
#endif

#endif
