/* Stroke text (freeglut + GLU): glutStrokeCharacter (GLUT_STROKE_ROMAN and
 * GLUT_STROKE_MONO_ROMAN: line strips) scaled and rotated with glScalef / glRotatef in a
 * gluOrtho2D projection, at glLineWidth 1 and 2, plus glutStrokeString.
 *
 * usage: glut_stroke_text OUT.pam
 */
#include <GL/freeglut.h>
#include <GL/glu.h>
#include "common.h"

static void stroke(void *font, const char *s)
{
    for (; *s; s++)
        glutStrokeCharacter(font, *s);
}

static void display(void)
{
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);

    glViewport(0, 0, w, h);
    glClearColor(0.1f, 0.12f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, w, 0.0, h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glLineWidth(1.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glPushMatrix();
    glTranslatef(8.0f, h - 40.0f, 0.0f);
    glScalef(0.22f, 0.22f, 1.0f);
    stroke(GLUT_STROKE_ROMAN, "Gouraud");
    glPopMatrix();

    glColor3f(0.3f, 0.9f, 1.0f);
    glPushMatrix();
    glTranslatef(10.0f, h - 80.0f, 0.0f);
    glScalef(0.15f, 0.15f, 1.0f);
    stroke(GLUT_STROKE_MONO_ROMAN, "kc+kl*d");
    glPopMatrix();

    glColor3f(1.0f, 0.6f, 0.2f);
    glPushMatrix();
    glTranslatef(40.0f, 12.0f, 0.0f);
    glRotatef(18.0f, 0.0f, 0.0f, 1.0f);
    glScalef(0.18f, 0.18f, 1.0f);
    glutStrokeString(GLUT_STROKE_ROMAN, (const unsigned char *)"tilted");
    glPopMatrix();

    glLineWidth(2.0f);
    glColor3f(0.9f, 0.3f, 0.9f);
    glPushMatrix();
    glTranslatef(150.0f, 20.0f, 0.0f);
    glScalef(0.25f, 0.25f, 1.0f);
    stroke(GLUT_STROKE_ROMAN, "Wd");
    glPopMatrix();
    glLineWidth(1.0f);

    glutSwapBuffers();
    write_current_window(out_path);
    exit(0);
}

int main(int argc, char **argv)
{
    return glut_main(argc, argv, "softgl glut stroke text", GLUT_RGB | GLUT_DOUBLE, 260, 160, display);
}
