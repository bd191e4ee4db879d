/* matrices: glMatrixMode, glLoadIdentity, glTranslate/Rotate/Scale (f and d),
 * glLoadMatrix/glMultMatrix (f and d, column-major), glPushMatrix/glPopMatrix
 * on both stacks, glOrtho and glFrustum products; the matrices are printed via
 * glGetFloatv/glGetDoublev, and a hierarchical drawing uses them. */
#include "common.h"

static void print_matrix(const char *label, GLenum which)
{
    GLfloat m[16];
    glGetFloatv(which, m);
    ct_print_floats(label, m, 16);
}

static void print_matrix_d(const char *label, GLenum which)
{
    GLdouble m[16];
    glGetDoublev(which, m);
    ct_print_doubles(label, m, 16);
}

static void square(float r, float g, float b)
{
    glColor3f(r, g, b);
    glBegin(GL_QUADS);
    glVertex2f(-1.0f, -1.0f);
    glVertex2f(1.0f, -1.0f);
    glColor3f(r * 0.5f, g * 0.5f, b * 0.5f);
    glVertex2f(1.0f, 1.0f);
    glVertex2f(-1.0f, 1.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    static const GLfloat lm[16] = { 2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 5, 6, 7, 1 };
    static const GLdouble lmd[16] = { 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0.5, 0.25, 0, 1 };
    static const GLfloat shear[16] = { 1, 0, 0, 0, 0.5f, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    GLint v;
    int i;

    glGetIntegerv(GL_MATRIX_MODE, &v);
    printf("initial matrix mode MODELVIEW: %s\n", v == GL_MODELVIEW ? "yes" : "no");
    print_matrix("initial modelview", GL_MODELVIEW_MATRIX);

    glTranslatef(1.0f, 2.0f, 3.0f);
    print_matrix("translate 1 2 3", GL_MODELVIEW_MATRIX);
    glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
    print_matrix("then rotate 90 z", GL_MODELVIEW_MATRIX);
    glScalef(2.0f, 3.0f, 4.0f);
    print_matrix("then scale 2 3 4", GL_MODELVIEW_MATRIX);
    glLoadIdentity();
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    print_matrix("rotate 30 about (1,1,0)", GL_MODELVIEW_MATRIX);
    glLoadIdentity();
    glRotated(-45.0, 0.0, 2.0, 0.0);
    print_matrix_d("rotate -45 about (0,2,0)", GL_MODELVIEW_MATRIX);
    glLoadIdentity();
    glTranslated(-1.5, 0.25, 8.0);
    glScaled(0.5, -1.0, 2.0);
    print_matrix_d("translated scaled", GL_MODELVIEW_MATRIX);
    glLoadMatrixf(lm);
    print_matrix("load matrix", GL_MODELVIEW_MATRIX);
    glMultMatrixd(lmd);
    print_matrix("mult matrix d", GL_MODELVIEW_MATRIX);
    glLoadMatrixd(lmd);
    glMultMatrixf(shear);
    print_matrix("load d, mult shear", GL_MODELVIEW_MATRIX);

    /* Push / pop keep the stack and the depth query in step. */
    glLoadIdentity();
    glPushMatrix();
    glTranslatef(5.0f, 0.0f, 0.0f);
    glPushMatrix();
    glScalef(3.0f, 3.0f, 3.0f);
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &v);
    printf("modelview stack depth: %d\n", v);
    print_matrix("top", GL_MODELVIEW_MATRIX);
    glPopMatrix();
    print_matrix("after pop", GL_MODELVIEW_MATRIX);
    glPopMatrix();
    print_matrix("after second pop", GL_MODELVIEW_MATRIX);
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &v);
    printf("modelview stack depth: %d\n", v);

    /* Projection stack, glOrtho and glFrustum. */
    glMatrixMode(GL_PROJECTION);
    glGetIntegerv(GL_MATRIX_MODE, &v);
    printf("matrix mode PROJECTION: %s\n", v == GL_PROJECTION ? "yes" : "no");
    glLoadIdentity();
    glOrtho(-2.0, 6.0, -1.0, 3.0, 0.5, 10.5);
    print_matrix("ortho", GL_PROJECTION_MATRIX);
    glPushMatrix();
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.5, 1.5, 1.0, 9.0);
    print_matrix("frustum", GL_PROJECTION_MATRIX);
    glGetIntegerv(GL_PROJECTION_STACK_DEPTH, &v);
    printf("projection stack depth: %d\n", v);
    glPopMatrix();
    print_matrix("ortho restored", GL_PROJECTION_MATRIX);
    glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 4.0);
    print_matrix_d("ortho times frustum", GL_PROJECTION_MATRIX);

    /* Drawing: a hierarchical "clock" of rotated squares. */
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glViewport(0, 0, 320, 240);
    glLoadIdentity();
    glOrtho(-16.0, 16.0, -12.0, 12.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (i = 0; i < 12; i++) {
        glPushMatrix();
        glRotatef(i * 30.0f, 0.0f, 0.0f, 1.0f);
        glTranslatef(8.0f, 0.0f, 0.0f);
        glRotatef(i * 7.5f, 0.0f, 0.0f, 1.0f);
        glPushMatrix();
        glScalef(1.5f, 0.6f, 1.0f);
        square(1.0f, i / 11.0f, 0.2f);
        glPopMatrix();
        glTranslatef(2.5f, 0.0f, 0.0f);
        glScalef(0.5f, 0.5f, 1.0f);
        square(0.2f, 1.0f - i / 11.0f, 1.0f);
        glPopMatrix();
    }
    glMultMatrixf(shear);
    glScalef(3.0f, 3.0f, 1.0f);
    square(1.0f, 1.0f, 1.0f);
    /* The same squares under a perspective projection in a corner. */
    glViewport(0, 0, 100, 80);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.8, 0.8, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    square(0.0f, 1.0f, 0.0f);
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
