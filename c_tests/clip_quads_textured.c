/* clip_quads_textured: textured GL_QUADS in runs where one clipped quad decides
 * how Mesa splits the others (as in clip_quads), and what ends such a run: a
 * texture bound, a texture parameter or image changed, texturing turned off.
 * The texture's texels differ and it is filtered linearly, and each quad is
 * skewed, so the two ways of cutting a quad sample different colours. */
#include "common.h"

#define TEX 8

static void texture_image(GLubyte *texels, int seed)
{
    int s, t;
    for (t = 0; t < TEX; t++) {
        for (s = 0; s < TEX; s++) {
            GLubyte *p = texels + 4 * (t * TEX + s);
            p[0] = (GLubyte)((s * 37 + t * 11 + seed * 50) & 255);
            p[1] = (GLubyte)((t * 31 + seed * 90) & 255);
            p[2] = (GLubyte)(((s ^ t) * 29 + 40) & 255);
            p[3] = 255;
        }
    }
}

static GLuint make_texture(int seed)
{
    GLubyte texels[4 * TEX * TEX];
    GLuint name;
    texture_image(texels, seed);
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    return name;
}

/* One skewed 16-pixel quad at (x, y), in a glBegin/glEnd of its own unless
 * `inside` (then the caller's glBegin(GL_QUADS) is open). */
static void quad(float x, float y, int inside)
{
    static const float corners[4][2] = {{1, 1}, {14, 2}, {15, 15}, {2, 13}};
    static const float coords[4][2] = {{0.05f, 0.1f}, {0.9f, 0.0f}, {1.0f, 0.95f}, {0.0f, 0.8f}};
    static const float colors[4][3] = {
        {1.0f, 0.6f, 0.6f}, {0.6f, 1.0f, 0.7f}, {0.7f, 0.7f, 1.0f}, {1.0f, 1.0f, 0.5f}};
    int k;
    if (!inside)
        glBegin(GL_QUADS);
    for (k = 0; k < 4; k++) {
        glColor3fv(colors[k]);
        glTexCoord2fv(coords[k]);
        glVertex2f(x + corners[k][0], y + corners[k][1]);
    }
    if (!inside)
        glEnd();
}

/* Row `row` (20 pixels high) of 20 quads each in its own glBegin/glEnd, the
 * first crossing the right side; `between(i)` runs before quad i > 0. */
static void row_of_quads(int row, void (*between)(int))
{
    int i;
    for (i = 0; i < 20; i++) {
        if (i > 0 && between)
            between(i);
        quad(i == 0 ? 312.0f : (float)i * 16.0f, (float)row * 20.0f, 0);
    }
}

static GLuint textures[2];

static void bind_other(int i)
{
    glBindTexture(GL_TEXTURE_2D, textures[i % 2]);
}

static void bind_same(int i)
{
    (void)i;
    glBindTexture(GL_TEXTURE_2D, textures[0]);
}

static void wrap_changes(int i)
{
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, i % 2 ? GL_CLAMP : GL_REPEAT);
}

static void wrap_stays(int i)
{
    (void)i;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
}

static void image_changes(int i)
{
    GLubyte texels[4 * TEX * TEX];
    texture_image(texels, i);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, TEX, TEX / 2, GL_RGBA, GL_UNSIGNED_BYTE, texels);
}

static void texturing_toggles(int i)
{
    if (i % 2)
        glDisable(GL_TEXTURE_2D);
    else
        glEnable(GL_TEXTURE_2D);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 400);
    int i;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    textures[1] = make_texture(1);
    textures[0] = make_texture(0);
    glEnable(GL_TEXTURE_2D);
    ct_pixel_projection(0, 0, 320, 400);

    /* Row 0: each quad alone, nothing between them (one run: the first quad's
     * clipping splits them all one way). */
    row_of_quads(0, NULL);
    /* Row 1: the same in GL_REPLACE. */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    row_of_quads(1, NULL);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    /* Rows 2-7: what comes between the quads. */
    row_of_quads(2, bind_other);
    row_of_quads(3, bind_same);
    row_of_quads(4, wrap_changes);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    row_of_quads(5, wrap_stays);
    row_of_quads(6, image_changes);
    row_of_quads(7, texturing_toggles);
    glEnable(GL_TEXTURE_2D);
    /* Row 8: twenty quads in one glBegin/glEnd, the last one clipped; row 9:
     * twenty unclipped, split the other way. */
    glBegin(GL_QUADS);
    for (i = 0; i < 20; i++)
        quad(i == 19 ? 312.0f : (float)i * 16.0f, 160.0f, 1);
    glEnd();
    glBegin(GL_QUADS);
    for (i = 0; i < 20; i++)
        quad((float)i * 16.0f, 180.0f, 1);
    glEnd();
    /* Rows 10-14: 1100 quads in one glBegin/glEnd over 100 places, the last
     * one clipped: Mesa decides per 4096 vertices (1024 quads). */
    glBegin(GL_QUADS);
    for (i = 0; i < 1100; i++) {
        int place = i % 100;
        float x = (float)(place % 20) * 16.0f, y = 200.0f + (float)(place / 20) * 20.0f;
        quad(i == 1099 ? 312.0f : x, y, 1);
    }
    glEnd();
    /* Rows 15-19: the same 1100 quads, each in its own glBegin/glEnd: one run. */
    for (i = 0; i < 1100; i++) {
        int place = i % 100;
        float x = (float)(place % 20) * 16.0f, y = 300.0f + (float)(place / 20) * 20.0f;
        quad(i == 1099 ? 312.0f : x, y, 0);
    }

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
