/* multitexture_pixels: pixel rectangles and bitmaps textured by a unit past the
 * first. A bitmap's fragments take each unit's raster texture coordinates; in
 * Mesa a glDrawPixels or glCopyPixels rectangle takes unit 0's only, the units
 * past it sampling at (0, 0). Unit 1 alone, then units 0 and 1, with NEAREST and
 * LINEAR textures. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

static GLubyte ramp[16 * 16];
static GLubyte white[16 * 8 * 4];
static GLubyte bits[16 * 2 * 8];

static void texture(GLuint name, GLenum filter, GLenum env)
{
    glBindTexture(GL_TEXTURE_2D, name);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)filter);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 16, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE,
                 ramp);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)env);
    glEnable(GL_TEXTURE_2D);
}

/* A bitmap and a pixel rectangle at row y of the window, unit 1 at (s, t). */
static void draw_row(float y, float s, float t)
{
    glMultiTexCoord2f(GL_TEXTURE0, 0.6f, 0.3f);
    glMultiTexCoord2f(GL_TEXTURE1, s, t);
    glRasterPos2f(-0.9f, y);
    glBitmap(16, 8, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    glRasterPos2f(-0.4f, y);
    glDrawPixels(16, 8, GL_RGBA, GL_UNSIGNED_BYTE, white);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(64, 64);
    GLuint tex[2];
    int i, j;
    for (j = 0; j < 16; j++)
        for (i = 0; i < 16; i++)
            ramp[j * 16 + i] = (GLubyte)(20 + i * 14 + j);
    memset(white, 255, sizeof white);
    memset(bits, 0xFF, sizeof bits);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glGenTextures(2, tex);
    glColor3f(1.0f, 0.8f, 0.6f);

    /* Unit 1 alone: NEAREST with GL_REPLACE, then LINEAR with GL_MODULATE. */
    glActiveTexture(GL_TEXTURE1);
    texture(tex[1], GL_NEAREST, GL_REPLACE);
    draw_row(0.6f, 0.5f, 0.5f);
    texture(tex[1], GL_LINEAR, GL_MODULATE);
    draw_row(0.3f, 0.9f, 0.1f);

    /* Units 0 and 1: a glDrawPixels rectangle and a glCopyPixels copy of it. */
    glActiveTexture(GL_TEXTURE0);
    texture(tex[0], GL_NEAREST, GL_MODULATE);
    glMultiTexCoord2f(GL_TEXTURE0, 0.6f, 0.3f);
    glMultiTexCoord2f(GL_TEXTURE1, 0.7f, 0.7f);
    glRasterPos2f(-0.4f, -0.2f);
    glDrawPixels(16, 8, GL_RGBA, GL_UNSIGNED_BYTE, white);
    glRasterPos2f(0.3f, -0.8f);
    glCopyPixels(0, 0, 20, 20, GL_COLOR);
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
