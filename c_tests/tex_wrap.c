/* tex_wrap: the wrap modes (REPEAT, CLAMP, CLAMP_TO_EDGE, CLAMP_TO_BORDER) for
 * S and T, mixed, with NEAREST and LINEAR filtering and a border colour, over
 * texture coordinates from -1 to 2; a 6x5 (non-power-of-two) texture; and a
 * texture specified with a one-texel border (Mesa strips it). */
#include "tex_common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(256, 200);
    GLenum wraps[4] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER};
    GLfloat border[4] = {0.9f, 0.2f, 0.7f, 0.5f};
    unsigned char px[10 * 10 * 4];
    GLuint tex[3];
    int s, t, f;

    glClearColor(0.1f, 0.2f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glGenTextures(3, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    tex_upload_checker(4, 4, 2);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    tex_upload_checker(6, 5, 3);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    tex_checker(px, 10, 10, 5);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 10, 10, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 200, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    for (f = 0; f < 2; f++) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, f ? GL_LINEAR : GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, f ? GL_LINEAR : GL_NEAREST);
        for (s = 0; s < 4; s++) {
            for (t = 0; t < 4; t++) {
                float x = 2 + (f * 4 + s) * 31.5f, y = 2 + t * 31;
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)wraps[s]);
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)wraps[t]);
                tex_quad(x, y, x + 29, y + 29, 0, -1.0f, -1.0f, 2.0f, 2.0f);
            }
        }
    }
    /* Non-power-of-two, repeat and edge, linear. */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    tex_quad(2, 128, 62, 196, 0, -0.6f, -0.3f, 2.2f, 1.9f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    tex_quad(66, 128, 126, 196, 0, -0.6f, -0.3f, 2.2f, 1.9f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    tex_quad(130, 128, 160, 196, 0, -0.6f, -0.3f, 2.2f, 1.9f);
    /* Bordered texture: clamp shows the border colour (the border texels are
     * dropped). */
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
    tex_quad(164, 128, 224, 196, 0, -0.2f, -0.2f, 1.2f, 1.2f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    tex_quad(228, 128, 254, 196, 0, -0.2f, -0.2f, 1.2f, 1.2f);
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
