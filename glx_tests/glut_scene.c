/* A freeglut program (GLUT_DOUBLE | GLUT_DEPTH): draws the scene once, swaps, and writes
 * the window's contents (found through glXGetCurrentDisplay / glXGetCurrentDrawable).
 *
 * usage: glut_scene OUT.pam
 */
#include <GL/freeglut.h>
#include "common.h"

static void display(void)
{
    Display *dpy = glXGetCurrentDisplay();
    Window win = (Window)glXGetCurrentDrawable();
    XWindowAttributes wa;
    XVisualInfo template, *vi;
    int n;
    draw_scene(glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT), 10.0f);
    glutSwapBuffers();
    CHECK(dpy != NULL && win != 0, "current display and drawable");
    XGetWindowAttributes(dpy, win, &wa);
    template.visualid = XVisualIDFromVisual(wa.visual);
    vi = XGetVisualInfo(dpy, VisualIDMask, &template, &n);
    CHECK(vi != NULL, "visual");
    write_window(dpy, win, vi, out_path);
    XFree(vi);
    exit(0);
}

int main(int argc, char **argv)
{
    return glut_main(argc, argv, "softgl glut", GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH, 150, 110, display);
}
