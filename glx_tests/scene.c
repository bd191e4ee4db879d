/* Two windows drawn with depth-tested smooth-shaded triangles and swapped: one set up the
 * GLX 1.2 way (glXChooseVisual + glXCreateContext + glXMakeCurrent), one the GLX 1.3 way
 * (glXChooseFBConfig + glXCreateWindow + glXCreateNewContext + glXMakeContextCurrent).
 * The second window is then resized and drawn again at its new size.
 *
 * usage: scene OUTDIR   writes OUTDIR/{visual,visual_read,fbconfig,fbconfig_read,resized,
 *                       resized_read}.pam
 */
#include "common.h"

static const char *outdir;

int main(int argc, char **argv)
{
    Display *dpy;
    XVisualInfo *vi;
    Window win1, win2;
    GLXContext ctx1, ctx2;
    GLXFBConfig *configs;
    GLXWindow glxwin;
    int n = 0, value = 0;
    unsigned int width = 0, height = 0;
    int visual_attribs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8,
                            GLX_BLUE_SIZE, 8, GLX_DEPTH_SIZE, 24, None};
    int fb_attribs[] = {GLX_X_RENDERABLE, True, GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT,
                        GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8,
                        GLX_BLUE_SIZE, 8, GLX_DEPTH_SIZE, 24, GLX_DOUBLEBUFFER, True, None};

    CHECK(argc == 2, "usage: scene OUTDIR");
    outdir = argv[1];
    dpy = XOpenDisplay(NULL);
    CHECK(dpy != NULL, "XOpenDisplay");
    CHECK(glXQueryExtension(dpy, NULL, NULL), "GLX");

    /* GLX 1.2 */
    vi = glXChooseVisual(dpy, DefaultScreen(dpy), visual_attribs);
    CHECK(vi != NULL, "glXChooseVisual");
    CHECK(glXGetConfig(dpy, vi, GLX_DOUBLEBUFFER, &value) == 0 && value, "double-buffered");
    CHECK(glXGetConfig(dpy, vi, GLX_DEPTH_SIZE, &value) == 0 && value >= 24, "depth %d", value);
    win1 = open_window(dpy, vi, 0, 0, 160, 120);
    ctx1 = glXCreateContext(dpy, vi, NULL, True);
    CHECK(ctx1 != NULL, "glXCreateContext");
    CHECK(glXMakeCurrent(dpy, win1, ctx1), "glXMakeCurrent");
    CHECK(glXGetCurrentContext() == ctx1 && glXGetCurrentDrawable() == win1 &&
          glXGetCurrentDisplay() == dpy, "current");
    draw_scene(160, 120, 0.0f);
    write_read_pixels(image_path(outdir, "visual_read"), 160, 120);
    glXSwapBuffers(dpy, win1);
    write_window(dpy, win1, vi, image_path(outdir, "visual"));
    XFree(vi);

    /* GLX 1.3 */
    configs = glXChooseFBConfig(dpy, DefaultScreen(dpy), fb_attribs, &n);
    CHECK(configs != NULL && n > 0, "glXChooseFBConfig");
    vi = glXGetVisualFromFBConfig(dpy, configs[0]);
    CHECK(vi != NULL, "glXGetVisualFromFBConfig");
    CHECK(glXGetFBConfigAttrib(dpy, configs[0], GLX_VISUAL_ID, &value) == 0 &&
          (VisualID)value == vi->visualid, "GLX_VISUAL_ID");
    win2 = open_window(dpy, vi, 200, 0, 200, 100);
    glxwin = glXCreateWindow(dpy, configs[0], win2, NULL);
    CHECK(glxwin != 0, "glXCreateWindow");
    ctx2 = glXCreateNewContext(dpy, configs[0], GLX_RGBA_TYPE, NULL, True);
    CHECK(ctx2 != NULL, "glXCreateNewContext");
    CHECK(glXMakeContextCurrent(dpy, glxwin, glxwin, ctx2), "glXMakeContextCurrent");
    CHECK(glXGetCurrentReadDrawable() == glxwin, "read drawable");
    glXQueryDrawable(dpy, glxwin, GLX_WIDTH, &width);
    glXQueryDrawable(dpy, glxwin, GLX_HEIGHT, &height);
    CHECK(width == 200 && height == 100, "glXQueryDrawable %ux%u", width, height);
    draw_scene(200, 100, 20.0f);
    write_read_pixels(image_path(outdir, "fbconfig_read"), 200, 100);
    glXSwapBuffers(dpy, glxwin);
    write_window(dpy, win2, vi, image_path(outdir, "fbconfig"));

    /* Resize: glViewport (the first call of draw_scene) picks up the new size, as Mesa's
     * drivers do, so the first frame after the resize is drawn at the new size. */
    XResizeWindow(dpy, win2, 240, 180);
    wait_configure(dpy, win2, 240, 180);
    draw_scene(240, 180, 40.0f);
    write_read_pixels(image_path(outdir, "resized_read"), 240, 180);
    glXSwapBuffers(dpy, glxwin);
    write_window(dpy, win2, vi, image_path(outdir, "resized"));

    glXMakeContextCurrent(dpy, None, None, NULL);
    glXDestroyWindow(dpy, glxwin);
    glXDestroyContext(dpy, ctx2);
    glXDestroyContext(dpy, ctx1);
    XFree(vi);
    XFree(configs);
    XDestroyWindow(dpy, win1);
    XDestroyWindow(dpy, win2);
    XCloseDisplay(dpy);
    return 0;
}
