/* A 4-sample window (glXChooseFBConfig with GLX_SAMPLE_BUFFERS 1, GLX_SAMPLES 4, as
 * piglit's samples=4 asks): the config's and the context's sample counts, then smooth
 * triangles with the depth test, lines of widths 1 and 3 at several slopes, points of
 * sizes 1, 4 and 6.5, a glDrawPixels image, glCopyPixels of parts of the frame (one
 * zoomed) and a scissored clear, drawn into the back buffer and read back every way a window is read:
 * glReadPixels, glCopyTexImage2D (then glGetTexImage), glBlitFramebuffer into a
 * single-sample framebuffer object, and the window after glXSwapBuffers.
 *
 * usage: multisample OUTDIR   writes OUTDIR/{ms_window,ms_read,ms_copytex,ms_blit}.pam
 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

static const char *outdir;

/* A w x h RGBA image read from the current read framebuffer or texture, written top row
 * first. */
static void write_bottom_first(const char *name, int w, int h, const unsigned char *pixels)
{
    unsigned char *flipped = malloc((size_t)w * h * 4);
    int y;
    for (y = 0; y < h; y++)
        memcpy(flipped + (size_t)y * w * 4, pixels + (size_t)(h - 1 - y) * w * 4, (size_t)w * 4);
    write_pam(image_path(outdir, name), w, h, flipped);
    free(flipped);
}

static void draw_lines_and_points(void)
{
    static const float widths[2] = {1.0f, 3.0f};
    int i, k;
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 96, 0, 72, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (k = 0; k < 2; k++) {
        glLineWidth(widths[k]);
        glBegin(GL_LINES);
        for (i = 0; i < 5; i++) {
            float x = 4.0f + 9.0f * i + 46.0f * k;
            glColor3f(1.0f, 0.2f * i, 0.0f);
            glVertex2f(x, 40.0f);
            glColor3f(0.0f, 0.5f, 1.0f);
            glVertex2f(x + 2.0f * i + 0.3f, 68.0f - 3.0f * i);
        }
        glColor3f(0.9f, 0.9f, 0.2f);
        glVertex2f(2.5f + 46.0f * k, 37.2f);
        glVertex2f(44.0f + 46.0f * k, 31.7f);
        glEnd();
    }
    glPointSize(1.0f);
    glBegin(GL_POINTS);
    glColor3f(1, 1, 1);
    glVertex2f(10.3f, 20.6f);
    glVertex2f(12.5f, 20.5f);
    glEnd();
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    glColor3f(0.2f, 1.0f, 0.3f);
    glVertex2f(20.0f, 20.0f);
    glVertex2f(27.3f, 22.8f);
    glEnd();
    glPointSize(6.5f);
    glBegin(GL_POINTS);
    glColor3f(1.0f, 0.4f, 0.8f);
    glVertex2f(38.2f, 18.7f);
    glEnd();
}

static void draw_pixels_copy_and_clear(void)
{
    unsigned char image[12 * 10 * 4];
    int x, y;
    for (y = 0; y < 10; y++)
        for (x = 0; x < 12; x++) {
            unsigned char *p = image + (y * 12 + x) * 4;
            p[0] = (unsigned char)(x * 21);
            p[1] = (unsigned char)(y * 25);
            p[2] = 200;
            p[3] = 255;
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2i(50, 4);
    glDrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glRasterPos2i(66, 2);
    glCopyPixels(20, 30, 24, 20, GL_COLOR);
    /* Zoomed: drawn as an image of the read buffer (resolved), not blitted. */
    glPixelZoom(2.0f, 2.0f);
    glRasterPos2i(2, 2);
    glCopyPixels(4, 38, 8, 6, GL_COLOR);
    glPixelZoom(1.0f, 1.0f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(84, 4, 8, 6);
    glClearColor(0.8f, 0.1f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
}

int main(int argc, char **argv)
{
    const int w = 96, h = 72;
    Display *dpy;
    GLXFBConfig *configs;
    XVisualInfo *vi;
    Window win;
    GLXContext ctx;
    GLuint tex, fbo, rb;
    GLint samples = -1, buffers = -1, n = 0;
    unsigned char *pixels = malloc((size_t)w * h * 4);
    int attribs[] = {GLX_X_RENDERABLE, True, GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT,
                     GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_DOUBLEBUFFER, True,
                     GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
                     GLX_DEPTH_SIZE, 24, GLX_STENCIL_SIZE, 8,
                     GLX_SAMPLE_BUFFERS, 1, GLX_SAMPLES, 4, None};

    CHECK(argc == 2, "usage: multisample OUTDIR");
    outdir = argv[1];
    dpy = XOpenDisplay(NULL);
    CHECK(dpy != NULL, "XOpenDisplay");
    configs = glXChooseFBConfig(dpy, DefaultScreen(dpy), attribs, &n);
    CHECK(configs != NULL && n > 0, "no 4-sample FBConfig");
    glXGetFBConfigAttrib(dpy, configs[0], GLX_SAMPLE_BUFFERS, &buffers);
    glXGetFBConfigAttrib(dpy, configs[0], GLX_SAMPLES, &samples);
    CHECK(buffers == 1 && samples == 4, "config: %d sample buffers, %d samples", buffers,
          samples);
    vi = glXGetVisualFromFBConfig(dpy, configs[0]);
    CHECK(vi != NULL, "visual of the config");
    win = open_window(dpy, vi, 0, 0, w, h);
    ctx = glXCreateNewContext(dpy, configs[0], GLX_RGBA_TYPE, NULL, True);
    CHECK(ctx != NULL && glXMakeCurrent(dpy, win, ctx), "context");
    glGetIntegerv(GL_SAMPLE_BUFFERS, &buffers);
    glGetIntegerv(GL_SAMPLES, &samples);
    CHECK(buffers == 1 && samples == 4, "context: GL_SAMPLE_BUFFERS %d, GL_SAMPLES %d", buffers,
          samples);
    CHECK(glIsEnabled(GL_MULTISAMPLE), "GL_MULTISAMPLE starts enabled");

    draw_scene(w, h, 15.0f);
    draw_lines_and_points();
    draw_pixels_copy_and_clear();
    CHECK(glGetError() == GL_NO_ERROR, "GL error while drawing");

    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    CHECK(glGetError() == GL_NO_ERROR, "glReadPixels of a multisample window");
    write_bottom_first("ms_read", w, h, pixels);

    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, w, h, 0);
    CHECK(glGetError() == GL_NO_ERROR, "glCopyTexImage2D from a multisample window");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    write_bottom_first("ms_copytex", w, h, pixels);

    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    CHECK(glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE, "complete");
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    CHECK(glGetError() == GL_NO_ERROR, "glBlitFramebuffer from a multisample window");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    write_bottom_first("ms_blit", w, h, pixels);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);

    glXSwapBuffers(dpy, win);
    glFinish();
    write_window(dpy, win, vi, image_path(outdir, "ms_window"));
    CHECK(glGetError() == GL_NO_ERROR, "GL error");

    glDeleteFramebuffers(1, &fbo);
    glDeleteRenderbuffers(1, &rb);
    glDeleteTextures(1, &tex);
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XDestroyWindow(dpy, win);
    XFree(vi);
    XFree(configs);
    XCloseDisplay(dpy);
    free(pixels);
    return 0;
}
