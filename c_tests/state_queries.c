/* state_queries: glGetIntegerv / glGetFloatv / glGetBooleanv / glGetDoublev
 * and glIsEnabled for state with exact values: viewport, depth range, clear
 * values, current colour, matrices (integer queries round), write masks,
 * enables, modes, stack depths, pixel store, bit depths of the context; plus
 * the conversions between query types (colours and depth range to integers:
 * Mesa computes (GLint)(2147483647.0 * value), truncating; non-zero to
 * GL_TRUE). */
#include "common.h"

/* Prints the state in all four query types (integer skipped when with_int
 * is 0: Mesa converts matrices to integers like colours, with overflow). */
static void query(const char *name, GLenum pname, int n, int with_int)
{
    GLint iv[16];
    GLfloat fv[16];
    GLboolean bv[16];
    GLdouble dv[16];
    char label[80];
    int i;
    glGetIntegerv(pname, iv);
    glGetFloatv(pname, fv);
    glGetBooleanv(pname, bv);
    glGetDoublev(pname, dv);
    sprintf(label, "%s int", name);
    if (with_int)
        ct_print_ints(label, iv, n);
    sprintf(label, "%s float", name);
    ct_print_floats(label, fv, n);
    sprintf(label, "%s double", name);
    ct_print_doubles(label, dv, n);
    printf("%s bool:", name);
    for (i = 0; i < n; i++)
        printf(" %d", bv[i]);
    printf("\n");
}

static void query_all(const char *name, GLenum pname, int n)
{
    query(name, pname, n, 1);
}

