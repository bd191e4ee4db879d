/* depth_stencil_packed: EXT_packed_depth_stencil's GL_DEPTH_STENCIL / GL_UNSIGNED_INT_24_8
 * in the pixel paths and as textures (which Mesa takes in any GL):
 * - glDrawPixels of a depth-stencil image (drawn past the depth test, stencil under the
 *   write mask), read back with glReadPixels as words, as depth and as stencil, and with
 *   depth scale and index offset; the buffers shown by drawing over them;
 * - GL_DEPTH24_STENCIL8 textures: uploaded as depth-stencil, updated with depth alone
 *   (stencil kept), read back in the three formats, copied from the framebuffer, sampled
 *   as luminance and with shadow comparison; depth-only textures from depth-stencil data;
 * - the errors of bad format, type and target combinations. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define W 160
#define H 112
#define N 16

static GLuint words[N * N];
static GLuint image_u[N * N];
static GLfloat image_f[N * N];

/* Depth rising to the right and up, stencil in 4x4 blocks. */
static void fill_words(void)
{
    int i, j;
    for (j = 0; j < N; j++)
        for (i = 0; i < N; i++) {
            GLuint z = (GLuint)((double)(i + j) / (2 * N - 2) * 0xffffff);
            GLuint s = (GLuint)((i / 4) * 16 + j / 4 + 1);
            words[j * N + i] = z << 8 | s;
        }
}

static void print_words(const char *label, const GLuint *w, int n)
{
    int i;
    printf("%s:", label);
    for (i = 0; i < n; i++)
        printf(" %08x", w[i]);
    printf("\n");
}

/* Quads at depths 0.1 .. 0.9 drawn with GL_GREATER over the rectangle. */
static void show_depth(int x0, int y0, int x1, int y1)
{
    int k;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_FALSE);
    for (k = 1; k < 10; k++) {
        float z = 1.0f - 2.0f * (float)k / 10.0f;
        glColor3f((float)k / 9.0f, 0.2f, 1.0f - (float)k / 9.0f);
        glBegin(GL_QUADS);
        glVertex3f((float)x0, (float)y0, -z); glVertex3f((float)x1, (float)y0, -z);
        glVertex3f((float)x1, (float)y1, -z); glVertex3f((float)x0, (float)y1, -z);
        glEnd();
    }
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
}

/* Colours each stencil value of the rectangle that the low 6 bits tell apart. */
static void show_stencil(int x0, int y0, int x1, int y1)
{
    int k;
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (k = 0; k < 64; k++) {
        glStencilFunc(GL_EQUAL, k, 0x3F);
        glColor3f((float)(k & 3) / 3.0f, (float)((k >> 2) & 3) / 3.0f, (float)(k >> 4) / 3.0f);
        glRecti(x0, y0, x1, y1);
    }
    glDisable(GL_STENCIL_TEST);
}

