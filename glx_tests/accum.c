/* An accumulation buffer in a window: a GLX 1.2 visual and a GLX 1.3 FBConfig asked
 * for one (GLX_ACCUM_*_SIZE), its bits checked through glXGetConfig, glXGetFBConfigAttrib
 * and glGetIntegerv(GL_ACCUM_*_BITS); a frame loaded into it, the colour buffer
 * cleared, the frame returned, read back and swapped.
 *
 * usage: accum OUTDIR   writes OUTDIR/{returned,returned_read}.pam
 */
#include "common.h"

static const char *outdir;

int main(int argc, char **argv)
{
    const int w = 128, h = 96;
    Display *dpy;
    XVisualInfo *vi;
    Window win;
    GLXContext ctx;
    GLXFBConfig *configs;
    int n = 0, value = 0, k;
    GLint bits[4];
    int attribs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8,
                     GLX_BLUE_SIZE, 8, GLX_DEPTH_SIZE, 16, GLX_ACCUM_RED_SIZE, 16,
                     GLX_ACCUM_GREEN_SIZE, 16, GLX_ACCUM_BLUE_SIZE, 16, None};
    int fb_attribs[] = {GLX_ACCUM_RED_SIZE, 1, GLX_DOUBLEBUFFER, True, None};

    CHECK(argc == 2, "usage: accum OUTDIR");
    outdir = argv[1];
    dpy = XOpenDisplay(NULL);
    CHECK(dpy != NULL, "XOpenDisplay");

    configs = glXChooseFBConfig(dpy, DefaultScreen(dpy), fb_attribs, &n);
    CHECK(configs != NULL && n > 0, "glXChooseFBConfig with an accumulation buffer");
    for (k = 0; k < n; k++) {
        glXGetFBConfigAttrib(dpy, configs[k], GLX_ACCUM_RED_SIZE, &value);
        CHECK(value >= 1, "config %d of %d has accum red %d", k, n, value);
    }
    XFree(configs);

    vi = glXChooseVisual(dpy, DefaultScreen(dpy), attribs);
    CHECK(vi != NULL, "glXChooseVisual with an accumulation buffer");
    glXGetConfig(dpy, vi, GLX_ACCUM_ALPHA_SIZE, &value);
    CHECK(value == 0 || value == 16, "visual accum alpha %d", value);
    glXGetConfig(dpy, vi, GLX_ACCUM_RED_SIZE, &value);
    CHECK(value == 16, "visual accum red %d", value);
    ctx = open_current_window(dpy, vi, w, h, &win);
    glGetIntegerv(GL_ACCUM_RED_BITS, &bits[0]);
    glGetIntegerv(GL_ACCUM_GREEN_BITS, &bits[1]);
    glGetIntegerv(GL_ACCUM_BLUE_BITS, &bits[2]);
    CHECK(bits[0] == 16 && bits[1] == 16 && bits[2] == 16, "GL_ACCUM_*_BITS %d %d %d",
          bits[0], bits[1], bits[2]);

    /* One frame loaded into the accumulation buffer, the colour buffer cleared, the
     * frame returned. Only GL_LOAD and GL_RETURN at 1.0 are compared: on a GLX window
     * Mesa 22.3's llvmpipe gives values no arithmetic explains for the other operations
     * (0.102 times 1.5 returns 0.129; adding -0.05 returns 0, adding 0.05 back 0.129
     * again; four frames accumulated at 0.25 differ from their sum), where its OSMesa
     * gives what the spec says, as softgl does for both; the C scene accum_ops compares
     * every operation there. */
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    draw_scene(w, h, 20.0f);
    glAccum(GL_LOAD, 1.0f);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glAccum(GL_RETURN, 1.0f);
    write_read_pixels(image_path(outdir, "returned_read"), w, h);
    CHECK(glGetError() == GL_NO_ERROR, "GL error");
    glXSwapBuffers(dpy, win);
    glFinish();
    write_window(dpy, win, vi, image_path(outdir, "returned"));

    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XDestroyWindow(dpy, win);
    XFree(vi);
    XCloseDisplay(dpy);
    return 0;
}
