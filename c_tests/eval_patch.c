/* eval_patch: two-dimensional evaluators. A bicubic 4x4 patch (glMap2f
 * GL_MAP2_VERTEX_3) drawn by glEvalMesh2 GL_FILL, lit with GL_AUTO_NORMAL
 * normals, and as GL_LINE and GL_POINT meshes with a colour map; a rational
 * patch (GL_MAP2_VERTEX_4, glMap2d) with AUTO_NORMAL and unequal orders; a
 * normal map; glEvalCoord2f / glEvalPoint2 by hand; a texture-coordinate map
 * (the current texture coordinates stay as they were); a display list;
 * queries and errors. */
#include "common.h"

static GLfloat patch[4][4][3];

static void make_patch(void)
{
    int i, j;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            patch[i][j][0] = -1.5f + (GLfloat)i;
            patch[i][j][1] = -1.5f + (GLfloat)j;
            patch[i][j][2] = ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 2.0f : 0.0f;
            if (i == 0 && j == 3)
                patch[i][j][2] = -1.5f;
        }
}

static void view(int x, int y)
{
    glViewport(x, y, 128, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 2, 12);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -6);
    glRotatef(-55, 1, 0, 0);
    glRotatef(25, 0, 0, 1);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(256, 256);
    static const GLfloat corner_colors[2][2][4] = {
        {{1, 0, 0, 1}, {0, 1, 0, 1}}, {{0, 0, 1, 1}, {1, 1, 0, 1}}};
    static const GLfloat normals[2][2][3] = {
        {{0, 0, 1}, {0, 1, 0}}, {{1, 0, 0}, {0, 0, 1}}};
    static const GLfloat tex[2][2][2] = {{{0, 0}, {0, 1}}, {{1, 0}, {1, 1}}};
    static const GLdouble rational[3][2][4] = {
        {{-1, -1, 0, 1}, {-1, 1, 0, 1}},
        {{0, -2, 1.5, 2}, {0, 2, 1.5, 2}},
        {{1, -1, 0, 1}, {1, 1, 0, 1}}};
    static const GLfloat light_pos[4] = {1, 2, 3, 0};
    GLfloat f[64];
    GLint iv[4];
    GLuint list;
    int i, j;

    make_patch();
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 4, 0, 1, 3, 4, &patch[0][0][0]);
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 8, 2, &corner_colors[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    ct_check("map2");
    glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER, iv);
    ct_print_ints("map2 order", iv, 2);
    glGetMapfv(GL_MAP2_VERTEX_3, GL_DOMAIN, f);
    ct_print_floats("map2 domain", f, 4);
    glGetMapfv(GL_MAP2_VERTEX_3, GL_COEFF, f);
    ct_print_floats("map2 coeff (first 4 points)", f, 12);

    /* Lit, AUTO_NORMAL, filled. */
    view(0, 128);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    view(0, 128);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_AUTO_NORMAL);
    glMapGrid2f(12, 0, 1, 12, 0, 1);
    glEvalMesh2(GL_FILL, 0, 12, 0, 12);
    glGetIntegerv(GL_MAP2_GRID_SEGMENTS, iv);
    ct_print_ints("grid2 segments", iv, 2);
    glGetFloatv(GL_CURRENT_NORMAL, f);
    ct_print_floats("current normal after mesh", f, 3);

    /* The colour map on a line mesh and a point mesh (no lighting). */
    glDisable(GL_LIGHTING);
    glEnable(GL_MAP2_COLOR_4);
    view(128, 128);
    glMapGrid2f(8, 0, 1, 6, 0, 1);
    glEvalMesh2(GL_LINE, 0, 8, 0, 6);
    view(0, 0);
    glPointSize(2);
    glEvalMesh2(GL_POINT, 2, 8, 1, 6);
    glDisable(GL_MAP2_COLOR_4);

    /* A rational patch of orders 3 x 2, lit with AUTO_NORMAL. */
    view(128, 0);
    glEnable(GL_LIGHTING);
    glMap2d(GL_MAP2_VERTEX_4, 0, 1, 8, 3, 0, 1, 4, 2, &rational[0][0][0]);
    glEnable(GL_MAP2_VERTEX_4);
    glMapGrid2d(10, 0, 1, 3, 0, 1);
    glPushMatrix();
    glTranslatef(-0.6f, 0.6f, 0.5f);
    glScalef(0.6f, 0.6f, 0.6f);
    glEvalMesh2(GL_FILL, 0, 10, 0, 3);
    glPopMatrix();
    glDisable(GL_MAP2_VERTEX_4);

    /* A normal map instead of AUTO_NORMAL, by hand with glEvalCoord2f. */
    glDisable(GL_AUTO_NORMAL);
    glMap2f(GL_MAP2_NORMAL, 0, 1, 3, 2, 0, 1, 6, 2, &normals[0][0][0]);
    glEnable(GL_MAP2_NORMAL);
    glNormal3f(0, 0, -1);
    glPushMatrix();
    glTranslatef(0.7f, -0.5f, 0.5f);
    glScalef(0.3f, 0.3f, 0.3f);
    for (j = 0; j < 5; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= 5; i++) {
            glEvalCoord2f(i / 5.0f, j / 5.0f);
            glEvalCoord2f(i / 5.0f, (j + 1) / 5.0f);
        }
        glEnd();
    }
    glPopMatrix();
    glGetFloatv(GL_CURRENT_NORMAL, f);
    ct_print_floats("current normal after normal map", f, 3);
    glDisable(GL_MAP2_NORMAL);
    glDisable(GL_LIGHTING);

    /* glEvalPoint2 with a texture-coordinate map and a display list. */
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 2, 2, 0, 1, 4, 2, &tex[0][0][0]);
    glEnable(GL_MAP2_TEXTURE_COORD_2);
    glTexCoord4f(0.5f, 0.25f, 0.0f, 1.0f);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glColor3f(1, 0.5f, 0);
    glMapGrid2f(4, 0, 1, 4, 0, 1);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 4; i++)
        glEvalPoint2(i, i);
    glEnd();
    glEndList();
    view(128, 0);
    glDisable(GL_DEPTH_TEST);
    glCallList(list);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, f);
    ct_print_floats("current texcoord after eval", f, 4);
    glGetMapfv(GL_MAP2_TEXTURE_COORD_2, GL_COEFF, f);
    ct_print_floats("texcoord map coeff", f, 8);

    /* Errors. */
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 0, 12, 4, &patch[0][0][0]);
    ct_check("v1 == v2");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 31, &patch[0][0][0]);
    ct_check("vorder 31");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 2, 4, &patch[0][0][0]);
    ct_check("vstride 2");
    glMap2f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &patch[0][0][0]);
    ct_check("map1 target to glMap2");
    glMapGrid2f(4, 0, 1, 0, 0, 1);
    ct_check("grid2 vn 0");
    glEvalMesh2(GL_TRIANGLES, 0, 4, 0, 4);
    ct_check("mesh2 bad mode");
    glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER, iv);
    ct_print_ints("map2 order after errors", iv, 2);

    ct_finish(&win, out);
    return 0;
}
