/* tex_env: every texture environment mode (MODULATE, DECAL, BLEND, REPLACE,
 * ADD) with every base format (ALPHA, LUMINANCE, LUMINANCE_ALPHA, INTENSITY,
 * RGB, RGBA), each a quad with smooth vertex colours over a checkerboard
 * background (blending on, so alpha shows), plus some sized formats
 * (RGB5, RGBA4, R3_G3_B2, LUMINANCE4_ALPHA4, RGB5_A1) under REPLACE. */
#include "tex_common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(240, 160);
    GLenum modes[5] = {GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD};
    GLenum formats[6] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                         GL_INTENSITY, GL_RGB, GL_RGBA};
    GLenum sized[6] = {GL_RGB5, GL_RGBA4, GL_R3_G3_B2, GL_LUMINANCE4_ALPHA4,
                       GL_RGB5_A1, GL_RGBA2};
    GLfloat env_color[4] = {0.2f, 0.9f, 0.4f, 0.6f};
    unsigned char px[8 * 8 * 4];
    GLuint tex[12];
    int m, f;

    glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 240, 0, 160, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    /* Background stripes. */
    for (m = 0; m < 12; m++) {
        glColor3f(m % 2 ? 0.9f : 0.1f, 0.5f, m % 3 * 0.4f);
        glRecti(m * 20, 0, m * 20 + 10, 160);
    }
    tex_checker(px, 8, 8, 2);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(12, tex);
    for (f = 0; f < 12; f++) {
        glBindTexture(GL_TEXTURE_2D, tex[f]);
        glTexImage2D(GL_TEXTURE_2D, 0, f < 6 ? formats[f] : sized[f - 6], 8, 8,
                     0, GL_RGBA, GL_UNSIGNED_BYTE, px);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER,
                        f % 2 ? GL_LINEAR : GL_NEAREST);
    }
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (m = 0; m < 5; m++) {
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)modes[m]);
        for (f = 0; f < 6; f++) {
            float x = 4 + f * 39, y = 4 + m * 26;
            glBindTexture(GL_TEXTURE_2D, tex[f]);
            glBegin(GL_QUADS);
            glColor4f(1.0f, 0.8f, 0.2f, 0.9f); glTexCoord2f(0, 0); glVertex2f(x, y);
            glColor4f(0.2f, 0.6f, 1.0f, 0.5f); glTexCoord2f(1, 0); glVertex2f(x + 34, y);
            glColor4f(0.9f, 0.1f, 0.6f, 1.0f); glTexCoord2f(1, 1); glVertex2f(x + 34, y + 22);
            glColor4f(0.4f, 1.0f, 0.4f, 0.7f); glTexCoord2f(0, 1); glVertex2f(x, y + 22);
            glEnd();
        }
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    for (f = 0; f < 6; f++) {
        glBindTexture(GL_TEXTURE_2D, tex[6 + f]);
        glColor4f(1, 1, 1, 1);
        tex_quad(4 + f * 39, 134, 38 + f * 39, 156, 0, 0, 0, 1, 1);
    }
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
