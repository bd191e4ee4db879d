/* eval_curve: one-dimensional evaluators. A cubic Bezier curve (glMap1f
 * GL_MAP1_VERTEX_3) with a colour map drawn by glEvalMesh1 GL_LINE and
 * GL_POINT, by hand with glEvalCoord1f / glEvalPoint1 in a line strip, a
 * rational curve (GL_MAP1_VERTEX_4, glMap1d), a display list that copied its
 * control points at compile time, glPushAttrib(GL_EVAL_BIT); glGetMap queries,
 * grid queries, the current colour after an evaluation, and the errors. */
#include "common.h"

static const GLfloat curve[4][3] = {
    {10, 10, 0}, {40, 110, 0}, {90, -30, 0}, {120, 90, 0}};
static const GLfloat colors[3][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(256, 256);
    GLfloat f[16];
    GLdouble d[16];
    GLint iv[16];
    GLuint list;
    int i;
    static const GLdouble rational[3][4] = {
        {0, 0, 0, 1}, {50, 100, 0, 2}, {100, 0, 0, 1}};

    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 256, 256);

    glGetIntegerv(GL_MAX_EVAL_ORDER, iv);
    ct_print_ints("max eval order", iv, 1);
    glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, f);
    ct_print_floats("initial map1 vertex3 coeff", f, 3);
    glGetMapiv(GL_MAP2_COLOR_4, GL_ORDER, iv);
    ct_print_ints("initial map2 color order", iv, 2);
    glGetFloatv(GL_MAP1_GRID_DOMAIN, f);
    ct_print_floats("initial grid1 domain", f, 2);

    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &curve[0][0]);
    glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 3, &colors[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
    ct_check("map1");
    glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, f);
    ct_print_floats("map1 vertex3 coeff", f, 12);
    glGetMapdv(GL_MAP1_COLOR_4, GL_DOMAIN, d);
    ct_print_doubles("map1 color domain", d, 2);
    glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, iv);
    ct_print_ints("map1 vertex3 order", iv, 1);

    /* glEvalMesh1 GL_LINE over 20 segments, then the same curve as points. */
    glMapGrid1f(20, 0.0f, 1.0f);
    glEvalMesh1(GL_LINE, 0, 20);
    glPushMatrix();
    glTranslatef(120, 0, 0);
    glPointSize(3);
    glEvalMesh1(GL_POINT, 0, 20);
    glPopMatrix();
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, iv);
    ct_print_ints("grid1 segments", iv, 1);

    /* By hand, with the current colour restored afterwards. */
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glPushMatrix();
    glTranslatef(0, 120, 0);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 13; i++)
        glEvalCoord1f((GLfloat)i / 13.0f);
    glEnd();
    glTranslatef(0, 8, 0);
    glMapGrid1f(7, 0.0f, 1.0f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 7; i++)
        glEvalPoint1(i);
    glEnd();
    glPopMatrix();
    glGetFloatv(GL_CURRENT_COLOR, f);
    ct_print_floats("current color after eval", f, 4);

    /* A rational quadratic (w 2 in the middle), colour map off: current colour. */
    glDisable(GL_MAP1_COLOR_4);
    glMap1d(GL_MAP1_VERTEX_4, 0.0, 2.0, 4, 3, &rational[0][0]);
    glEnable(GL_MAP1_VERTEX_4);
    glPushMatrix();
    glTranslatef(140, 150, 0);
    glMapGrid1d(16, 0.0, 2.0);
    glEvalMesh1(GL_LINE, 0, 16);
    glPopMatrix();
    glDisable(GL_MAP1_VERTEX_4);

    /* A display list keeps the control points it was compiled with. */
    {
        GLfloat pts[2][3] = {{10, 240, 0}, {240, 200, 0}};
        list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 2, &pts[0][0]);
        glMapGrid1f(4, 0.0f, 1.0f);
        glEvalMesh1(GL_LINE, 0, 4);
        glEndList();
        pts[1][1] = 10;
        glColor3f(1, 1, 0);
        glCallList(list);
        glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, f);
        ct_print_floats("map1 after list", f, 6);
    }

    /* glPushAttrib(GL_EVAL_BIT) saves the enables and grids, not the maps. */
    glPushAttrib(GL_EVAL_BIT);
    glDisable(GL_MAP1_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);
    glMapGrid1f(3, 0.5f, 1.5f);
    glPopAttrib();
    printf("map1 vertex3 enabled: %d, auto normal: %d\n",
           glIsEnabled(GL_MAP1_VERTEX_3), glIsEnabled(GL_AUTO_NORMAL));
    glGetFloatv(GL_MAP1_GRID_DOMAIN, f);
    ct_print_floats("grid1 domain after pop", f, 2);

    /* Errors. */
    glMap1f(GL_MAP1_VERTEX_3, 1.0f, 1.0f, 3, 4, &curve[0][0]);
    ct_check("u1 == u2");
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 31, &curve[0][0]);
    ct_check("order 31");
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 0, &curve[0][0]);
    ct_check("order 0");
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 2, 4, &curve[0][0]);
    ct_check("stride 2");
    glMap1f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, &curve[0][0]);
    ct_check("map2 target to glMap1");
    glMap1f(GL_TEXTURE_2D, 0.0f, 1.0f, 3, 4, &curve[0][0]);
    ct_check("bad target");
    glMapGrid1f(0, 0.0f, 1.0f);
    ct_check("grid 0 segments");
    glEvalMesh1(GL_FILL, 0, 4);
    ct_check("mesh1 GL_FILL");
    glGetMapfv(GL_MAP1_VERTEX_3, GL_TEXTURE_2D, f);
    ct_check("getmap bad query");
    glGetMapfv(GL_TEXTURE_2D, GL_COEFF, f);
    ct_check("getmap bad target");
    glBegin(GL_LINES);
    glEvalMesh1(GL_LINE, 0, 4);
    glEnd();
    ct_check("mesh inside begin");
    glBegin(GL_POINTS);
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &curve[0][0]);
    glEnd();
    ct_check("map inside begin");

    ct_finish(&win, out);
    return 0;
}
