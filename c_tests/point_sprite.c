/* point_sprite: ARB_point_sprite. Textured sprites of sizes 1, 2, 2.5, 7, 16 and 33
 * at pixel centres, on pixel edges, on corners and at random sub-pixel positions,
 * with GL_COORD_REPLACE on unit 0 (a texture whose every texel differs, so the
 * orientation of s and t shows) through GL_MODULATE with smooth colours, GL_NEAREST
 * and GL_LINEAR; unit 0 replaced and unit 1 not (multitexture, unit 1's coordinates
 * per point); unit 1 replaced and unit 0 not; sprites without texturing (sizes
 * below one and fractional ones too); distance attenuation under a perspective
 * projection (w != 1), GL_NEAREST and GL_LINEAR; a mipmapped texture minified by small sprites; polygons drawn
 * as sprite points; a display list; legacy points after it all. Prints the queried
 * state, glPushAttrib's groups and the errors for bad input. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

#define W 512
#define H 640

static GLuint tex[3];

/* GL_POINT_SPRITE and each of the first two units' GL_COORD_REPLACE. */
static void print_state(const char *what)
{
    GLint replace[2], active;
    GLfloat f;
    GLboolean b;
    int u;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    for (u = 0; u < 2; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        glGetTexEnviv(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, &replace[u]);
    }
    glActiveTexture(active);
    glGetTexEnvfv(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, &f);
    glGetBooleanv(GL_POINT_SPRITE_ARB, &b);
    printf("%s: enabled %d (%d), coord replace %d %d (active unit %.1f)\n", what,
           glIsEnabled(GL_POINT_SPRITE_ARB), b, replace[0], replace[1], f);
}

static void set_replace(int unit, GLint on)
{
    glActiveTexture(GL_TEXTURE0 + unit);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, on);
    glActiveTexture(GL_TEXTURE0);
}

static void state_cases(void)
{
    GLint i = -1;
    GLfloat f = -1.0f;

    print_state("defaults");
    glGetIntegerv(GL_POINT_SPRITE_COORD_ORIGIN, &i);
    printf("GL_POINT_SPRITE_COORD_ORIGIN 0x%04X\n", i);
    ct_errors("defaults");
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, 2);
    ct_errors("GL_COORD_REPLACE 2");
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, -1);
    ct_errors("GL_COORD_REPLACE -1");
    glTexEnvf(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, 1.75f);
    ct_errors("GL_COORD_REPLACE 1.75");
    print_state("after 1.75");
    glTexEnvf(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, 0.5f);
    ct_errors("GL_COORD_REPLACE 0.5");
    print_state("after 0.5");
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE);
    print_state("unit 0 on");
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    ct_errors("glTexEnv(GL_POINT_SPRITE, GL_TEXTURE_ENV_MODE)");
    glTexEnvi(GL_TEXTURE_ENV, GL_COORD_REPLACE_ARB, GL_TRUE);
    ct_errors("glTexEnv(GL_TEXTURE_ENV, GL_COORD_REPLACE)");
    glGetTexEnviv(GL_POINT_SPRITE_ARB, GL_TEXTURE_ENV_MODE, &i);
    ct_errors("glGetTexEnviv(GL_POINT_SPRITE, GL_TEXTURE_ENV_MODE)");
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_COORD_REPLACE_ARB, &f);
    ct_errors("glGetTexEnvfv(GL_TEXTURE_ENV, GL_COORD_REPLACE)");
    glBegin(GL_POINTS);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_FALSE);
    glEnd();
    ct_errors("glTexEnv inside glBegin");
    glBegin(GL_POINTS);
    glEnable(GL_POINT_SPRITE_ARB);
    glEnd();
    ct_errors("glEnable inside glBegin");
    print_state("after the errors");

    glEnable(GL_POINT_SPRITE_ARB);
    ct_errors("glEnable(GL_POINT_SPRITE)");
    set_replace(1, GL_TRUE);
    print_state("enabled, unit 1 on");
    glPushAttrib(GL_POINT_BIT);
    glDisable(GL_POINT_SPRITE_ARB);
    set_replace(0, GL_FALSE);
    set_replace(1, GL_FALSE);
    print_state("GL_POINT_BIT pushed, then changed");
    glPopAttrib();
    print_state("GL_POINT_BIT popped");
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_POINT_SPRITE_ARB);
    set_replace(1, GL_FALSE);
    glPopAttrib();
    print_state("GL_ENABLE_BIT popped");
    glPushAttrib(GL_TEXTURE_BIT);
    set_replace(0, GL_FALSE);
    glDisable(GL_POINT_SPRITE_ARB);
    glPopAttrib();
    print_state("GL_TEXTURE_BIT popped");
    glDisable(GL_POINT_SPRITE_ARB);
    set_replace(0, GL_FALSE);
    set_replace(1, GL_FALSE);
    print_state("reset");
}

