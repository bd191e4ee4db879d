/* tex_mipmap: mipmapped minification on planes receding to the horizon:
 * LINEAR_MIPMAP_LINEAR (left), NEAREST_MIPMAP_NEAREST (right), and below them
 * LINEAR_MIPMAP_NEAREST and NEAREST_MIPMAP_LINEAR; each level has its own
 * tint so the chosen level shows. Odd framebuffer height: quads are aligned
 * from the top. */
#include "tex_common.h"

static void floor_quad(float x0, float x1, float y, float reps)
{
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(x0, y, -0.6f);
    glTexCoord2f(reps, 0); glVertex3f(x1, y, -0.6f);
    glTexCoord2f(reps, reps * 12); glVertex3f(x1, y, -60.0f);
    glTexCoord2f(0, reps * 12); glVertex3f(x0, y, -60.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(300, 211);
    GLenum filters[4] = {GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_NEAREST,
                         GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR};
    GLuint tex[4];
    int i;

    glClearColor(0.2f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glGenTextures(4, tex);
    for (i = 0; i < 4; i++) {
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        tex_upload_mipmaps(32);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filters[i]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER,
                        i % 2 ? GL_NEAREST : GL_LINEAR);
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.35, 0.35, 0.5, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    floor_quad(-3.0f, -0.02f, -0.5f, 3.0f);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    floor_quad(0.02f, 3.0f, -0.5f, 3.0f);
    /* Ceilings with the other two filters. */
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    floor_quad(-3.0f, -0.02f, 0.5f, 2.0f);
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    floor_quad(0.02f, 3.0f, 0.5f, 2.0f);
    /* A rotated quad seen at an angle, trilinear. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTranslatef(0.0f, 0.0f, -3.0f);
    glRotatef(70.0f, 1.0f, 0.2f, 0.0f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    tex_quad(-0.4f, -0.4f, 0.4f, 0.4f, 0.0f, 0, 0, 5, 5);
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
