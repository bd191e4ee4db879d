/* tex_minmag_clamp: GL_CLAMP (llvmpipe's float sampler) with minification and
 * magnification filters that differ, on planes crossing from magnified to
 * minified with texture coordinates outside [0, 1]: where an 8-pixel vector of
 * llvmpipe holds both kinds of pixels, its nearest pixels are sampled by the
 * linear filter with 0/1 weights, which shows the border colour outside the
 * image. */
#include "tex_common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(256, 160);
    GLfloat border[4] = {1.0f, 0.0f, 0.0f, 1.0f};
    GLenum mins[4] = {GL_LINEAR, GL_NEAREST, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_NEAREST};
    GLenum mags[4] = {GL_NEAREST, GL_LINEAR, GL_NEAREST, GL_LINEAR};
    GLuint tex[4];
    int i;

    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glGenTextures(4, tex);
    for (i = 0; i < 4; i++) {
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        tex_upload_mipmaps(8);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)mins[i]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)mags[i]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.3125, 0.3125, 0.5, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (i = 0; i < 4; i++) {
        float x0 = -1.2f + i * 0.6f, x1 = x0 + 0.58f;
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        glBegin(GL_QUADS);
        glTexCoord2f(-1.0f, -0.3f); glVertex3f(x0, -0.5f, -0.55f);
        glTexCoord2f(2.0f, -0.3f); glVertex3f(x1, -0.5f, -0.55f);
        glTexCoord2f(2.0f, 8.0f); glVertex3f(x1, -0.5f, -30.0f);
        glTexCoord2f(-1.0f, 8.0f); glVertex3f(x0, -0.5f, -30.0f);
        glEnd();
    }
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