static void enabled(const char *name, GLenum cap)
{
    GLboolean b;
    glGetBooleanv(cap, &b);
    printf("%s: glIsEnabled %d, glGetBooleanv %d\n", name, glIsEnabled(cap), b);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    static const GLfloat mat[16] = { 2.4f, -2.6f, 0.4f, 0, 1.6f, 0.0f, -0.4f, 0,
                                     0, 0, 1, 0, 10.2f, -7.7f, 3.49f, 1 };
    GLint v;

    /* Initial state. */
    query_all("initial viewport", GL_VIEWPORT, 4);
    query_all("initial depth range", GL_DEPTH_RANGE, 2);
    query_all("initial clear colour", GL_COLOR_CLEAR_VALUE, 4);
    query_all("initial current colour", GL_CURRENT_COLOR, 4);
    query_all("initial colour writemask", GL_COLOR_WRITEMASK, 4);
    query_all("initial depth clear value", GL_DEPTH_CLEAR_VALUE, 1);
    query_all("initial depth writemask", GL_DEPTH_WRITEMASK, 1);
    query_all("initial stencil clear value", GL_STENCIL_CLEAR_VALUE, 1);
    query_all("initial stencil writemask", GL_STENCIL_WRITEMASK, 1);
    query_all("initial point size", GL_POINT_SIZE, 1);
    query_all("initial line width", GL_LINE_WIDTH, 1);
    query_all("initial pack alignment", GL_PACK_ALIGNMENT, 1);
    query_all("initial modelview stack depth", GL_MODELVIEW_STACK_DEPTH, 1);
    query_all("initial projection stack depth", GL_PROJECTION_STACK_DEPTH, 1);
    query_all("red bits", GL_RED_BITS, 1);
    query_all("green bits", GL_GREEN_BITS, 1);
    query_all("blue bits", GL_BLUE_BITS, 1);
    query_all("alpha bits", GL_ALPHA_BITS, 1);
    query_all("depth bits", GL_DEPTH_BITS, 1);
    query_all("stencil bits", GL_STENCIL_BITS, 1);
    enabled("depth test", GL_DEPTH_TEST);
    enabled("cull face", GL_CULL_FACE);
    enabled("scissor test", GL_SCISSOR_TEST);
    enabled("stencil test", GL_STENCIL_TEST);
    enabled("dither", GL_DITHER);
    glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &v);
    printf("max modelview stack depth >= 32: %s\n", v >= 32 ? "yes" : "no");
    glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &v);
    printf("max projection stack depth >= 2: %s\n", v >= 2 ? "yes" : "no");
    {
        GLint dims[2];
        glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
        printf("max viewport dims >= 320x240: %s\n", dims[0] >= 320 && dims[1] >= 240 ? "yes" : "no");
    }

    /* Set state, then query it back in every type. */
    glViewport(10, 20, 300, 200);
    query_all("viewport", GL_VIEWPORT, 4);
    glDepthRange(0.0, 1.0);
    query_all("depth range 0 1", GL_DEPTH_RANGE, 2);
    glDepthRange(0.25, 0.75);
    query_all("depth range 0.25 0.75", GL_DEPTH_RANGE, 2);
    glClearColor(1.0f, 0.0f, 0.5f, 0.25f);
    query_all("clear colour", GL_COLOR_CLEAR_VALUE, 4);
    glClearDepth(0.5);
    query_all("depth clear value", GL_DEPTH_CLEAR_VALUE, 1);
    glClearStencil(7);
    query_all("stencil clear value", GL_STENCIL_CLEAR_VALUE, 1);
    glColor4f(1.0f, 0.0f, 0.5f, 0.75f);
    query_all("current colour", GL_CURRENT_COLOR, 4);
    glColor4ub(255, 0, 51, 255);
    query_all("current colour ub", GL_CURRENT_COLOR, 4);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    query_all("colour writemask", GL_COLOR_WRITEMASK, 4);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_FALSE);
    query_all("depth writemask", GL_DEPTH_WRITEMASK, 1);
    glDepthMask(GL_TRUE);
    glStencilMask(0x3C);
    query_all("stencil writemask", GL_STENCIL_WRITEMASK, 1);
    glStencilMask(0xFF);
    glScissor(5, 6, 70, 80);
    query_all("scissor box", GL_SCISSOR_BOX, 4);
    glShadeModel(GL_FLAT);
    query_all("shade model is GL_FLAT (0x1D00)", GL_SHADE_MODEL, 1);
    glDepthFunc(GL_GEQUAL);
    query_all("depth func is GL_GEQUAL (0x0206)", GL_DEPTH_FUNC, 1);
    glCullFace(GL_FRONT);
    query_all("cull face mode is GL_FRONT (0x0404)", GL_CULL_FACE_MODE, 1);
    glFrontFace(GL_CW);
    query_all("front face is GL_CW (0x0900)", GL_FRONT_FACE, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glPixelStorei(GL_PACK_ROW_LENGTH, 17);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_PACK_SKIP_ROWS, 2);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
    query_all("pack alignment", GL_PACK_ALIGNMENT, 1);
    query_all("pack row length", GL_PACK_ROW_LENGTH, 1);
    query_all("pack skip pixels", GL_PACK_SKIP_PIXELS, 1);
    query_all("pack skip rows", GL_PACK_SKIP_ROWS, 1);
    query_all("pack swap bytes", GL_PACK_SWAP_BYTES, 1);
    glPixelStoref(GL_PACK_ROW_LENGTH, 4.4f);
    query_all("pack row length from glPixelStoref 4.4", GL_PACK_ROW_LENGTH, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
    glPointSize(3.0f);
    query_all("point size", GL_POINT_SIZE, 1);
    glPointSize(1.0f);
    glLineWidth(2.0f);
    query_all("line width", GL_LINE_WIDTH, 1);
    glLineWidth(1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_SCISSOR_TEST);
    enabled("depth test after enable", GL_DEPTH_TEST);
    enabled("cull face after enable", GL_CULL_FACE);
    enabled("scissor test after enable", GL_SCISSOR_TEST);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DITHER);
    enabled("dither after disable", GL_DITHER);

    /* Matrices (not as integers, see query()). */
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(mat);
    query("modelview", GL_MODELVIEW_MATRIX, 16, 0);
    glPushMatrix();
    query_all("modelview stack depth", GL_MODELVIEW_STACK_DEPTH, 1);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    query_all("matrix mode is GL_PROJECTION (0x1701)", GL_MATRIX_MODE, 1);
    glLoadIdentity();
    glOrtho(0.0, 4.0, 0.0, 2.0, -1.0, 1.0);
    query("projection", GL_PROJECTION_MATRIX, 16, 0);
    glMatrixMode(GL_MODELVIEW);

    /* A picture that uses part of the state above: GEQUAL depth against a
     * cleared 0.5, flat shading, clockwise front faces. */
    glViewport(0, 0, 320, 240);
    glDepthRange(0.0, 1.0);
    glClearColor(0.0f, 0.0f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 320.0, 0.0, 240.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex3f(20.0f, 20.0f, -0.5f); /* depth 0.75 >= 0.5: drawn */
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex3f(300.0f, 20.0f, -0.5f);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex3f(160.0f, 220.0f, -0.5f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex3f(100.0f, 100.0f, 0.5f); /* depth 0.25 < 0.5: hidden */
    glVertex3f(200.0f, 100.0f, 0.5f);
    glVertex3f(150.0f, 200.0f, 0.5f);
    glEnd();
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
