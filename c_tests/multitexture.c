/* multitexture: GL 1.3's texture units (ARB_multitexture). Four units texture
 * at once, each with its own texture, environment, texture matrix and texgen:
 * triangles from immediate mode (glMultiTexCoord), from vertex arrays (one
 * coordinate array per unit, glClientActiveTexture) and from a display list
 * (glActiveTexture compiled), lines and points, and a pixel rectangle with
 * each unit's raster texture coordinates; units left disabled or incomplete are
 * skipped. Then the per-unit state on stdout: enables, bindings, current and
 * raster coordinates, matrix stacks, glPushAttrib / glPopAttrib of every unit,
 * and the errors. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

static GLuint tex[4];

static void make_textures(void)
{
    static GLubyte checker[8 * 8 * 3], gradient[16 * 16], stripe[8 * 4], spot[4 * 4 * 4];
    int i, j;
    for (j = 0; j < 8; j++)
        for (i = 0; i < 8; i++) {
            GLubyte *p = checker + 3 * (j * 8 + i);
            int on = (i + j) & 1;
            p[0] = (GLubyte)(on ? 230 : 60);
            p[1] = (GLubyte)(on ? 200 : 90 + i * 10);
            p[2] = (GLubyte)(on ? 80 : 180);
        }
    for (j = 0; j < 16; j++)
        for (i = 0; i < 16; i++)
            gradient[j * 16 + i] = (GLubyte)(40 + i * 12 + j * 2);
    for (i = 0; i < 8; i++) {
        stripe[4 * i + 0] = (GLubyte)(i * 32);
        stripe[4 * i + 1] = (GLubyte)(255 - i * 30);
        stripe[4 * i + 2] = (GLubyte)(100);
        stripe[4 * i + 3] = (GLubyte)(i & 1 ? 255 : 90);
    }
    for (i = 0; i < 16; i++) {
        spot[4 * i + 0] = (GLubyte)(i * 16);
        spot[4 * i + 1] = (GLubyte)(128);
        spot[4 * i + 2] = (GLubyte)(255 - i * 16);
        spot[4 * i + 3] = (GLubyte)(200);
    }
    glGenTextures(4, tex);

    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);

    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 16, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE,
                 gradient);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);

    /* Unit 2: a 1D texture from texgen, blended with a constant colour. */
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_1D, tex[2]);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, stripe);
    {
        static const GLfloat plane[4] = {0.35f, 0.1f, 0.0f, 0.5f};
        static const GLfloat blend[4] = {0.1f, 0.2f, 0.9f, 1.0f};
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
        glEnable(GL_TEXTURE_GEN_S);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, blend);
    }
    glEnable(GL_TEXTURE_1D);

    /* Unit 3: an RGBA texture added, through a rotated texture matrix. */
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, spot);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glMatrixMode(GL_TEXTURE);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glScalef(2.0f, 2.0f, 1.0f);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_TEXTURE_2D);

    /* Unit 5: enabled but incomplete (no image): skipped. */
    glActiveTexture(GL_TEXTURE5);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
}

static void quad_immediate(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.9f, 0.8f);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 0);
    glMultiTexCoord2f(GL_TEXTURE1, 0, 0);
    glMultiTexCoord2f(GL_TEXTURE3, 0, 0);
    glVertex2f(x0, y0);
    glColor3f(0.8f, 1.0f, 0.9f);
    glMultiTexCoord2f(GL_TEXTURE0, 2, 0);
    glMultiTexCoord2f(GL_TEXTURE1, 1, 0);
    glMultiTexCoord2f(GL_TEXTURE3, 1, 0);
    glVertex2f(x1, y0);
    glColor3f(0.9f, 0.8f, 1.0f);
    glMultiTexCoord2f(GL_TEXTURE0, 2, 2);
    glMultiTexCoord2f(GL_TEXTURE1, 1, 1);
    glMultiTexCoord2f(GL_TEXTURE3, 1, 1);
    glVertex2f(x1, y1);
    glColor3f(1.0f, 1.0f, 1.0f);
    glTexCoord2f(0, 2); /* unit 0, as glMultiTexCoord(GL_TEXTURE0) */
    glMultiTexCoord2fv(GL_TEXTURE1, (const GLfloat[]){0.0f, 1.0f});
    /* Two components, as the other vertices give: one that gives four after two is
     * drawn otherwise by Mesa from a display list (its list compiler widens the
     * attribute mid-batch and the other units' coordinates come out changed), a
     * quirk not reproduced. */
    glMultiTexCoord2d(GL_TEXTURE3, 0.0, 1.0);
    glVertex2f(x0, y1);
    glEnd();
}