/* A texture whose every texel has its own colour (n x n, n a power of two). */
static void make_texture(GLuint name, int n, int seed)
{
    static unsigned char texels[64 * 64 * 4];
    int x, y;
    for (y = 0; y < n; y++)
        for (x = 0; x < n; x++) {
            unsigned char *t = texels + 4 * (y * n + x);
            int checker = ((x ^ y) & 1) != 0;
            t[0] = (unsigned char)(40 + x * 215 / n);
            t[1] = (unsigned char)(40 + y * 215 / n);
            t[2] = (unsigned char)(checker ? 230 : 30 + seed * 40);
            t[3] = (unsigned char)(checker ? 255 : 160);
        }
    glBindTexture(GL_TEXTURE_2D, name);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
}

static void filter(GLenum f, GLenum wrap)
{
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
}

static const float sizes[6] = {1.0f, 2.0f, 2.5f, 7.0f, 16.0f, 33.0f};

/* Sprites of each size at four kinds of position in 40 x 40 cells from (x0, y0):
 * a pixel centre, a vertical edge, a corner and a random offset. Unit 1's
 * coordinates vary per sprite. */
static void grid(float x0, float y0, unsigned *seed)
{
    static const float offsets[3][2] = {{0.5f, 0.5f}, {0.0f, 0.5f}, {0.0f, 0.0f}};
    int k, s;
    for (k = 0; k < 4; k++) {
        for (s = 0; s < 6; s++) {
            float dx = k < 3 ? offsets[k][0] : ct_randf(seed);
            float dy = k < 3 ? offsets[k][1] : ct_randf(seed);
            glPointSize(sizes[s]);
            glBegin(GL_POINTS);
            glColor4f(0.5f + s / 12.0f, 1.0f - k / 5.0f, 0.6f + s / 20.0f, 0.9f);
            glMultiTexCoord2f(GL_TEXTURE1, 0.1f + s / 7.0f, 0.2f + k / 5.0f);
            glTexCoord2f(0.3f, 0.7f);
            glVertex2f(x0 + 20.0f + 40.0f * s + dx, y0 + 20.0f + 40.0f * k + dy);
            glEnd();
        }
    }
}

/* Sizes below one pixel and fractional ones, untextured. */
static void small_sizes(float x0, float y0, unsigned *seed)
{
    static const float more[8] = {0.25f, 0.5f, 1.5f, 1.51f, 3.0f, 3.5f, 4.0f, 5.25f};
    int s, k;
    for (s = 0; s < 8; s++)
        for (k = 0; k < 4; k++) {
            float dx = ct_randf(seed), dy = ct_randf(seed);
            glPointSize(more[s]);
            glBegin(GL_POINTS);
            glColor3f(0.3f + s / 10.0f, 0.8f - k / 6.0f, 0.9f);
            glVertex2f(x0 + 6.0f + 12.0f * s + dx, y0 + 6.0f + 12.0f * k + dy);
            glEnd();
        }
}

static void ortho(void)
{
    ct_pixel_ortho(W, H);
}

/* Textured sprites under glFrustum with distance attenuation, in the viewport
 * (x, y, w, 160). */
