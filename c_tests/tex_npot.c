/* tex_npot: ARB_texture_non_power_of_two beyond the wrap modes (tex_wrap,
 * tex_mirrored_repeat): the mipmap chain of a 37x21 image (each level half the one
 * before, rounded down) made by GL_GENERATE_MIPMAP and by glGenerateMipmap, of a 1D,
 * a 3D and a cube map image, read back (sizes and a hash of each level on stdout);
 * drawn minified with GL_LINEAR_MIPMAP_LINEAR and GL_REPEAT on a receding quad; and a
 * 45x27 texture rendered into as a framebuffer object, then drawn with. */
#define GL_GLEXT_PROTOTYPES
#include "tex_common.h"
#include <GL/glext.h>

#define W 160
#define H 120

static unsigned hash(const unsigned char *p, int n)
{
    unsigned h = 2166136261u;
    for (int i = 0; i < n; i++) {
        h ^= p[i];
        h *= 16777619u;
    }
    return h;
}

static unsigned char img[37 * 21 * 9 * 4], out[37 * 21 * 9 * 4];

static void levels(GLenum target, GLenum query, const char *what)
{
    for (int l = 0; l < 8; l++) {
        GLint w = 0, h = 0, d = 0;
        glGetTexLevelParameteriv(query, l, GL_TEXTURE_WIDTH, &w);
        glGetTexLevelParameteriv(query, l, GL_TEXTURE_HEIGHT, &h);
        glGetTexLevelParameteriv(query, l, GL_TEXTURE_DEPTH, &d);
        if (!w)
            break;
        glGetTexImage(query, l, GL_RGBA, GL_UNSIGNED_BYTE, out);
        printf("%s level %d: %dx%dx%d hash %08x\n", what, l, w, h, d, hash(out, w * h * d * 4));
    }
    (void)target;
}

int main(int argc, char **argv)
{
    ct_window win = ct_open(W, H);
    GLuint tex[5];
    for (int i = 0; i < (int)sizeof img; i++)
        img[i] = (unsigned char)((i * 37 + (i >> 2) * 11) & 255);
    glGenTextures(5, tex);

    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 37, 21, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    levels(GL_TEXTURE_2D, GL_TEXTURE_2D, "2D generated");
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 37, 21, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glGenerateMipmap(GL_TEXTURE_2D);
    levels(GL_TEXTURE_2D, GL_TEXTURE_2D, "2D glGenerateMipmap");

    glBindTexture(GL_TEXTURE_1D, tex[2]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, 37, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glGenerateMipmap(GL_TEXTURE_1D);
    levels(GL_TEXTURE_1D, GL_TEXTURE_1D, "1D");

    glBindTexture(GL_TEXTURE_3D, tex[3]);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 13, 7, 9, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glGenerateMipmap(GL_TEXTURE_3D);
    levels(GL_TEXTURE_3D, GL_TEXTURE_3D, "3D");

    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[4]);
    for (int f = 0; f < 6; f++)
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA8, 11, 11, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, img + 97 * f);
    glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
    levels(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, "cube -y");
    ct_check("images");

    /* Minified on a receding quad, repeated. */
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    for (int k = 0; k < 2; k++) {
        glBindTexture(GL_TEXTURE_2D, tex[k]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                        k ? GL_NEAREST_MIPMAP_NEAREST : GL_LINEAR_MIPMAP_LINEAR);
        float x = k ? 0.05f : -0.95f;
        glBegin(GL_QUADS);
        glTexCoord2f(-1, -1); glVertex2f(x, -0.95f);
        glTexCoord2f(4, -1); glVertex2f(x + 0.9f, -0.95f);
        glTexCoord2f(4, 3); glVertex2f(x + 0.6f, 0.2f);
        glTexCoord2f(-1, 3); glVertex2f(x + 0.3f, 0.2f);
        glEnd();
    }

    /* A 45x27 texture drawn into, then drawn with. */
    {
        GLuint target, fbo;
        glGenTextures(1, &target);
        glBindTexture(GL_TEXTURE_2D, target);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 45, 27, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        glGenFramebuffers(1, &fbo);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target, 0);
        printf("45x27 object: status 0x%04X\n", glCheckFramebufferStatus(GL_FRAMEBUFFER));
        glViewport(0, 0, 45, 27);
        glClearColor(0.2f, 0.6f, 0.3f, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_TEXTURE_2D);
        glBegin(GL_TRIANGLES);
        glColor3f(1, 0, 0); glVertex2f(-0.9f, -0.8f);
        glColor3f(0, 0, 1); glVertex2f(0.8f, -0.3f);
        glColor3f(1, 1, 0); glVertex2f(-0.2f, 0.9f);
        glEnd();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, W, H);
        glEnable(GL_TEXTURE_2D);
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0); glVertex2f(-0.9f, 0.3f);
        glTexCoord2f(2, 0); glVertex2f(0.9f, 0.3f);
        glTexCoord2f(2, 1); glVertex2f(0.9f, 0.95f);
        glTexCoord2f(0, 1); glVertex2f(-0.9f, 0.95f);
        glEnd();
        glDeleteFramebuffers(1, &fbo);
        glDeleteTextures(1, &target);
    }
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(5, tex);
    ct_check("end");
    ct_finish(&win, ct_path(argc, argv));
    return 0;
}
