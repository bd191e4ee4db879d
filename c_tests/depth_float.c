/* depth_float: ARB_depth_buffer_float's GL_DEPTH_COMPONENT32F and GL_DEPTH32F_STENCIL8:
 * - renderbuffers of both formats in framebuffer objects: sizes, component type and
 *   completeness; clears, the depth test against the floats, polygon offset (its units
 *   scaled by the triangle's largest depth; a clockwise triangle), a depth the offset
 *   pushes below 0 (stored as 0), the depth read back as GL_FLOAT (the bits printed),
 *   GL_UNSIGNED_INT and GL_UNSIGNED_SHORT, and depth-stencil as
 *   GL_FLOAT_32_UNSIGNED_INT_24_8_REV and GL_UNSIGNED_INT_24_8 (with depth scale and
 *   bias, and swapped bytes);
 * - glDrawPixels of GL_FLOAT_32_UNSIGNED_INT_24_8_REV images (floats out of [0, 1]
 *   clamped), from a display list and from a pixel buffer object, and read into one;
 *   glCopyPixels of depth and depth-stencil;
 * - textures of both formats (2D, 1D, rectangle, cube faces, generated mipmaps):
 *   uploaded from floats and from depth-stencil pairs, read back with glGetTexImage,
 *   their sizes; rendered into as a depth attachment, copied from the framebuffer with
 *   glCopyTexImage2D, sampled as luminance and with a shadow comparison whose
 *   reference lies in and out of [0, 1];
 * - depth blits between the float formats, the error blitting float to 24 bits, and a
 *   4-sample GL_DEPTH32F_STENCIL8 object resolved by a blit;
 * - the errors of the new pixel type with other formats. */
#include "fbo_common.h"

#ifndef GL_DEPTH_COMPONENT32F
#define GL_DEPTH_COMPONENT32F 0x8CAC
#endif
#ifndef GL_DEPTH32F_STENCIL8
#define GL_DEPTH32F_STENCIL8 0x8CAD
#endif
#ifndef GL_FLOAT_32_UNSIGNED_INT_24_8_REV
#define GL_FLOAT_32_UNSIGNED_INT_24_8_REV 0x8DAD
#endif

#define W 192
#define H 128
#define S 32

static void print_hex(const char *label, const void *p, int n)
{
    const GLuint *w = (const GLuint *)p;
    int i;
    printf("%s:", label);
    for (i = 0; i < n; i++)
        printf(" %08x", w[i]);
    printf("\n");
}

/* A framebuffer object of S x S with an RGBA8 renderbuffer and a `depth_format`
 * renderbuffer at `point`. */
static GLuint object(GLenum depth_format, GLenum point)
{
    GLuint fbo;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              ct_renderbuffer(GL_RGBA8, S, S));
    if (depth_format)
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, point, GL_RENDERBUFFER,
                                  ct_renderbuffer(depth_format, S, S));
    return fbo;
}

static void describe(const char *label, GLenum point)
{
    GLint v[4];
    v[0] = (GLint)glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, point,
                                          GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &v[1]);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, point,
                                          GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &v[2]);
    glGetIntegerv(GL_DEPTH_BITS, &v[3]);
    printf("%s: complete %d, depth size %d, type 0x%04x, depth bits %d\n", label, v[0], v[1],
           v[2], v[3]);
}

/* A triangle of three depths (window depth (1 - z) / 2 in the S x S viewport). */
static void triangle(float z0, float z1, float z2)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.2f, 0.1f); glVertex3f(1, 1, -z0);
    glColor3f(0.1f, 1, 0.3f); glVertex3f((float)S - 1, 4, -z1);
    glColor3f(0.2f, 0.3f, 1); glVertex3f(8, (float)S - 1, -z2);
    glEnd();
}

static void quad(int x0, int y0, int x1, int y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f((float)x0, (float)y0, -z); glVertex3f((float)x1, (float)y0, -z);
    glVertex3f((float)x1, (float)y1, -z); glVertex3f((float)x0, (float)y1, -z);
    glEnd();
}

