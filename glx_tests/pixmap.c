/* GLX pixmaps: the scene drawn into an X pixmap through a GLX 1.3 FBConfig with
 * GLX_PIXMAP_BIT (glXCreatePixmap, glXCreateNewContext) and through a GLX 1.2 visual
 * (glXCreateGLXPixmap, glXCreateContext), each finished with glFinish and glXWaitGL
 * and read back from the pixmap with XGetImage.
 *
 * usage: pixmap OUTDIR   writes OUTDIR/{pixmap,glx_pixmap}.pam
 */
#include "common.h"

/* The pixmap's contents (XGetImage) as a PAM, in the visual's channel masks. */
static void write_pixmap(Display *dpy, Pixmap pixmap, XVisualInfo *vi, int w, int h,
                         const char *path)
{
    XImage *img;
    unsigned char *out = malloc((size_t)w * h * 4);
    int x, y;
    XSync(dpy, False);
    img = XGetImage(dpy, pixmap, 0, 0, (unsigned)w, (unsigned)h, AllPlanes, ZPixmap);
    CHECK(img != NULL && out != NULL, "XGetImage of the pixmap");
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            unsigned long p = XGetPixel(img, x, y);
            unsigned char *o = out + ((size_t)y * w + x) * 4;
            o[0] = (unsigned char)((p & vi->red_mask) >> mask_shift(vi->red_mask));
            o[1] = (unsigned char)((p & vi->green_mask) >> mask_shift(vi->green_mask));
            o[2] = (unsigned char)((p & vi->blue_mask) >> mask_shift(vi->blue_mask));
            o[3] = 255;
        }
    write_pam(path, w, h, out);
    free(out);
    XDestroyImage(img);
}

int main(int argc, char **argv)
{
    const int w = 128, h = 96;
    Display *dpy;
    Window root;
    GLXFBConfig *configs, config;
    XVisualInfo *vi;
    Pixmap pixmap;
    GLXPixmap drawable;
    GLXContext ctx;
    int n = 0, k;
    int fb_attribs[] = {GLX_DRAWABLE_TYPE, GLX_PIXMAP_BIT, GLX_RENDER_TYPE, GLX_RGBA_BIT,
                        GLX_DOUBLEBUFFER, False, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8,
                        GLX_BLUE_SIZE, 8, GLX_DEPTH_SIZE, 24, None};
    int attribs[] = {GLX_RGBA, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
                     GLX_DEPTH_SIZE, 16, None};

    CHECK(argc == 2, "usage: pixmap OUTDIR");
    dpy = XOpenDisplay(NULL);
    CHECK(dpy != NULL, "XOpenDisplay");
    root = RootWindow(dpy, DefaultScreen(dpy));

    configs = glXChooseFBConfig(dpy, DefaultScreen(dpy), fb_attribs, &n);
    CHECK(configs != NULL && n > 0, "glXChooseFBConfig with GLX_PIXMAP_BIT");
    /* The first config of the screen's default depth with a visual (Mesa's first ones
     * have none: they are for pixmaps of other formats). */
    vi = NULL;
    for (k = 0; k < n && !vi; k++) {
        vi = glXGetVisualFromFBConfig(dpy, configs[k]);
        if (vi && vi->depth != DefaultDepth(dpy, DefaultScreen(dpy))) {
            XFree(vi);
            vi = NULL;
        }
    }
    CHECK(vi != NULL, "a pixmap config with a visual of the default depth");
    config = configs[k - 1];
    pixmap = XCreatePixmap(dpy, root, (unsigned)w, (unsigned)h, (unsigned)vi->depth);
    drawable = glXCreatePixmap(dpy, config, pixmap, NULL);
    CHECK(drawable != 0, "glXCreatePixmap");
    ctx = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, NULL, True);
    CHECK(ctx != NULL && glXMakeContextCurrent(dpy, drawable, drawable, ctx), "context");
    printf("GL_RENDERER: %s\n", (const char *)glGetString(GL_RENDERER));
    draw_scene(w, h, 20.0f);
    glFinish();
    glXWaitGL();
    write_pixmap(dpy, pixmap, vi, w, h, image_path(argv[1], "pixmap"));
    glXMakeContextCurrent(dpy, None, None, NULL);
    glXDestroyContext(dpy, ctx);
    glXDestroyPixmap(dpy, drawable);
    XFreePixmap(dpy, pixmap);
    XFree(vi);
    XFree(configs);

    vi = glXChooseVisual(dpy, DefaultScreen(dpy), attribs);
    CHECK(vi != NULL, "glXChooseVisual, single-buffered");
    pixmap = XCreatePixmap(dpy, root, (unsigned)w, (unsigned)h, (unsigned)vi->depth);
    drawable = glXCreateGLXPixmap(dpy, vi, pixmap);
    CHECK(drawable != 0, "glXCreateGLXPixmap");
    ctx = glXCreateContext(dpy, vi, NULL, True);
    CHECK(ctx != NULL && glXMakeCurrent(dpy, drawable, ctx), "context");
    draw_scene(w, h, -30.0f);
    glFinish();
    glXWaitGL();
    write_pixmap(dpy, pixmap, vi, w, h, image_path(argv[1], "glx_pixmap"));
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    glXDestroyGLXPixmap(dpy, drawable);
    XFreePixmap(dpy, pixmap);
    XFree(vi);
    XCloseDisplay(dpy);
    return 0;
}
