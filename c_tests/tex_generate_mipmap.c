/* tex_generate_mipmap: GL 1.4's GL_GENERATE_MIPMAP (SGIS_generate_mipmap): a
 * change to the base level computes the levels after it. Images of each base
 * format and of odd sizes, in 1D, 2D and 3D, from glTexImage, glTexSubImage,
 * glCopyTexImage and glCopyTexSubImage, with a base level past 0 and a maximum
 * level; every generated level is read back (a checksum on stdout) and drawn
 * mipmapped on a receding floor. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

static GLubyte image[32 * 32 * 4 * 4];

static void fill(int n, unsigned seed)
{
    int i;
    unsigned s = seed;
    for (i = 0; i < n; i++) {
        s = s * 1103515245u + 12345u;
        image[i] = (GLubyte)(s >> 16);
    }
}

/* A checksum of every level of the texture bound to `target`. */
static void print_levels(const char *what, GLenum target)
{
    static GLubyte out[32 * 32 * 4 * 4];
    int level;
    printf("%s:", what);
    for (level = 0; level < 8; level++) {
        GLint w = 0, h = 0, d = 0;
        unsigned sum = 0, k;
        glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &w);
        glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &h);
        glGetTexLevelParameteriv(target, level, GL_TEXTURE_DEPTH, &d);
        if (w == 0)
            continue;
        glGetTexImage(target, level, GL_RGBA, GL_UNSIGNED_BYTE, out);
        for (k = 0; k < (unsigned)(w * h * d * 4); k++)
            sum = sum * 31u + out[k];
        printf(" L%d %dx%dx%d %08x", level, w, h, d, sum);
    }
    printf("\n");
}

static void floor_quad(float x0, float x1)
{
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex3f(x0, -1.0f, -1.0f);
    glTexCoord2f(4, 0);
    glVertex3f(x1, -1.0f, -1.0f);
    glTexCoord2f(4, 24);
    glVertex3f(x1, -1.0f, -30.0f);
    glTexCoord2f(0, 24);
    glVertex3f(x0, -1.0f, -30.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(160, 80);
    static const GLenum formats[] = {GL_RGBA,      GL_RGB,          GL_LUMINANCE,
                                     GL_ALPHA,     GL_INTENSITY,    GL_LUMINANCE_ALPHA,
                                     GL_RGB5_A1,   GL_RGBA4};
    static const char *names[] = {"RGBA",      "RGB",   "LUMINANCE", "ALPHA",
                                  "INTENSITY", "LUMINANCE_ALPHA", "RGB5_A1", "RGBA4"};
    GLuint tex[12];
    GLint v;
    unsigned f;
    char label[64];

    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGenTextures(12, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, &v);
    printf("default GL_GENERATE_MIPMAP %d", v);
    glGetIntegerv(GL_GENERATE_MIPMAP_HINT, &v);
    printf(", hint 0x%X", v);
    glHint(GL_GENERATE_MIPMAP_HINT, GL_NICEST);
    glGetIntegerv(GL_GENERATE_MIPMAP_HINT, &v);
    printf(" then 0x%X\n", v);

    /* Each base format, 13x7 (odd sizes). */
    for (f = 0; f < sizeof formats / sizeof formats[0]; f++) {
        glBindTexture(GL_TEXTURE_2D, tex[f]);
        glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
        fill(13 * 7 * 4, 100 + f);
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)formats[f], 13, 7, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     image);
        snprintf(label, sizeof label, "%s 13x7", names[f]);
        print_levels(label, GL_TEXTURE_2D);
    }

    /* A sub-image of the base level computes the levels again; one of another level
     * does not. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    fill(4 * 3 * 4, 7);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 1, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE, image);
    print_levels("RGBA after a base sub-image", GL_TEXTURE_2D);
    glTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, image);
    print_levels("RGBA after a level-1 sub-image", GL_TEXTURE_2D);

    /* Base level 1, maximum level 3. */
    glBindTexture(GL_TEXTURE_2D, tex[8]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 3);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    fill(32 * 32 * 4, 9);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
    print_levels("base 1: level 0 given", GL_TEXTURE_2D);
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
    print_levels("base 1: level 1 given", GL_TEXTURE_2D);

    /* 1D and 3D. */
    glBindTexture(GL_TEXTURE_1D, tex[9]);
    glTexParameteri(GL_TEXTURE_1D, GL_GENERATE_MIPMAP, GL_TRUE);
    fill(11 * 4, 10);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 11, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
    print_levels("1D 11", GL_TEXTURE_1D);
    glBindTexture(GL_TEXTURE_3D, tex[10]);
    glTexParameteri(GL_TEXTURE_3D, GL_GENERATE_MIPMAP, GL_TRUE);
    fill(6 * 5 * 4 * 4, 11);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 6, 5, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
    print_levels("3D 6x5x4", GL_TEXTURE_3D);

    /* Drawn: the RGBA and LUMINANCE textures mipmapped on receding floors. */
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1, 1, -0.5, 0.5, 1, 40);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    floor_quad(-1.0f, 0.0f);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    /* LINEAR_MIPMAP_NEAREST: with the NEAREST filters this far floor shows the
     * nearest-texel residue tex_lod records (16 pixels), not the levels'. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    floor_quad(0.0f, 1.0f);

    /* From the framebuffer: glCopyTexImage2D and glCopyTexSubImage2D of the base. */
    glBindTexture(GL_TEXTURE_2D, tex[11]);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 40, 30, 24, 20, 0);
    print_levels("copied 24x20", GL_TEXTURE_2D);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 3, 2, 100, 10, 8, 8);
    print_levels("copied sub-image", GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_FALSE);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, &v);
    printf("GL_GENERATE_MIPMAP off %d\n", v);
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
