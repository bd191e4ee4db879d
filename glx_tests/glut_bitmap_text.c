/* Bitmap text (freeglut + GLU): glutBitmapString and glutBitmapCharacter with
 * GLUT_BITMAP_HELVETICA_18 and GLUT_BITMAP_9_BY_15 at glRasterPos2i positions (colour
 * taken from glColor at glRasterPos time) over a coloured background — a clear colour and
 * a smooth-shaded band — in a gluOrtho2D pixel projection; one line runs off the right
 * edge (clipped per pixel) and one starts left of the window (raster position invalid:
 * nothing drawn).
 *
 * usage: glut_bitmap_text OUT.pam
 */
#include <GL/freeglut.h>
#include <GL/glu.h>
#include "common.h"

static void display(void)
{
    static const char word[] = "Phong 1975";
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    const char *c;

    glViewport(0, 0, w, h);
    glClearColor(0.15f, 0.3f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, w, 0.0, h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.8f, 0.3f); glVertex2i(0, 60);
    glColor3f(0.8f, 0.3f, 0.3f); glVertex2i(w, 60);
    glColor3f(0.5f, 0.2f, 0.6f); glVertex2i(w, 100);
    glColor3f(0.3f, 0.7f, 0.4f); glVertex2i(0, 100);
    glEnd();

    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos2i(10, h - 24);
    glutBitmapString(GLUT_BITMAP_HELVETICA_18, (const unsigned char *)"Helvetica 18: Ag@#%");

    glColor3f(1.0f, 1.0f, 0.2f);
    glRasterPos2i(10, h - 48);
    glutBitmapString(GLUT_BITMAP_9_BY_15,
                     (const unsigned char *)"9x15: glRasterPos2i\nsecond line");

    /* Character by character over the band, in black. */
    glColor3f(0.0f, 0.0f, 0.0f);
    glRasterPos2i(14, 74);
    for (c = word; *c; c++)
        glutBitmapCharacter(GLUT_BITMAP_HELVETICA_18, *c);
    glColor3f(0.1f, 0.1f, 0.9f);
    glRasterPos2i(130, 66);
    for (c = word; *c; c++)
        glutBitmapCharacter(GLUT_BITMAP_9_BY_15, *c);

    /* Off the right edge: the glyphs are cut at the window's edge. */
    glColor3f(0.2f, 1.0f, 0.9f);
    glRasterPos2i(w - 60, 30);
    glutBitmapString(GLUT_BITMAP_HELVETICA_18, (const unsigned char *)"clipped text");
    /* Left of the window: an invalid raster position, nothing is drawn. */
    glRasterPos2i(-20, 8);
    glutBitmapString(GLUT_BITMAP_9_BY_15, (const unsigned char *)"invisible");
    glColor3f(1.0f, 0.6f, 0.8f);
    glRasterPos2i(4, 8);
    glutBitmapString(GLUT_BITMAP_9_BY_15, (const unsigned char *)"bottom 9x15");

    glutSwapBuffers();
    write_current_window(out_path);
    exit(0);
}

int main(int argc, char **argv)
{
    return glut_main(argc, argv, "softgl glut bitmap text", GLUT_RGB | GLUT_DOUBLE, 260, 160, display);
}
