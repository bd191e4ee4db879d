/* tex_swizzle: GL_ARB_texture_swizzle / GL_EXT_texture_swizzle. Quads textured
 * through each kind of swizzle (a permutation, a component repeated, GL_ZERO and
 * GL_ONE) on RGBA, luminance-alpha, alpha and depth textures, nearest and linear,
 * 8-bit and 16-bit (llvmpipe's float path), GL_MODULATE and GL_REPLACE, and a
 * clamped-to-border one whose border the swizzle takes too; then the queries, the
 * errors and glPushAttrib(GL_TEXTURE_BIT). */
#define GL_GLEXT_PROTOTYPES 1
#include "tex_common.h"

static void quad(int x, int y, int size)
{
    glBegin(GL_QUADS);
    glTexCoord2f(-0.25f, -0.25f);
    glVertex2i(x, y);
    glTexCoord2f(1.25f, -0.25f);
    glVertex2i(x + size, y);
    glTexCoord2f(1.25f, 1.25f);
    glVertex2i(x + size, y + size);
    glTexCoord2f(-0.25f, 1.25f);
    glVertex2i(x, y + size);
    glEnd();
}

static void swizzle(GLint r, GLint g, GLint b, GLint a)
{
    GLint rgba[4];
    rgba[0] = r;
    rgba[1] = g;
    rgba[2] = b;
    rgba[3] = a;
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, rgba);
}

static void print_swizzle(const char *label)
{
    GLint rgba[4], one[4];
    GLfloat f;
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, rgba);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_R, &one[0]);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_G_EXT, &one[1]);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_B, &one[2]);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_A, &one[3]);
    ct_print_ints(label, rgba, 4);
    ct_print_ints("  each", one, 4);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_A, &f);
    ct_print_floats("  alpha as float", &f, 1);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(256, 192);
    unsigned char px[8 * 8 * 4], la[8 * 8 * 2], alpha[8 * 8];
    GLushort px16[8 * 8 * 4];
    GLfloat depth[8 * 8], border[4] = {0.9f, 0.6f, 0.3f, 0.5f};
    GLuint tex[5];
    int i;

    tex_checker(px, 8, 8, 2);
    for (i = 0; i < 64; i++) {
        px[4 * i + 3] = (unsigned char)(40 + 3 * i);
        la[2 * i] = px[4 * i];
        la[2 * i + 1] = px[4 * i + 2];
        alpha[i] = px[4 * i + 1];
        depth[i] = (float)i / 63.0f;
    }
    for (i = 0; i < 256; i++)
        px16[i] = (GLushort)(px[i] * 257);

    ct_pixel_ortho(256, 192);
    glClearColor(0.15f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glGenTextures(5, tex);

    /* RGBA8, nearest, GL_REPLACE: identity, BGRA, RRR1, 0G1A, AAAA. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    print_swizzle("default");
    quad(4, 4, 44);
    swizzle(GL_BLUE, GL_GREEN, GL_RED, GL_ALPHA);
    quad(54, 4, 44);
    swizzle(GL_RED, GL_RED, GL_RED, GL_ONE);
    quad(104, 4, 44);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_R, GL_ZERO);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_G_EXT, GL_GREEN);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_B, (GLfloat)GL_ONE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_A, GL_ALPHA);
    print_swizzle("0G1A");
    quad(154, 4, 44);
    swizzle(GL_ALPHA, GL_ALPHA, GL_ALPHA, GL_ALPHA);
    quad(204, 4, 44);
    ct_errors("rgba8");

    /* Linear and GL_MODULATE with a vertex colour, one swizzle, on the same texture;
     * clamped to a border the swizzle takes too. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor4f(1.0f, 0.8f, 0.6f, 1.0f);
    swizzle(GL_GREEN, GL_BLUE, GL_RED, GL_ONE);
    quad(4, 54, 44);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    swizzle(GL_ALPHA, GL_BLUE, GL_GREEN, GL_RED);
    quad(54, 54, 44);
    glColor4f(1, 1, 1, 1);

    /* RGBA16 (filtered in float), linear: a permutation with a constant. */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16, 8, 8, 0, GL_RGBA, GL_UNSIGNED_SHORT, px16);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    swizzle(GL_BLUE, GL_ZERO, GL_GREEN, GL_ONE);
    quad(104, 54, 44);

    /* Luminance-alpha and alpha textures: the swizzle reads (L, L, L, A) and
     * (0, 0, 0, A); GL_REPLACE keeps each base format's rule. */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 8, 8, 0, GL_LUMINANCE_ALPHA,
                 GL_UNSIGNED_BYTE, la);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    swizzle(GL_ALPHA, GL_RED, GL_ONE, GL_ONE);
    quad(154, 54, 44);
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, 8, 8, 0, GL_ALPHA, GL_UNSIGNED_BYTE, alpha);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    swizzle(GL_ALPHA, GL_ALPHA, GL_RED, GL_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    quad(204, 54, 44);
    ct_errors("formats");

    /* A depth texture in GL_LUMINANCE mode, compared and not. */
    glBindTexture(GL_TEXTURE_2D, tex[4]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 8, 8, 0, GL_DEPTH_COMPONENT,
                 GL_FLOAT, depth);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    swizzle(GL_RED, GL_ZERO, GL_ALPHA, GL_ONE);
    quad(4, 104, 44);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
    swizzle(GL_ONE, GL_ALPHA, GL_ZERO, GL_ONE);
    quad(54, 104, 44);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
    swizzle(GL_RED, GL_ONE, GL_ZERO, GL_ONE);
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, 0.5f);
    glVertex2i(104, 104);
    glTexCoord3f(1, 0, 0.5f);
    glVertex2i(148, 104);
    glTexCoord3f(1, 1, 0.5f);
    glVertex2i(148, 148);
    glTexCoord3f(0, 1, 0.5f);
    glVertex2i(104, 148);
    glEnd();
    ct_errors("depth");

    /* Errors: a value that is no component, GL_TEXTURE_SWIZZLE_RGBA by a scalar
     * command; the components before a bad one are set. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    swizzle(GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_G, GL_RGBA);
    ct_errors("swizzle GL_RGBA");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, GL_RED);
    ct_errors("scalar rgba");
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, (GLfloat)GL_RED);
    ct_errors("scalar rgba float");
    swizzle(GL_ONE, GL_ZERO, GL_LUMINANCE, GL_RED);
    ct_errors("rgba with a bad one");
    print_swizzle("after errors");

    /* Kept by glPushAttrib(GL_TEXTURE_BIT). */
    swizzle(GL_ALPHA, GL_BLUE, GL_GREEN, GL_RED);
    glPushAttrib(GL_TEXTURE_BIT);
    swizzle(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
    glPopAttrib();
    /* Not drawn with: Mesa 22.3 reports the restored swizzle but keeps sampling
     * through the one set before glPopAttrib (its sampler views are not rebuilt). */
    print_swizzle("after pop");
    ct_errors("end");

    ct_finish(&win, out);
    return 0;
}
