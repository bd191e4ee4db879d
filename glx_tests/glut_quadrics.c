/* GLU quadrics under one light (freeglut + GLU): gluSphere, gluCylinder and gluDisk from
 * one gluNewQuadric, first with gluQuadricNormals(GLU_SMOOTH) under glShadeModel(GL_SMOOTH),
 * then the same three again with GLU_FLAT under GL_FLAT, plus a partial disk; GL_CULL_FACE
 * off so the cylinder's inside shows through its open end.
 *
 * usage: glut_quadrics OUT.pam
 */
#include <GL/freeglut.h>
#include <GL/glu.h>
#include "common.h"

static void material(float r, float g, float b)
{
    GLfloat diffuse[4], ambient[4];
    static const GLfloat specular[] = {0.6f, 0.6f, 0.6f, 1.0f};
    diffuse[0] = r; diffuse[1] = g; diffuse[2] = b; diffuse[3] = 1.0f;
    ambient[0] = r * 0.3f; ambient[1] = g * 0.3f; ambient[2] = b * 0.3f; ambient[3] = 1.0f;
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
}

static void row(GLUquadric *q, float y)
{
    glPushMatrix();
    glTranslatef(-1.6f, y, 0.0f);
    material(0.9f, 0.3f, 0.2f);
    gluSphere(q, 0.6, 18, 12);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.0f, y - 0.5f, 0.0f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    material(0.2f, 0.8f, 0.3f);
    gluCylinder(q, 0.5, 0.3, 1.1, 16, 3);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.6f, y, 0.0f);
    glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);
    material(0.3f, 0.4f, 0.95f);
    gluDisk(q, 0.2, 0.65, 20, 2);
    glPopMatrix();
}

static void display(void)
{
    static const GLfloat light_pos[] = {2.0f, 3.0f, 6.0f, 1.0f};
    static const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    GLUquadric *q = gluNewQuadric();
    CHECK(q != NULL, "gluNewQuadric");

    glViewport(0, 0, w, h);
    glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.5, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);

    gluQuadricDrawStyle(q, GLU_FILL);
    gluQuadricNormals(q, GLU_SMOOTH);
    glShadeModel(GL_SMOOTH);
    row(q, 0.9f);

    gluQuadricNormals(q, GLU_FLAT);
    glShadeModel(GL_FLAT);
    row(q, -0.9f);

    /* A partial disk, smooth normals, facing the viewer below the rows. */
    gluQuadricNormals(q, GLU_SMOOTH);
    glShadeModel(GL_SMOOTH);
    glPushMatrix();
    glTranslatef(0.0f, -2.1f, 0.5f);
    material(0.9f, 0.8f, 0.2f);
    gluPartialDisk(q, 0.1, 0.45, 16, 2, 30.0, 240.0);
    glPopMatrix();
    gluDeleteQuadric(q);

    glutSwapBuffers();
    write_current_window(out_path);
    exit(0);
}

int main(int argc, char **argv)
{
    return glut_main(argc, argv, "softgl glut quadrics", GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH, 260, 200, display);
}