static void nearest(void)
{
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

int main(int argc, char **argv)
{
    GLuint got[8];
    GLubyte s[8];
    GLfloat quarter[8 * 8];
    GLint v[3];
    GLuint tex[4];
    int i;
    ct_window win = ct_open(W, H);
    ct_pixel_projection(0, 0, W, H);
    glClearColor(0, 0, 0, 1);
    glClearDepth(0.5);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    fill_words();

    /* glDrawPixels: the depth test (GL_LESS against 0.5) does not hold it back. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glStencilMask(0x3F);
    glRasterPos2i(4, 4);
    glDrawPixels(N, N, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, words);
    glPixelZoom(2.0f, 1.5f);
    glRasterPos2i(24, 4);
    glDrawPixels(N, N, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, words);
    glPixelZoom(1.0f, 1.0f);
    glStencilMask(0xFF);
    glDisable(GL_DEPTH_TEST);
    ct_check("depth-stencil drawing");
    glReadPixels(4, 6, 8, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, got);
    print_words("drawn words", got, 8);
    glReadPixels(4, 6, 4, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, got);
    print_words("drawn depth", got, 4);
    glReadPixels(4, 6, 8, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    ct_print_bytes("drawn stencil", s, 8);
    glReadPixels(30, 10, 8, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, got);
    print_words("zoomed words", got, 8);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.25f);
    glReadPixels(4, 10, 8, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, got);
    print_words("scaled words", got, 8);
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
    glPixelTransferi(GL_INDEX_OFFSET, 3);
    glReadPixels(4, 10, 8, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, got);
    print_words("offset words", got, 8);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
    glReadPixels(4, 10, 2, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, got);
    print_words("swapped words", got, 2);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
    show_stencil(0, 0, 60, 30);
    show_depth(0, 30, 60, 34);

    /* A GL_DEPTH24_STENCIL8 texture. */
    glGenTextures(4, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    nearest();
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, N, N, 0, GL_DEPTH_STENCIL,
                 GL_UNSIGNED_INT_24_8, words);
    ct_check("depth-stencil texture");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v[0]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &v[1]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_STENCIL_SIZE, &v[2]);
    ct_print_ints("format, depth and stencil sizes", v, 3);
    ct_textured_quad(64, 4, 32);
    /* Depth alone into a quarter (the stencil there is undefined, GL 4.6 §8.5: Mesa's
     * reads as garbage, softgl's stays; only the depth is printed there). */
    for (i = 0; i < 64; i++)
        quarter[i] = 0.125f + (float)i / 128.0f;
    glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 8, 8, GL_DEPTH_COMPONENT, GL_FLOAT, quarter);
    ct_check("depth into a depth-stencil texture");
    ct_textured_quad(100, 4, 32);
    {
        static GLuint back[N * N];
        static GLubyte sback[N * N];
        static GLfloat fback[N * N];
        glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, back);
        print_words("texture words", back + 13 * N + 2, 6);
        print_words("texture words beside the quarter", back + 4 * N + 1, 3);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sback);
        ct_print_bytes("texture stencil", sback + 4 * N + 12, 4);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, fback);
        ct_print_floats("texture depth", fback + 4 * N + 2, 6);
    }
    /* Shadow comparison against r = 0.4. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, 0.4f); glVertex2i(136, 4);
    glTexCoord3f(1, 0, 0.4f); glVertex2i(156, 4);
    glTexCoord3f(1, 1, 0.4f); glVertex2i(156, 24);
    glTexCoord3f(0, 1, 0.4f); glVertex2i(136, 24);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);

    /* Depth-only textures from depth-stencil data. */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    nearest();
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, N, N, 0, GL_DEPTH_STENCIL,
                 GL_UNSIGNED_INT_24_8, words);
    ct_textured_quad(64, 40, 32);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, image_f);
    ct_print_floats("16-bit depth from words", image_f + 3, 4);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    nearest();
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, N, N, 0, GL_DEPTH_STENCIL,
                 GL_UNSIGNED_INT_24_8, words);
    ct_textured_quad(100, 40, 32);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, image_u);
    print_words("24-bit depth from words", image_u + 3, 4);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, image_u);
    ct_check("depth-stencil read of a depth texture");
    ct_check("depth-only textures");

    /* Copied from the framebuffer: the drawn image's depth and stencil. */
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    nearest();
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, 4, 4, N, N, 0);
    ct_check("depth-stencil copy");
    {
        static GLuint back[N * N];
        glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, back);
        print_words("copied words", back + 2 * N, 8);
        glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 24, 4, 4, 4);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, back);
        print_words("sub-copied words", back, 6);
    }
    ct_textured_quad(136, 40, 20);

    /* Errors. */
    glReadPixels(0, 0, 1, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT, got);
    ct_check("read GL_DEPTH_STENCIL as GL_UNSIGNED_INT");
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT_24_8, got);
    ct_check("read GL_DEPTH_COMPONENT as GL_UNSIGNED_INT_24_8");
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_INT_24_8, words);
    ct_check("draw GL_RGBA as GL_UNSIGNED_INT_24_8");
    glDrawPixels(1, 1, GL_DEPTH_STENCIL, GL_FLOAT, words);
    ct_check("draw GL_DEPTH_STENCIL as GL_FLOAT");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, 4, 4, 0, GL_STENCIL_INDEX,
                 GL_UNSIGNED_BYTE, s);
    ct_check("stencil data into a depth-stencil texture");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_DEPTH_STENCIL,
                 GL_UNSIGNED_INT_24_8, words);
    ct_check("depth-stencil data into a colour texture");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, 1, 1, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, words);
    ct_check("colour data into a depth-stencil texture");
    glTexImage3D(GL_TEXTURE_3D, 0, GL_DEPTH24_STENCIL8, 2, 2, 2, 0, GL_DEPTH_STENCIL,
                 GL_UNSIGNED_INT_24_8, words);
    ct_check("3D depth-stencil texture");
    glDeleteTextures(4, tex);

    ct_check("end");
    ct_finish(&win, ct_path(argc, argv));

    /* Without a stencil buffer. */
    win = ct_bind(OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL), OSMESA_RGBA, 8, 8);
    glReadPixels(0, 0, 1, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, got);
    ct_check("read depth-stencil without stencil");
    glRasterPos2i(0, 0);
    glDrawPixels(1, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, words);
    ct_check("draw depth-stencil without stencil");
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, 0, 0, 2, 2, 0);
    ct_check("copy a depth-stencil texture without stencil");
    ct_close(&win);
    return 0;
}
