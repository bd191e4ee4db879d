/* transpose_matrix: GL 1.3's glLoadTransposeMatrix and glMultTransposeMatrix
 * (ARB_transpose_matrix), float and double, on each matrix stack, compiled
 * into a display list too; GL_TRANSPOSE_*_MATRIX read back; triangles drawn
 * with the matrices. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

static void print_matrix(const char *what, GLenum pname)
{
    GLfloat m[16];
    int i;
    glGetFloatv(pname, m);
    printf("%s:", what);
    for (i = 0; i < 16; i++)
        printf(" %g", m[i]);
    printf("\n");
}

static void triangle(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.2f, 0.2f); glVertex2f(-0.5f, -0.5f);
    glColor3f(0.2f, 1, 0.2f); glVertex2f(0.5f, -0.4f);
    glColor3f(0.2f, 0.2f, 1); glVertex2f(0.0f, 0.6f);
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(120, 60);
    /* Row-major: a shear, a scale and a translation. */
    static const GLfloat rows[16] = {0.8f, 0.3f, 0.0f, -0.2f, 0.0f, 0.6f, 0.0f, 0.1f,
                                     0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f};
    static const GLdouble rowsd[16] = {0.5, 0.0, 0.0, 0.25, -0.2, 0.9, 0.0, 0.0,
                                       0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0};
    GLuint list;

    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glViewport(0, 0, 60, 60);
    glMatrixMode(GL_MODELVIEW);
    glLoadTransposeMatrixf(rows);
    print_matrix("modelview after glLoadTransposeMatrixf", GL_MODELVIEW_MATRIX);
    print_matrix("its transpose", GL_TRANSPOSE_MODELVIEW_MATRIX);
    triangle();
    glMultTransposeMatrixd(rowsd);
    print_matrix("after glMultTransposeMatrixd", GL_MODELVIEW_MATRIX);
    glMatrixMode(GL_PROJECTION);
    glLoadTransposeMatrixd(rowsd);
    glMultTransposeMatrixf(rows);
    print_matrix("projection", GL_TRANSPOSE_PROJECTION_MATRIX);
    glLoadIdentity();
    glMatrixMode(GL_TEXTURE);
    glLoadTransposeMatrixf(rows);
    print_matrix("texture", GL_TRANSPOSE_TEXTURE_MATRIX);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glLoadTransposeMatrixd(rowsd);
    glMultTransposeMatrixf(rows);
    glEndList();
    glLoadIdentity();
    glViewport(60, 0, 60, 60);
    glCallList(list);
    print_matrix("from the list", GL_MODELVIEW_MATRIX);
    triangle();
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
