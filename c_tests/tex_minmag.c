/* tex_minmag: minification and magnification filters that differ, on planes
 * that are magnified near the eye and minified far away, so each 2x2 quad's
 * level of detail picks the filter: NEAREST_MIPMAP_NEAREST / LINEAR,
 * LINEAR_MIPMAP_LINEAR / NEAREST, NEAREST / LINEAR and LINEAR / NEAREST
 * without mipmaps, and a 1D texture minified on a receding strip. */
#include "tex_common.h"

static void plane(float x0, float x1, float reps)
{
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(x0, -0.5f, -0.55f);
    glTexCoord2f(reps, 0); glVertex3f(x1, -0.5f, -0.55f);
    glTexCoord2f(reps, reps * 6); glVertex3f(x1, -0.5f, -40.0f);
    glTexCoord2f(0, reps * 6); glVertex3f(x0, -0.5f, -40.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(256, 160);
    GLenum mins[4] = {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST, GL_LINEAR};
    GLenum mags[4] = {GL_LINEAR, GL_NEAREST, GL_LINEAR, GL_NEAREST};
    unsigned char ramp[32 * 4];
    GLuint tex[5];
    int i, level, w;

    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glGenTextures(5, tex);
    for (i = 0; i < 4; i++) {
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        tex_upload_mipmaps(16);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)mins[i]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)mags[i]);
    }
    glBindTexture(GL_TEXTURE_1D, tex[4]);
    for (level = 0, w = 32; w >= 1; level++, w /= 2) {
        for (i = 0; i < w; i++) {
            ramp[4 * i] = (unsigned char)(i * 255 / w);
            ramp[4 * i + 1] = (unsigned char)(level * 40);
            ramp[4 * i + 2] = (unsigned char)(i % 2 ? 220 : 30);
            ramp[4 * i + 3] = 255;
        }
        glTexImage1D(GL_TEXTURE_1D, level, GL_RGBA, w, 0, GL_RGBA, GL_UNSIGNED_BYTE, ramp);
    }
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.3125, 0.3125, 0.5, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_TEXTURE_2D);
    for (i = 0; i < 4; i++) {
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        plane(-1.2f + i * 0.6f, -0.62f + i * 0.6f, 0.5f);
    }
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_1D);
    glBegin(GL_QUADS);
    glTexCoord1f(0); glVertex3f(-2.0f, 0.3f, -0.8f);
    glTexCoord1f(0); glVertex3f(2.0f, 0.3f, -0.8f);
    glTexCoord1f(30); glVertex3f(2.0f, 0.3f, -40.0f);
    glTexCoord1f(30); glVertex3f(-2.0f, 0.3f, -40.0f);
    glEnd();
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