/* The drawing both framebuffer objects get: a cleared depth, a triangle tested
 * against it, quads with polygon offset. */
static void draw_scene(void)
{
    ct_pixel_projection(0, 0, S, S);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClearDepth(0.3);
    glClearStencil(5);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    triangle(0.9f, -0.7f, 0.1f);
    glDepthFunc(GL_ALWAYS);
    glColor3f(1, 1, 0);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0, 4);
    quad(20, 20, 26, 26, 0.5f);
    glPolygonOffset(2, -3);
    glBegin(GL_TRIANGLES);
    glVertex3f(26, 20, -0.2f); glVertex3f(31, 20, 0.4f); glVertex3f(31, 31, -0.6f);
    glEnd();
    /* Clockwise (llvmpipe swaps its first two vertices). */
    glPolygonOffset(1.5f, 2);
    glColor3f(1, 0.5f, 0);
    glBegin(GL_TRIANGLES);
    glVertex3f(12, 24, 0.3f); glVertex3f(18, 14, -0.6f); glVertex3f(8, 14, -0.1f);
    glEnd();
    /* At the near plane, pushed below 0. */
    glPolygonOffset(0, -2e7f);
    glColor3f(0, 1, 1);
    quad(0, 26, 6, 31, -0.999f);
    glDisable(GL_POLYGON_OFFSET_FILL);
    /* At depth 0 over it: passes GL_GREATER only if the depth stored is below 0. */
    glDepthFunc(GL_GREATER);
    glColor3f(1, 0, 1);
    quad(0, 26, 3, 31, -1.0f);
    glDepthFunc(GL_LESS);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 9, 0xFF);
    glStencilOp(GL_KEEP, GL_INCR, GL_REPLACE);
    glColor3f(0.5f, 0, 0.8f);
    quad(10, 0, 20, 10, 0.0f);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
}

/* Prints "<label> <what>:" and the words of n pixels at (x, y) read as format and type
 * (two words a pixel for GL_FLOAT_32_UNSIGNED_INT_24_8_REV). */
static void read_row(const char *label, const char *what, int x, int y, int n, GLenum format,
                     GLenum type)
{
    GLuint words[16];
    char name[96];
    sprintf(name, "%s %s", label, what);
    glReadPixels(x, y, n, 1, format, type, words);
    print_hex(name, words, type == GL_FLOAT_32_UNSIGNED_INT_24_8_REV ? 2 * n : n);
}

static void read_depths(const char *label, int stencil)
{
    const GLenum pair = GL_FLOAT_32_UNSIGNED_INT_24_8_REV;
    GLushort us[8];
    char name[96];
    int i;
    for (i = 0; i < 4; i++) {
        sprintf(name, "float row %d", i);
        read_row(label, name, 2 + 7 * i, 3 + 6 * i, 8, GL_DEPTH_COMPONENT, GL_FLOAT);
    }
    read_row(label, "offset", 20, 20, 8, GL_DEPTH_COMPONENT, GL_FLOAT);
    read_row(label, "clockwise offset", 9, 16, 8, GL_DEPTH_COMPONENT, GL_FLOAT);
    read_row(label, "below 0", 0, 28, 8, GL_DEPTH_COMPONENT, GL_FLOAT);
    read_row(label, "over below 0", 0, 28, 8, GL_RGBA, GL_UNSIGNED_BYTE);
    read_row(label, "uint", 2, 9, 8, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT);
    glReadPixels(2, 9, 8, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, us);
    sprintf(name, "%s ushort", label);
    ct_print_bytes(name, us, 16);
    if (!stencil) {
        glReadPixels(8, 4, 1, 1, GL_DEPTH_STENCIL, pair, us);
        sprintf(name, "%s pairs without stencil", label);
        ct_check(name);
        return;
    }
    read_row(label, "pairs", 8, 4, 8, GL_DEPTH_STENCIL, pair);
    read_row(label, "words", 8, 4, 8, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.125f);
    read_row(label, "scaled pairs", 8, 4, 4, GL_DEPTH_STENCIL, pair);
    read_row(label, "scaled float", 8, 4, 4, GL_DEPTH_COMPONENT, GL_FLOAT);
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
    read_row(label, "swapped pairs", 8, 4, 2, GL_DEPTH_STENCIL, pair);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
    sprintf(name, "%s reads", label);
    ct_check(name);
}

