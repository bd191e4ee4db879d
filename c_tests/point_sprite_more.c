/* point_sprite_more: point sprites (ARB_point_sprite) with the rest of the pipeline.
 * 300 random sprites of random sizes (0.3 to 40) at random positions through
 * GL_REPLACE, GL_DECAL and GL_BLEND; sprites cut by the scissor rectangle and by the
 * framebuffer's edges; flat shading; the depth test against a ramp; fog and the
 * secondary colour; the float sampling path (GL_CLAMP, minification GL_LINEAR,
 * magnification GL_NEAREST); a 3D texture and a q != 1 on a replaced unit; the
 * texture matrix and texture-coordinate generation (which replacement overrides);
 * vertex arrays; sizes clamped by GL_POINT_SIZE_MIN / MAX and by the largest point
 * (300); GL_POINT_SMOOTH, which sprites ignore. Prints the errors. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

#define W 400
#define H 400

static void texture_2d(int n)
{
    static unsigned char texels[32 * 32 * 4];
    int x, y;
    for (y = 0; y < n; y++)
        for (x = 0; x < n; x++) {
            unsigned char *t = texels + 4 * (y * n + x);
            t[0] = (unsigned char)(255 - x * 200 / n);
            t[1] = (unsigned char)(30 + ((x + 2 * y) % 5) * 50);
            t[2] = (unsigned char)(40 + y * 210 / n);
            t[3] = (unsigned char)(((x ^ y) & 1) ? 255 : 90);
        }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
}

static void texture_3d(void)
{
    static unsigned char texels[4 * 4 * 4 * 3];
    int i;
    for (i = 0; i < 4 * 4 * 4; i++) {
        texels[3 * i + 0] = (unsigned char)(i * 4);
        texels[3 * i + 1] = (unsigned char)(255 - i * 3);
        texels[3 * i + 2] = (unsigned char)((i % 4) * 60);
    }
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 4, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

static void filters(GLenum min, GLenum mag, GLenum wrap)
{
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mag);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
}

/* n random sprites in the rectangle (x, y, w, h), sizes from lo to hi. */
static void random_sprites(unsigned *seed, int n, float x, float y, float w, float h,
                           float lo, float hi)
{
    int i;
    for (i = 0; i < n; i++) {
        float size = ct_rand_range(seed, lo, hi);
        float px = ct_rand_range(seed, x, x + w), py = ct_rand_range(seed, y, y + h);
        glPointSize(size);
        glBegin(GL_POINTS);
        glColor4f(ct_randf(seed), ct_randf(seed), ct_randf(seed), 0.5f + ct_randf(seed) / 2);
        glVertex3f(px, py, ct_rand_range(seed, -0.9f, 0.9f));
        glEnd();
    }
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    unsigned seed = 777;
    GLuint tex[3];
    GLfloat env[4] = {0.2f, 0.9f, 0.4f, 0.7f};
    GLfloat fog[4] = {0.6f, 0.3f, 0.8f, 1.0f};
    GLfloat plane[4] = {0.05f, 0.0f, 0.0f, 0.0f};
    static GLfloat positions[40 * 2], colors[40 * 3];
    int i;

    glClearColor(0.05f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ct_pixel_ortho(W, H);
    glGenTextures(3, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    texture_2d(16);
    filters(GL_NEAREST, GL_NEAREST, GL_REPEAT);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_POINT_SPRITE_ARB);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env);

    /* Random sprites through three environments. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    random_sprites(&seed, 100, 0, 0, 130, 130, 0.3f, 40.0f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    random_sprites(&seed, 100, 135, 0, 130, 130, 0.3f, 40.0f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
    random_sprites(&seed, 100, 270, 0, 130, 130, 0.3f, 40.0f);
    glDisable(GL_BLEND);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    /* The scissor rectangle and the framebuffer's edges cut sprites. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(20, 150, 60, 50);
    random_sprites(&seed, 30, 10, 140, 80, 70, 4.0f, 30.0f);
    glDisable(GL_SCISSOR_TEST);
    glPointSize(31.0f);
    glBegin(GL_POINTS);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(1.25f, 200.5f);
    glVertex2f(399.0f, 220.0f);
    glVertex2f(200.5f, 399.75f);
    glVertex2f(250.0f, 0.25f);
    glEnd();

    /* Flat shading; the depth test against a ramp. */
    glShadeModel(GL_FLAT);
    random_sprites(&seed, 10, 100, 140, 60, 60, 5.0f, 20.0f);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glColor3f(0.3f, 0.3f, 0.3f);
    glVertex3f(170, 140, -1);
    glVertex3f(260, 140, 1);
    glVertex3f(260, 210, 1);
    glVertex3f(170, 210, -1);
    glEnd();
    glEnable(GL_TEXTURE_2D);
    random_sprites(&seed, 20, 170, 140, 90, 70, 6.0f, 24.0f);
    glDisable(GL_DEPTH_TEST);

    /* Fog and the secondary colour. */
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 2.0f);
    glFogfv(GL_FOG_COLOR, fog);
    glEnable(GL_COLOR_SUM);
    glSecondaryColor3f(0.3f, 0.0f, 0.2f);
    random_sprites(&seed, 20, 270, 140, 120, 70, 4.0f, 26.0f);
    glDisable(GL_COLOR_SUM);
    glDisable(GL_FOG);

    /* The float path: GL_CLAMP, minified linearly, magnified nearest; a texture
     * bigger than the small sprites. */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    texture_2d(32);
    filters(GL_LINEAR, GL_NEAREST, GL_CLAMP);
    random_sprites(&seed, 30, 0, 220, 130, 80, 3.0f, 45.0f);

    /* A 3D texture on a replaced unit (r is 0), with q != 1 and a texture
     * matrix and generation on unit 0 that replacement overrides. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glMatrixMode(GL_TEXTURE);
    glRotatef(30.0f, 0, 0, 1);
    glMatrixMode(GL_MODELVIEW);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
    glEnable(GL_TEXTURE_GEN_S);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_3D, tex[2]);
    texture_3d();
    glEnable(GL_TEXTURE_3D);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE);
    glActiveTexture(GL_TEXTURE0);
    for (i = 0; i < 12; i++) {
        glPointSize(4.0f + 3.0f * i);
        glBegin(GL_POINTS);
        glColor3f(1.0f, 0.9f, 0.8f);
        glTexCoord4f(0.2f, 0.4f, 0.6f, 2.0f);
        glMultiTexCoord4f(GL_TEXTURE1, 0.7f, 0.1f, 0.9f, 0.5f);
        glVertex2f(150.5f + 20.0f * (i % 6) + (i > 5 ? 0.25f : 0.0f), 240.0f + 40.0f * (i / 6));
        glEnd();
    }
    glDisable(GL_TEXTURE_GEN_S);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glActiveTexture(GL_TEXTURE1);
    glDisable(GL_TEXTURE_3D);
    glActiveTexture(GL_TEXTURE0);

    /* Vertex arrays. */
    for (i = 0; i < 40; i++) {
        positions[2 * i + 0] = 290.0f + (i % 8) * 13.0f + ct_randf(&seed);
        positions[2 * i + 1] = 230.0f + (i / 8) * 13.0f + ct_randf(&seed);
        colors[3 * i + 0] = ct_randf(&seed);
        colors[3 * i + 1] = 1.0f;
        colors[3 * i + 2] = ct_randf(&seed);
    }
    glPointSize(11.5f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, positions);
    glColorPointer(3, GL_FLOAT, 0, colors);
    glDrawArrays(GL_POINTS, 0, 40);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);

    /* Sizes clamped by GL_POINT_SIZE_MIN / MAX and by the largest point. */
    glPointParameterf(GL_POINT_SIZE_MIN, 6.5f);
    glPointSize(2.0f);
    glBegin(GL_POINTS);
    glColor3f(0.9f, 0.5f, 0.1f);
    glVertex2f(20.5f, 330.5f);
    glEnd();
    glPointParameterf(GL_POINT_SIZE_MIN, 0.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 13.25f);
    glPointSize(50.0f);
    glBegin(GL_POINTS);
    glVertex2f(50.0f, 330.0f);
    glEnd();
    /* GL_POINT_SMOOTH does nothing to sprites. */
    glEnable(GL_POINT_SMOOTH);
    glPointSize(9.5f);
    glBegin(GL_POINTS);
    glColor3f(0.4f, 1.0f, 0.6f);
    glVertex2f(15.5f, 380.5f);
    glVertex2f(35.0f, 381.0f);
    glVertex2f(55.3f, 379.8f);
    glEnd();
    glDisable(GL_POINT_SMOOTH);
    glPointParameterf(GL_POINT_SIZE_MAX, 1000.0f);
    glPointSize(300.0f);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_SCISSOR_TEST);
    glScissor(80, 310, 300, 90);
    glBegin(GL_POINTS);
    glColor4f(0.2f, 0.4f, 0.9f, 1.0f);
    glVertex2f(230.3f, 300.6f);
    glEnd();
    glDisable(GL_SCISSOR_TEST);
    ct_errors("at the end");
    ct_finish(&win, out);
    return 0;
}
