/* Framebuffer objects with a double-buffered window: the window's back buffer drawn,
 * an object drawn into, the read binding moved to the object and back (the window's
 * own read buffer must come back with it), the object blitted into part of the back
 * buffer, read back and swapped.
 *
 * usage: fbo OUTDIR   writes OUTDIR/{blitted,blitted_read}.pam
 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

static const char *outdir;

int main(int argc, char **argv)
{
    const int w = 96, h = 72;
    Display *dpy;
    XVisualInfo *vi;
    Window win;
    GLXContext ctx;
    GLuint fbo, rb;
    GLint value = 0;
    int attribs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8,
                     GLX_BLUE_SIZE, 8, GLX_DEPTH_SIZE, 24, None};

    CHECK(argc == 2, "usage: fbo OUTDIR");
    outdir = argv[1];
    dpy = XOpenDisplay(NULL);
    CHECK(dpy != NULL, "XOpenDisplay");
    vi = glXChooseVisual(dpy, DefaultScreen(dpy), attribs);
    CHECK(vi != NULL, "glXChooseVisual");
    ctx = open_current_window(dpy, vi, w, h, &win);

    draw_scene(w, h, 15.0f);

    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w / 2, h / 2);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    CHECK(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE, "complete");
    glDisable(GL_DEPTH_TEST);
    glViewport(0, 0, w / 2, h / 2);
    glClearColor(0.9f, 0.3f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.1f, 0.2f, 0.9f);
    glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glGetIntegerv(GL_DRAW_BUFFER, &value);
    CHECK(value == GL_BACK, "window draw buffer 0x%x", value);

    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glGetIntegerv(GL_READ_BUFFER, &value);
    CHECK(value == GL_BACK, "window read buffer 0x%x after a read binding", value);

    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glBlitFramebuffer(0, 0, w / 2, h / 2, w / 4, h / 4, w / 4 + w / 2, h / 4 + h / 2,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    CHECK(glGetError() == GL_NO_ERROR, "GL error");
    write_read_pixels(image_path(outdir, "blitted_read"), w, h);
    glXSwapBuffers(dpy, win);
    glFinish();
    write_window(dpy, win, vi, image_path(outdir, "blitted"));

    glDeleteFramebuffers(1, &fbo);
    glDeleteRenderbuffers(1, &rb);
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XDestroyWindow(dpy, win);
    XFree(vi);
    XCloseDisplay(dpy);
    return 0;
}
