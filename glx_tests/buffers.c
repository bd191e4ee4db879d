/* Front and back buffers of a double-buffered window: the back buffer cleared and drawn,
 * the front buffer drawn through glDrawBuffer(GL_FRONT) and shown by glFlush, a
 * depth-tested quad, a bitmap, an image and a copy drawn into both through
 * GL_FRONT_AND_BACK, each buffer read back
 * through glReadBuffer, then a swap.
 *
 * usage: buffers OUTDIR   writes OUTDIR/{back,front,front_window,both_back,both_front,
 *                         swapped_window}.pam
 */
#include "common.h"

static const char *outdir;

static void triangle(float r, float g, float b, float z)
{
    glBegin(GL_TRIANGLES);
    glColor3f(r, g, b);
    glVertex3f(-0.8f, -0.7f, z);
    glColor3f(b, r, g);
    glVertex3f(0.7f, -0.5f, z);
    glColor3f(g, b, r);
    glVertex3f(-0.1f, 0.8f, z);
    glEnd();
}

int main(int argc, char **argv)
{
    const int w = 120, h = 90;
    Display *dpy;
    XVisualInfo *vi;
    Window win;
    GLXContext ctx;
    GLint value = 0;
    int attribs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8,
                     GLX_BLUE_SIZE, 8, GLX_DEPTH_SIZE, 24, None};

    CHECK(argc == 2, "usage: buffers OUTDIR");
    outdir = argv[1];
    dpy = XOpenDisplay(NULL);
    CHECK(dpy != NULL, "XOpenDisplay");
    vi = glXChooseVisual(dpy, DefaultScreen(dpy), attribs);
    CHECK(vi != NULL, "glXChooseVisual");
    ctx = open_current_window(dpy, vi, w, h, &win);
    glGetIntegerv(GL_DRAW_BUFFER, &value);
    CHECK(value == GL_BACK, "default draw buffer 0x%x", value);
    glGetIntegerv(GL_READ_BUFFER, &value);
    CHECK(value == GL_BACK, "default read buffer 0x%x", value);

    glViewport(0, 0, w, h);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.6f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    triangle(1.0f, 0.5f, 0.0f, 0.2f);

    glDrawBuffer(GL_FRONT);
    glClearColor(0.1f, 0.5f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glRotatef(180.0f, 0.0f, 0.0f, 1.0f);
    triangle(0.0f, 0.3f, 1.0f, -0.2f);
    glLoadIdentity();
    glFlush();
    write_window(dpy, win, vi, image_path(outdir, "front_window"));

    glReadBuffer(GL_BACK);
    write_read_pixels(image_path(outdir, "back"), w, h);
    glReadBuffer(GL_FRONT);
    write_read_pixels(image_path(outdir, "front"), w, h);

    /* One depth-tested quad into both buffers: the depth buffer holds the back buffer's
     * triangle (z 0.2; the front triangle was drawn after it at -0.2, depth-tested too). */
    glDrawBuffer(GL_FRONT_AND_BACK);
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.9f, 0.2f);
    glVertex3f(-0.5f, -0.5f, 0.0f);
    glVertex3f(0.6f, -0.5f, 0.0f);
    glColor3f(0.2f, 0.9f, 0.9f);
    glVertex3f(0.6f, 0.4f, 0.0f);
    glVertex3f(-0.5f, 0.4f, 0.0f);
    glEnd();
    /* A bitmap and an image into both buffers, and a copy of the back buffer's lower
     * left corner into both. */
    {
        static const GLubyte bits[8] = {0xF0, 0x0F, 0xF0, 0x0F, 0xAA, 0x55, 0xAA, 0x55};
        GLubyte image[6 * 5 * 4];
        int i;
        /* Alpha too: the visual chosen has no alpha bits, so alpha reads as 1. */
        for (i = 0; i < 6 * 5 * 4; i++)
            image[i] = (GLubyte)(i * 9);
        glDisable(GL_DEPTH_TEST);
        glColor3f(1.0f, 1.0f, 1.0f);
        glRasterPos2f(-0.9f, 0.6f);
        glBitmap(8, 8, 0, 0, 0, 0, bits);
        glRasterPos2f(0.5f, 0.6f);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glDrawPixels(6, 5, GL_RGBA, GL_UNSIGNED_BYTE, image);
        glReadBuffer(GL_BACK);
        glRasterPos2f(0.3f, -0.9f);
        glCopyPixels(0, 0, 20, 12, GL_COLOR);
        glEnable(GL_DEPTH_TEST);
    }
    glReadBuffer(GL_BACK);
    write_read_pixels(image_path(outdir, "both_back"), w, h);
    glReadBuffer(GL_FRONT);
    write_read_pixels(image_path(outdir, "both_front"), w, h);

    glDrawBuffer(GL_BACK);
    glXSwapBuffers(dpy, win);
    write_window(dpy, win, vi, image_path(outdir, "swapped_window"));

    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XFree(vi);
    XCloseDisplay(dpy);
    return 0;
}
