/* A lit teapot (freeglut + GLU): glutSolidTeapot under two lights — a white positional
 * light and a bluish directional one — with a shiny gold material, seen through
 * gluPerspective / gluLookAt. One frame: draw, swap, write the window, exit.
 *
 * usage: glut_teapot OUT.pam
 */
#include <GL/freeglut.h>
#include <GL/glu.h>
#include "common.h"

static void display(void)
{
    static const GLfloat light0_pos[] = {3.0f, 4.0f, 5.0f, 1.0f};
    static const GLfloat light0_diffuse[] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat light0_specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat light1_dir[] = {-4.0f, 1.0f, 2.0f, 0.0f};
    static const GLfloat light1_diffuse[] = {0.25f, 0.35f, 0.9f, 1.0f};
    static const GLfloat light1_specular[] = {0.4f, 0.4f, 0.8f, 1.0f};
    static const GLfloat model_ambient[] = {0.1f, 0.1f, 0.1f, 1.0f};
    static const GLfloat mat_ambient[] = {0.25f, 0.2f, 0.07f, 1.0f};
    static const GLfloat mat_diffuse[] = {0.75f, 0.6f, 0.23f, 1.0f};
    static const GLfloat mat_specular[] = {0.9f, 0.9f, 0.8f, 1.0f};
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);

    glViewport(0, 0, w, h);
    glClearColor(0.12f, 0.12f, 0.18f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)w / h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.6, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    /* Light positions after the view: fixed in the world. */
    glLightfv(GL_LIGHT0, GL_POSITION, light0_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light0_diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, light0_specular);
    glLightfv(GL_LIGHT1, GL_POSITION, light1_dir);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, light1_diffuse);
    glLightfv(GL_LIGHT1, GL_SPECULAR, light1_specular);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glMaterialfv(GL_FRONT, GL_AMBIENT, mat_ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 90.0f);

    glPushMatrix();
    glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
    glutSolidTeapot(1.1);
    glPopMatrix();

    glutSwapBuffers();
    write_current_window(out_path);
    exit(0);
}

int main(int argc, char **argv)
{
    return glut_main(argc, argv, "softgl glut teapot", GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH, 240, 180, display);
}
