/* freeglut's shapes (freeglut + GLU): glutSolidCube, glutSolidSphere and glutSolidTorus
 * lit, and glutWireCone (lines) unlit, in a 2x2 layout under one perspective view.
 *
 * usage: glut_shapes OUT.pam
 */
#include <GL/freeglut.h>
#include <GL/glu.h>
#include "common.h"

static void material(float r, float g, float b)
{
    GLfloat diffuse[4];
    static const GLfloat specular[] = {0.8f, 0.8f, 0.8f, 1.0f};
    diffuse[0] = r; diffuse[1] = g; diffuse[2] = b; diffuse[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0f);
}

static void display(void)
{
    static const GLfloat light_pos[] = {-3.0f, 4.0f, 5.0f, 1.0f};
    static const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);

    glViewport(0, 0, w, h);
    glClearColor(0.3f, 0.3f, 0.35f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.0, 7.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);

    glPushMatrix();
    glTranslatef(-1.5f, 1.1f, 0.0f);
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    material(0.8f, 0.2f, 0.2f);
    glutSolidCube(1.2);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.5f, 1.1f, 0.0f);
    material(0.2f, 0.7f, 0.9f);
    glutSolidSphere(0.8, 20, 14);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-1.5f, -1.2f, 0.0f);
    glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
    material(0.9f, 0.7f, 0.2f);
    glutSolidTorus(0.25, 0.65, 12, 24);
    glPopMatrix();

    glDisable(GL_LIGHTING);
    glColor3f(0.6f, 1.0f, 0.5f);
    glPushMatrix();
    glTranslatef(1.5f, -1.7f, 0.0f);
    glRotatef(-80.0f, 1.0f, 0.0f, 0.0f);
    glutWireCone(0.7, 1.3, 12, 4);
    glPopMatrix();

    glutSwapBuffers();
    write_current_window(out_path);
    exit(0);
}

int main(int argc, char **argv)
{
    return glut_main(argc, argv, "softgl glut shapes", GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH, 260, 220, display);
}