static void attenuated(int x, int y, int w, unsigned *seed)
{
    GLfloat quadratic[3] = {0.0f, 0.0f, 0.02f};
    int i;
    glViewport(x, y, w, 160);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 30);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPointSize(40.0f);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quadratic);
    glPointParameterf(GL_POINT_SIZE_MAX, 30.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 24; i++) {
        float z = -1.5f - 0.45f * i;
        float sx = -0.85f + 0.3f * (i % 6) + 0.05f * ct_randf(seed);
        float sy = -0.8f + 0.4f * (i / 6) + 0.05f * ct_randf(seed);
        glColor3f(1.0f, 0.6f + (i % 4) / 10.0f, 0.5f + (i % 5) / 10.0f);
        glVertex3f(sx * -z, sy * -z, z);
    }
    glEnd();
    quadratic[0] = 1.0f;
    quadratic[2] = 0.0f;
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quadratic);
    glPointParameterf(GL_POINT_SIZE_MAX, 255.0f);
    ortho();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    unsigned seed = 12345;
    GLuint list;
    int i;

    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    state_cases();
    ortho();
    glGenTextures(3, tex);
    make_texture(tex[0], 8, 0);
    filter(GL_NEAREST, GL_REPEAT);
    glActiveTexture(GL_TEXTURE1);
    make_texture(tex[1], 4, 1);
    filter(GL_LINEAR, GL_REPEAT);
    glActiveTexture(GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    glEnable(GL_POINT_SPRITE_ARB);
    set_replace(0, GL_TRUE);
    glEnable(GL_TEXTURE_2D);

    /* Unit 0 replaced, GL_NEAREST, then GL_LINEAR clamped to the edge. */
    grid(0.0f, 0.0f, &seed);
    filter(GL_LINEAR, GL_CLAMP_TO_EDGE);
    grid(256.0f, 0.0f, &seed);

    /* Unit 0 replaced (GL_NEAREST), unit 1 not. */
    filter(GL_NEAREST, GL_REPEAT);
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    grid(0.0f, 168.0f, &seed);
    /* Unit 1 replaced, unit 0 not. */
    set_replace(0, GL_FALSE);
    set_replace(1, GL_TRUE);
    grid(256.0f, 168.0f, &seed);
    set_replace(1, GL_FALSE);
    set_replace(0, GL_TRUE);
    glActiveTexture(GL_TEXTURE1);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);

    /* Attenuated, perspective. */
    attenuated(0, 336, 160, &seed);
    filter(GL_LINEAR, GL_REPEAT);
    attenuated(164, 336, 90, &seed);
    filter(GL_NEAREST, GL_REPEAT);

    /* A mipmapped 64 x 64 texture, minified by sprites smaller than it. */
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    make_texture(tex[2], 64, 2);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (i = 0; i < 5; i++) {
        glPointSize(sizes[i + 1]);
        glBegin(GL_POINTS);
        glColor3f(1.0f, 1.0f, 1.0f);
        glVertex2f(20.5f + 36.0f * i, 530.25f);
        glVertex2f(20.0f + 36.0f * i, 570.0f);
        glEnd();
    }
    glBindTexture(GL_TEXTURE_2D, tex[0]);

    /* Polygons drawn as points are sprites too. */
    glPointSize(9.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glBegin(GL_TRIANGLES);
    glColor3f(0.9f, 0.9f, 0.4f);
    glVertex2f(220.5f, 530.5f);
    glVertex2f(270.0f, 530.0f);
    glVertex2f(245.25f, 560.75f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* A display list that turns sprites and coordinate replacement on. */
    glDisable(GL_POINT_SPRITE_ARB);
    set_replace(0, GL_FALSE);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glEnable(GL_POINT_SPRITE_ARB);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE);
    glPointSize(12.0f);
    glBegin(GL_POINTS);
    glColor3f(0.8f, 1.0f, 0.8f);
    glVertex2f(300.5f, 530.5f);
    glVertex2f(320.0f, 560.0f);
    glEnd();
    glEndList();
    print_state("after compiling the list");
    glCallList(list);
    print_state("after calling it");
    glDeleteLists(list, 1);

    /* Texturing off, sprites on. */
    glDisable(GL_TEXTURE_2D);
    grid(256.0f, 336.0f, &seed);
    small_sizes(350.0f, 520.0f, &seed);

    /* Legacy points: replacement on but sprites off. */
    glDisable(GL_POINT_SPRITE_ARB);
    glEnable(GL_TEXTURE_2D);
    for (i = 0; i < 4; i++) {
        glPointSize(sizes[i + 2]);
        glBegin(GL_POINTS);
        glColor3f(1.0f, 1.0f, 1.0f);
        glVertex2f(360.5f + 24.0f * i, 600.5f);
        glEnd();
    }
    ct_errors("at the end");
    ct_finish(&win, out);
    return 0;
}
