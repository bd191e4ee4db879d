/* A resize (freeglut + GLU): a 200x150 window draws a lit scene (gluPerspective with the
 * window's aspect), swaps, then asks for glutReshapeWindow(300, 220); the reshape callback
 * sets the viewport and projection for the new size, and the first display callback after
 * it (frame counter) draws again, swaps and writes the window.
 *
 * usage: glut_resize OUT.pam
 */
#include <GL/freeglut.h>
#include <GL/glu.h>
#include "common.h"

static int frame, reshaped_w, reshaped_h;

static void reshape(int w, int h)
{
    reshaped_w = w;
    reshaped_h = h;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glutPostRedisplay();
}

static void display(void)
{
    static const GLfloat light_pos[] = {2.0f, 2.0f, 4.0f, 1.0f};
    static const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLUquadric *q = gluNewQuadric();
    frame++;

    glClearColor(frame == 1 ? 0.5f : 0.1f, 0.15f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glLoadIdentity();
    gluLookAt(0.0, 1.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.9f, 0.5f, 0.2f);
    glPushMatrix();
    glTranslatef(-0.9f, 0.0f, 0.0f);
    gluSphere(q, 0.8, 20, 14);
    glPopMatrix();
    glColor3f(0.3f, 0.8f, 0.5f);
    glPushMatrix();
    glTranslatef(1.1f, 0.0f, 0.0f);
    glRotatef(35.0f, 1.0f, 1.0f, 0.0f);
    glutSolidCube(1.0);
    glPopMatrix();
    gluDeleteQuadric(q);
    glutSwapBuffers();

    if (frame == 1) {
        CHECK(reshaped_w == 200 && reshaped_h == 150, "first reshape %dx%d", reshaped_w,
              reshaped_h);
        glutReshapeWindow(300, 220);
    } else if (reshaped_w == 300 && reshaped_h == 220) {
        CHECK(glutGet(GLUT_WINDOW_WIDTH) == 300 && glutGet(GLUT_WINDOW_HEIGHT) == 220,
              "window %dx%d", glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
        write_current_window(out_path);
        exit(0);
    }
    CHECK(frame < 50, "no reshape to 300x220 after %d frames", frame);
}

int main(int argc, char **argv)
{
    CHECK(argc == 2, "usage: glut_resize OUT.pam");
    out_path = argv[1];
    argc = 1;
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(200, 150);
    glutInitWindowPosition(600, 0);
    glutCreateWindow("softgl glut resize");
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutMainLoop();
    return 1;
}