static void print_unit_state(const char *when)
{
    int u;
    printf("%s:\n", when);
    for (u = 0; u < 8; u++) {
        GLint binding1, binding2, depth;
        GLfloat coords[4], raster[4];
        char label[64];
        glActiveTexture(GL_TEXTURE0 + u);
        glGetIntegerv(GL_TEXTURE_BINDING_1D, &binding1);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &binding2);
        glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &depth);
        glGetFloatv(GL_CURRENT_TEXTURE_COORDS, coords);
        glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, raster);
        printf("  unit %d: 1D %d 2D %d gen_s %d bound 1D %d 2D %d stack %d\n", u,
               glIsEnabled(GL_TEXTURE_1D), glIsEnabled(GL_TEXTURE_2D),
               glIsEnabled(GL_TEXTURE_GEN_S), binding1, binding2, depth);
        snprintf(label, sizeof label, "  unit %d current", u);
        ct_print_floats(label, coords, 4);
        snprintf(label, sizeof label, "  unit %d raster", u);
        ct_print_floats(label, raster, 4);
    }
    glActiveTexture(GL_TEXTURE0);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(160, 120);
    GLint v;
    GLuint list;
    static const GLfloat positions[] = {-0.9f, 0.1f, -0.1f, 0.1f, -0.1f, 0.9f, -0.9f, 0.9f};
    static const GLfloat coords0[] = {0, 0, 3, 0, 3, 3, 0, 3};
    static const GLfloat coords1[] = {0.1f, 0.1f, 0.9f, 0.0f, 1.0f, 1.0f, 0.0f, 0.8f};
    static const GLfloat coords3[] = {0, 0, 0.5f, 0, 0.5f, 0.5f, 0, 0.5f};
    static const GLubyte pixels[4 * 6 * 4] = {
        255, 255, 255, 255, 200, 200, 200, 255, 150, 150, 150, 255, 100, 100, 100, 255,
        255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255,
        128, 128, 128, 255, 64, 64, 64, 255, 32, 32, 32, 255, 16, 16, 16, 255,
        255, 255, 255, 255, 200, 200, 200, 255, 150, 150, 150, 255, 100, 100, 100, 255,
        255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255,
        128, 128, 128, 255, 64, 64, 64, 255, 32, 32, 32, 255, 16, 16, 16, 255};

    glGetIntegerv(GL_MAX_TEXTURE_UNITS, &v);
    printf("GL_MAX_TEXTURE_UNITS %d\n", v);
    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    make_textures();

    /* Immediate mode, bottom left. */
    quad_immediate(-0.95f, -0.95f, -0.05f, -0.05f);

    /* Vertex arrays, top left: one coordinate array per unit. */
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, positions);
    glClientActiveTexture(GL_TEXTURE0);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, coords0);
    glClientActiveTexture(GL_TEXTURE1);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, coords1);
    glClientActiveTexture(GL_TEXTURE3);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, coords3);
    glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &v);
    printf("GL_CLIENT_ACTIVE_TEXTURE 0x%X, its array on %d\n", v,
           glIsEnabled(GL_TEXTURE_COORD_ARRAY));
    glColor3f(1.0f, 1.0f, 1.0f);
    glDrawArrays(GL_QUADS, 0, 4);
    glClientActiveTexture(GL_TEXTURE2);
    printf("unit 2's array on %d\n", glIsEnabled(GL_TEXTURE_COORD_ARRAY));
    glClientActiveTexture(GL_TEXTURE0);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE1);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE3);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);

    /* A display list, bottom right: unit 1 switched to GL_ADD inside it. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glActiveTexture(GL_TEXTURE0);
    quad_immediate(0.05f, -0.95f, 0.95f, -0.05f);
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEndList();
    glGetIntegerv(GL_ACTIVE_TEXTURE, &v);
    printf("after glEndList GL_ACTIVE_TEXTURE 0x%X\n", v);
    glCallList(list);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &v);
    printf("after glCallList GL_ACTIVE_TEXTURE 0x%X\n", v);
    glActiveTexture(GL_TEXTURE0);

    /* Lines and points, top right, with units 0 and 1 (2 and 3 off). */
    glActiveTexture(GL_TEXTURE2);
    glDisable(GL_TEXTURE_1D);
    glActiveTexture(GL_TEXTURE3);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glLineWidth(3.0f);
    glBegin(GL_LINES);
    glMultiTexCoord2f(GL_TEXTURE0, 0.0f, 0.1f);
    glMultiTexCoord2f(GL_TEXTURE1, 0.0f, 0.5f);
    glVertex2f(0.1f, 0.2f);
    glMultiTexCoord2f(GL_TEXTURE0, 4.0f, 0.3f);
    glMultiTexCoord4f(GL_TEXTURE1, 2.0f, 1.0f, 0.0f, 2.0f);
    glVertex2f(0.9f, 0.35f);
    glEnd();
    glPointSize(6.0f);
    glBegin(GL_POINTS);
    glMultiTexCoord2f(GL_TEXTURE0, 0.3f, 0.3f);
    glMultiTexCoord2f(GL_TEXTURE1, 0.9f, 0.2f);
    glVertex2f(0.2f, 0.8f);
    glMultiTexCoord2f(GL_TEXTURE0, 0.6f, 0.1f);
    glMultiTexCoord2f(GL_TEXTURE1, 0.1f, 0.7f);
    glVertex2f(0.4f, 0.8f);
    glEnd();

    /* A pixel rectangle textured by units 0 and 1: unit 0 at its raster coordinates,
     * unit 1 (in Mesa) at (0, 0) whatever its own. */
    glMultiTexCoord2f(GL_TEXTURE0, 0.7f, 0.2f);
    glMultiTexCoord2f(GL_TEXTURE1, 0.25f, 0.75f);
    glRasterPos2f(0.6f, 0.6f);
    glDrawPixels(4, 6, GL_RGBA, GL_UNSIGNED_BYTE, pixels);

    /* glMultiTexCoord's unit past GL_TEXTURE7 wraps, as in Mesa. */
    glMultiTexCoord3f(GL_TEXTURE0 + 9, 0.5f, 0.25f, 0.125f);

    print_unit_state("state");
    glActiveTexture(GL_TEXTURE2);
    glPushAttrib(GL_TEXTURE_BIT | GL_ENABLE_BIT | GL_CURRENT_BIT);
    glActiveTexture(GL_TEXTURE6);
    glEnable(GL_TEXTURE_1D);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glMultiTexCoord1i(GL_TEXTURE6, 3);
    glActiveTexture(GL_TEXTURE1);
    glDisable(GL_TEXTURE_2D);
    glMatrixMode(GL_TEXTURE);
    glPushMatrix();
    glMatrixMode(GL_MODELVIEW);
    print_unit_state("changed");
    glPopAttrib();
    glGetIntegerv(GL_ACTIVE_TEXTURE, &v);
    printf("after glPopAttrib GL_ACTIVE_TEXTURE 0x%X\n", v);
    print_unit_state("restored");
    /* GL_TEXTURE_BIT alone restores every unit's enables, the cube map's too. */
    glActiveTexture(GL_TEXTURE7);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glEnable(GL_TEXTURE_GEN_T);
    glPushAttrib(GL_TEXTURE_BIT);
    glDisable(GL_TEXTURE_CUBE_MAP);
    glDisable(GL_TEXTURE_GEN_T);
    glPopAttrib();
    printf("unit 7 after GL_TEXTURE_BIT: cube map %d gen_t %d\n",
           glIsEnabled(GL_TEXTURE_CUBE_MAP), glIsEnabled(GL_TEXTURE_GEN_T));
    glDisable(GL_TEXTURE_CUBE_MAP);
    glDisable(GL_TEXTURE_GEN_T);
    glActiveTexture(GL_TEXTURE0);

    ct_check("before errors");
    glActiveTexture(GL_TEXTURE0 + 200);
    ct_check("glActiveTexture(GL_TEXTURE0 + 200)");
    glActiveTexture(GL_TEXTURE0 - 1);
    ct_check("glActiveTexture(GL_TEXTURE0 - 1)");
    glClientActiveTexture(GL_TEXTURE0 + 8);
    ct_check("glClientActiveTexture(GL_TEXTURE8)");
    glBegin(GL_POINTS);
    glActiveTexture(GL_TEXTURE1);
    glEnd();
    ct_check("glActiveTexture inside glBegin");
    glGetIntegerv(GL_ACTIVE_TEXTURE, &v);
    printf("GL_ACTIVE_TEXTURE 0x%X\n", v);
    ct_finish(&win, out);
    return 0;
}
