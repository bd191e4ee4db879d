/* A scene built from display lists (freeglut + GLU): glGenLists / glNewList(GL_COMPILE)
 * of a unit cube (GL_QUADS with normals), a pyramid (GL_TRIANGLES) and a "post" list
 * that calls the cube list under its own transforms; the lists are then called many
 * times under different modelview transforms and glColor (GL_COLOR_MATERIAL), one more
 * list is made with GL_COMPILE_AND_EXECUTE, and a row is drawn with glListBase +
 * glCallLists.
 *
 * usage: glut_lists OUT.pam
 */
#include <GL/freeglut.h>
#include <GL/glu.h>
#include "common.h"

static void compile_lists(GLuint base)
{
    glNewList(base, GL_COMPILE); /* unit cube centred on the origin */
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);
    glVertex3f(-0.5f, -0.5f, 0.5f); glVertex3f(0.5f, -0.5f, 0.5f);
    glVertex3f(0.5f, 0.5f, 0.5f); glVertex3f(-0.5f, 0.5f, 0.5f);
    glNormal3f(0, 0, -1);
    glVertex3f(-0.5f, -0.5f, -0.5f); glVertex3f(-0.5f, 0.5f, -0.5f);
    glVertex3f(0.5f, 0.5f, -0.5f); glVertex3f(0.5f, -0.5f, -0.5f);
    glNormal3f(1, 0, 0);
    glVertex3f(0.5f, -0.5f, -0.5f); glVertex3f(0.5f, 0.5f, -0.5f);
    glVertex3f(0.5f, 0.5f, 0.5f); glVertex3f(0.5f, -0.5f, 0.5f);
    glNormal3f(-1, 0, 0);
    glVertex3f(-0.5f, -0.5f, -0.5f); glVertex3f(-0.5f, -0.5f, 0.5f);
    glVertex3f(-0.5f, 0.5f, 0.5f); glVertex3f(-0.5f, 0.5f, -0.5f);
    glNormal3f(0, 1, 0);
    glVertex3f(-0.5f, 0.5f, -0.5f); glVertex3f(-0.5f, 0.5f, 0.5f);
    glVertex3f(0.5f, 0.5f, 0.5f); glVertex3f(0.5f, 0.5f, -0.5f);
    glNormal3f(0, -1, 0);
    glVertex3f(-0.5f, -0.5f, -0.5f); glVertex3f(0.5f, -0.5f, -0.5f);
    glVertex3f(0.5f, -0.5f, 0.5f); glVertex3f(-0.5f, -0.5f, 0.5f);
    glEnd();
    glEndList();

    glNewList(base + 1, GL_COMPILE); /* square pyramid, apex up */
    glBegin(GL_TRIANGLES);
    glNormal3f(0.0f, 0.447f, 0.894f);
    glVertex3f(-0.5f, 0.0f, 0.5f); glVertex3f(0.5f, 0.0f, 0.5f); glVertex3f(0.0f, 1.0f, 0.0f);
    glNormal3f(0.894f, 0.447f, 0.0f);
    glVertex3f(0.5f, 0.0f, 0.5f); glVertex3f(0.5f, 0.0f, -0.5f); glVertex3f(0.0f, 1.0f, 0.0f);
    glNormal3f(0.0f, 0.447f, -0.894f);
    glVertex3f(0.5f, 0.0f, -0.5f); glVertex3f(-0.5f, 0.0f, -0.5f); glVertex3f(0.0f, 1.0f, 0.0f);
    glNormal3f(-0.894f, 0.447f, 0.0f);
    glVertex3f(-0.5f, 0.0f, -0.5f); glVertex3f(-0.5f, 0.0f, 0.5f); glVertex3f(0.0f, 1.0f, 0.0f);
    glEnd();
    glEndList();

    glNewList(base + 2, GL_COMPILE); /* a post: a tall box with a pyramid cap, nested lists */
    glPushMatrix();
    glTranslatef(0.0f, 0.6f, 0.0f);
    glScalef(0.3f, 1.2f, 0.3f);
    glCallList(base);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.0f, 1.2f, 0.0f);
    glScalef(0.4f, 0.4f, 0.4f);
    glCallList(base + 1);
    glPopMatrix();
    glEndList();
}

static void display(void)
{
    static const GLfloat light_pos[] = {-2.0f, 5.0f, 4.0f, 1.0f};
    static const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    GLuint base = glGenLists(4);
    GLubyte row_lists[] = {0, 1, 0, 2, 0};
    int i;
    CHECK(base != 0, "glGenLists");

    glViewport(0, 0, w, h);
    glClearColor(0.85f, 0.9f, 0.95f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_NORMALIZE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (double)w / h, 0.5, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(3.0, 4.0, 7.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);

    compile_lists(base);

    /* The floor: one list, made and drawn at once. */
    glNewList(base + 3, GL_COMPILE_AND_EXECUTE);
    glColor3f(0.45f, 0.4f, 0.35f);
    glPushMatrix();
    glScalef(6.0f, 0.1f, 6.0f);
    glTranslatef(0.0f, -0.5f, 0.0f);
    glCallList(base);
    glPopMatrix();
    glEndList();

    /* A ring of posts, each list call under its own transform and colour. */
    for (i = 0; i < 8; i++) {
        glPushMatrix();
        glRotatef(45.0f * i, 0.0f, 1.0f, 0.0f);
        glTranslatef(2.2f, 0.0f, 0.0f);
        glColor3f(0.3f + 0.09f * i, 0.8f - 0.08f * i, 0.4f);
        glCallList(base + 2);
        glPopMatrix();
    }

    /* The centre: cubes stacked and turned. */
    for (i = 0; i < 3; i++) {
        glPushMatrix();
        glTranslatef(0.0f, 0.35f + 0.6f * i, 0.0f);
        glRotatef(20.0f * i, 0.0f, 1.0f, 0.0f);
        glScalef(1.0f - 0.25f * i, 0.6f, 1.0f - 0.25f * i);
        glColor3f(0.2f, 0.3f + 0.3f * i, 0.9f);
        glCallList(base);
        glPopMatrix();
    }

    /* A row in front through glListBase + glCallLists (offsets from base). */
    glListBase(base);
    glPushMatrix();
    glTranslatef(-1.0f, 0.3f, 3.0f);
    glScalef(0.4f, 0.4f, 0.4f);
    glColor3f(0.9f, 0.5f, 0.1f);
    for (i = 0; i < 5; i++) {
        glCallLists(1, GL_UNSIGNED_BYTE, &row_lists[i]);
        glTranslatef(1.3f, 0.0f, 0.0f);
    }
    glPopMatrix();
    glListBase(0);
    glDeleteLists(base, 4);

    glutSwapBuffers();
    write_current_window(out_path);
    exit(0);
}

int main(int argc, char **argv)
{
    return glut_main(argc, argv, "softgl glut lists", GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH, 260, 200, display);
}