/* The colour buffer of the bound read framebuffer into the window at (x, y). */
static void show(GLuint fbo, int x, int y)
{
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, S, S, x, y, x + S, y + S, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

/* glBlitFramebuffer of `mask` over S x S from one object into another. */
static void blit(GLuint from, GLuint to, GLbitfield mask, const char *what)
{
    glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
    glBlitFramebuffer(0, 0, S, S, 0, 0, S, S, mask, GL_NEAREST);
    ct_check(what);
}

static void nearest(GLenum target)
{
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

int main(int argc, char **argv)
{
    GLuint fbo[5], tex[4], pbo, list, ms[2];
    GLfloat f[S * S], got[64];
    GLuint pairs[2 * 16 * 16], words[16];
    static GLuint big[2 * S * S];
    GLint v[4];
    int i, j;
    ct_window win = ct_open(W, H);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    /* Renderbuffers of both formats. */
    fbo[0] = object(GL_DEPTH_COMPONENT32F, GL_DEPTH_ATTACHMENT);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_DEPTH_SIZE, &v[0]);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_STENCIL_SIZE, &v[1]);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_INTERNAL_FORMAT, &v[2]);
    ct_print_ints("32F renderbuffer sizes, format", v, 3);
    describe("32F object", GL_DEPTH_ATTACHMENT);
    draw_scene();
    read_depths("32F", 0);
    show(fbo[0], 0, 0);

    fbo[1] = object(GL_DEPTH32F_STENCIL8, GL_DEPTH_STENCIL_ATTACHMENT);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_DEPTH_SIZE, &v[0]);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_STENCIL_SIZE, &v[1]);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_INTERNAL_FORMAT, &v[2]);
    ct_print_ints("32F_S8 renderbuffer sizes, format", v, 3);
    describe("32F_S8 object", GL_DEPTH_ATTACHMENT);
    describe("32F_S8 object stencil", GL_STENCIL_ATTACHMENT);
    draw_scene();
    read_depths("32F_S8", 1);
    glReadPixels(8, 4, 8, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, words);
    ct_print_bytes("32F_S8 stencil", words, 8);

    /* glDrawPixels of float pairs (out of [0, 1] too), then from a display list and a
     * pixel buffer object. */
    for (j = 0; j < 16; j++)
        for (i = 0; i < 16; i++) {
            union { GLfloat f; GLuint u; } z;
            z.f = -0.25f + (float)(i + 16 * j) * (1.5f / 255.0f);
            pairs[2 * (j * 16 + i)] = z.u;
            pairs[2 * (j * 16 + i) + 1] = 0xABCDEF00u | (GLuint)(i * 16 + j);
        }
    ct_pixel_projection(0, 0, S, S);
    glRasterPos2i(1, 1);
    glDrawPixels(16, 16, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, pairs);
    ct_check("float pairs drawn");
    glReadPixels(1, 1, 8, 1, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, got);
    print_hex("drawn pairs row 0", got, 16);
    glReadPixels(9, 16, 8, 1, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, got);
    print_hex("drawn pairs row 15", got, 16);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glRasterPos2i(16, 0);
    glDrawPixels(16, 16, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, pairs);
    glEndList();
    glCallList(list);
    glReadPixels(16, 3, 8, 1, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, got);
    print_hex("listed pairs", got, 16);
    glGenBuffers(1, &pbo);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, pbo);
    glBufferData(GL_PIXEL_UNPACK_BUFFER, sizeof pairs, pairs, GL_STATIC_DRAW);
    glRasterPos2i(4, 12);
    glDrawPixels(16, 16, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, (void *)0);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, pbo);
    glReadPixels(4, 20, 8, 1, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV,
                 (void *)8);
    glGetBufferSubData(GL_PIXEL_PACK_BUFFER, 8, 64, got);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    print_hex("buffer pairs", got, 16);
    /* Misaligned in the buffer: GL_INVALID_OPERATION. */
    glBindBuffer(GL_PIXEL_PACK_BUFFER, pbo);
    glReadPixels(4, 20, 1, 1, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV,
                 (void *)4);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    ct_check("misaligned buffer offset");
    ct_check("pixel rectangles");
    /* The depth shown: quads of 8 depths, GL_LESS. */
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    for (i = 0; i < 8; i++) {
        glColor3f((float)i / 7.0f, 0.5f, 1.0f - (float)i / 7.0f);
        quad(0, 0, S, S, 1.0f - 2.0f * (float)(i + 1) / 9.0f);
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_DEPTH_TEST);
    show(fbo[1], S + 4, 0);
    ct_pixel_projection(0, 0, S, S);

    /* glCopyPixels of depth-stencil and of depth within the float buffer. */
    glBindFramebuffer(GL_FRAMEBUFFER, fbo[1]);
    glRasterPos2i(20, 20);
    glCopyPixels(1, 1, 8, 8, GL_DEPTH_STENCIL);
    glRasterPos2i(20, 1);
    glCopyPixels(4, 12, 8, 4, GL_DEPTH);
    ct_check("copied pixels");
    glReadPixels(20, 21, 8, 1, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, got);
    print_hex("copied pairs", got, 16);
    glReadPixels(20, 2, 8, 1, GL_DEPTH_COMPONENT, GL_FLOAT, got);
    print_hex("copied depth", got, 8);

    /* Textures. */
    glGenTextures(4, tex);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    for (i = 0; i < S * S; i++)
        f[i] = -0.5f + (float)i * (2.0f / (S * S));
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    nearest(GL_TEXTURE_2D);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, S, S, 0, GL_DEPTH_COMPONENT,
                 GL_FLOAT, f);
    ct_check("32F texture");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v[0]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &v[1]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_STENCIL_SIZE, &v[2]);
    ct_print_ints("32F texture format, depth and stencil sizes", v, 3);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, f);
    print_hex("32F texels 250..", f + 250, 8);
    print_hex("32F texels 760..", f + 760, 8);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, f);
    print_hex("32F texels as uint", f + 500, 4);
    glPixelTransferf(GL_DEPTH_SCALE, 2.0f);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 4, 4, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT,
                    pairs);
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, f);
    print_hex("32F texels updated", f + 4 * S + 4, 4);

    glBindTexture(GL_TEXTURE_2D, tex[1]);
    nearest(GL_TEXTURE_2D);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH32F_STENCIL8, 16, 16, 0, GL_DEPTH_STENCIL,
                 GL_FLOAT_32_UNSIGNED_INT_24_8_REV, pairs);
    ct_check("32F_S8 texture");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v[0]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &v[1]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_STENCIL_SIZE, &v[2]);
    ct_print_ints("32F_S8 texture format, depth and stencil sizes", v, 3);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, big);
    print_hex("32F_S8 texels as pairs", big, 16);
    print_hex("32F_S8 texels as pairs 200..", big + 400, 16);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, f);
    print_hex("32F_S8 texels as words", f + 100, 8);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8,
                    pairs);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, big);
    print_hex("32F_S8 texels updated", big, 10);
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, 4, 1, 0, GL_DEPTH_STENCIL,
                 GL_FLOAT_32_UNSIGNED_INT_24_8_REV, pairs + 40);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, words);
    print_hex("24_8 texels from pairs", words, 4);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, got);
    print_hex("24_8 texels as pairs", got, 8);
    ct_check("texture reads");

    /* Mipmaps generated from a 32F level; 1D, rectangle and cube map images. */
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, 16, 16, 0, GL_DEPTH_COMPONENT,
                 GL_FLOAT, f + 300);
    glGenerateMipmap(GL_TEXTURE_2D);
    glGetTexImage(GL_TEXTURE_2D, 1, GL_DEPTH_COMPONENT, GL_FLOAT, got);
    print_hex("generated level 1", got, 8);
    glGetTexImage(GL_TEXTURE_2D, 3, GL_DEPTH_COMPONENT, GL_FLOAT, got);
    print_hex("generated level 3", got, 4);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_DEPTH32F_STENCIL8, 8, 0, GL_DEPTH_STENCIL,
                 GL_FLOAT_32_UNSIGNED_INT_24_8_REV, pairs + 200);
    glGetTexImage(GL_TEXTURE_1D, 0, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, got);
    print_hex("1D texels", got, 16);
    glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_DEPTH_COMPONENT32F, 8, 4, 0,
                 GL_DEPTH_COMPONENT, GL_FLOAT, f + 500);
    glGetTexLevelParameteriv(GL_TEXTURE_RECTANGLE_ARB, 0, GL_TEXTURE_DEPTH_SIZE, &v[0]);
    glGetTexImage(GL_TEXTURE_RECTANGLE_ARB, 0, GL_DEPTH_COMPONENT, GL_FLOAT, got);
    printf("rectangle depth size %d\n", v[0]);
    print_hex("rectangle texels", got, 8);
    for (i = 0; i < 6; i++)
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + (GLenum)i, 0, GL_DEPTH32F_STENCIL8, 4, 4,
                     0, GL_DEPTH_COMPONENT, GL_FLOAT, f + 100 * i);
    glGetTexImage(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_DEPTH_COMPONENT, GL_FLOAT, got);
    print_hex("cube face -z texels", got, 8);
    ct_check("other targets");

    /* A 32F texture as a framebuffer's depth, drawn into, then copied from. */
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    nearest(GL_TEXTURE_2D);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, S, S, 0, GL_DEPTH_COMPONENT,
                 GL_FLOAT, NULL);
    glGenFramebuffers(1, &fbo[2]);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo[2]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              ct_renderbuffer(GL_RGBA8, S, S));
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, tex[2], 0);
    describe("32F texture object", GL_DEPTH_ATTACHMENT);
    draw_scene();
    glReadPixels(3, 5, 8, 1, GL_DEPTH_COMPONENT, GL_FLOAT, got);
    print_hex("texture object depth", got, 8);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, 0, 0, S, S, 0);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, f);
    print_hex("copied 32F texels", f + 5 * S + 3, 8);
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 0, 0, S, S, 0);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, f);
    print_hex("copied 24-bit texels", f + 5 * S + 3, 8);
    ct_check("texture object");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, f);
    print_hex("rendered texels", f + 5 * S + 3, 8);

    /* Sampled: luminance, and compared with references in and out of [0, 1]. */
    ct_pixel_projection(0, 0, W, H);
    glColor3f(1, 1, 1);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2i(72, 0);
    glTexCoord2f(1, 0); glVertex2i(72 + S, 0);
    glTexCoord2f(1, 1); glVertex2i(72 + S, S);
    glTexCoord2f(0, 1); glVertex2i(72, S);
    glEnd();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (i = 0; i < 4; i++) {
        float r0 = -0.2f + 0.35f * (float)i, r1 = r0 + 0.3f;
        int x = 108 + 20 * i;
        glBegin(GL_QUADS);
        glTexCoord3f(0, 0, r0); glVertex2i(x, 0);
        glTexCoord3f(1, 0, r0); glVertex2i(x + 18, 0);
        glTexCoord3f(1, 1, r1); glVertex2i(x + 18, 2 * S);
        glTexCoord3f(0, 1, r1); glVertex2i(x, 2 * S);
        glEnd();
    }
    /* The reference below the stored -0.x floats of tex[0]'s first rows: passes only
     * where it is not clamped to 0. */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, -0.1f); glVertex2i(0, 40);
    glTexCoord3f(1, 0, -0.1f); glVertex2i(S, 40);
    glTexCoord3f(1, 1, 1.2f); glVertex2i(S, 40 + S);
    glTexCoord3f(0, 1, 1.2f); glVertex2i(0, 40 + S);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    ct_check("sampling");

    /* Depth blits: 32F to 32F_S8 and back (same depth type), 32F to 24 bits (an
     * error). */
    fbo[3] = object(GL_DEPTH32F_STENCIL8, GL_DEPTH_STENCIL_ATTACHMENT);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    blit(fbo[0], fbo[3], GL_DEPTH_BUFFER_BIT, "32F to 32F_S8 blit");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[3]);
    glReadPixels(2, 3, 8, 1, GL_DEPTH_COMPONENT, GL_FLOAT, got);
    print_hex("blitted depth", got, 8);
    glReadPixels(0, 28, 4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, got);
    print_hex("blitted below 0", got, 4);
    blit(fbo[1], fbo[3], GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT, "32F_S8 to 32F_S8 blit");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[3]);
    glReadPixels(8, 4, 4, 1, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, got);
    print_hex("blitted pairs", got, 8);
    fbo[4] = object(GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL_ATTACHMENT);
    blit(fbo[0], fbo[4], GL_DEPTH_BUFFER_BIT, "32F to 24-bit blit");
    /* The blitted depth shown in fbo[3]. */
    glBindFramebuffer(GL_FRAMEBUFFER, fbo[3]);
    ct_pixel_projection(0, 0, S, S);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    for (i = 0; i < 8; i++) {
        glColor3f(0.5f, (float)i / 7.0f, 1.0f - (float)i / 7.0f);
        quad(0, 0, S, S, 1.0f - 2.0f * (float)(i + 1) / 9.0f);
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_DEPTH_TEST);
    show(fbo[3], 2 * S + 8, 2 * S + 8);

    /* A 4-sample GL_DEPTH32F_STENCIL8 object drawn into, resolved into fbo[1] by a
     * depth-stencil blit. */
    glGenFramebuffers(1, &fbo[4]);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo[4]);
    glGenRenderbuffers(2, ms);
    glBindRenderbuffer(GL_RENDERBUFFER, ms[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, S, S);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, ms[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, ms[1]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH32F_STENCIL8, S, S);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              ms[1]);
    describe("multisample 32F_S8 object", GL_DEPTH_ATTACHMENT);
    draw_scene();
    blit(fbo[4], fbo[1], GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT, "multisample resolve");
    glBindFramebuffer(GL_FRAMEBUFFER, fbo[1]);
    /* Each sample's depth is llvmpipe's plane evaluated at the sample (the blit takes
     * sample 0's). */
    glReadPixels(2, 3, 8, 1, GL_DEPTH_COMPONENT, GL_FLOAT, got);
    print_hex("resolved depth", got, 8);
    glReadPixels(26, 24, 6, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, words);
    ct_print_bytes("resolved stencil", words, 6);
    for (i = 0; i < S; i += 5) {
        glReadPixels(0, i, S, 1, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, big);
        printf("resolved row %d", i);
        print_hex("", big, 2 * S);
    }

    /* Errors. */
    glBindFramebuffer(GL_FRAMEBUFFER, fbo[1]);
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, got);
    ct_check("depth with the float pair type");
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, got);
    ct_check("RGBA with the float pair type");
    glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, got);
    ct_check("stencil with the float pair type");
    glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, pairs);
    ct_check("drawn depth with the float pair type");
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, 4, 4, 0, GL_RGBA, GL_FLOAT, f);
    ct_check("32F texture of RGBA data");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_DEPTH_STENCIL,
                 GL_FLOAT_32_UNSIGNED_INT_24_8_REV, pairs);
    ct_check("RGBA texture of float pairs");
    glTexImage3D(GL_TEXTURE_3D, 0, GL_DEPTH_COMPONENT32F, 2, 2, 2, 0, GL_DEPTH_COMPONENT,
                 GL_FLOAT, f);
    ct_check("3D 32F texture");
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH32F_STENCIL8, 8, 8);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &v[0]);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_DEPTH_SIZE, &v[1]);
    ct_print_ints("multisample 32F_S8 samples, depth size", v, 2);
    ct_check("errors");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    ct_finish(&win, ct_path(argc, argv));
    return 0;
}
