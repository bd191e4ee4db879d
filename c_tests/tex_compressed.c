/* tex_compressed: GL 1.3 compressed textures with EXT_texture_compression_s3tc:
 * DXT1 (RGB and RGBA), DXT3 and DXT5 images given as blocks (some in DXT1's
 * 3-colour mode), drawn nearest and linear with repeat (llvmpipe's 8-bit path) and
 * clamp (its float path), an image of 10x6 with partial blocks, a mipmapped DXT1
 * floor, block sub-images, an image compiled into a display list; then queries,
 * checksums of glGetCompressedTexImage and glGetTexImage, and Mesa's errors on
 * stdout. (Images that softgl compresses itself are only queried: its encoder is
 * not Mesa's.) */
#define GL_GLEXT_PROTOTYPES 1
#include "tex_common.h"

#ifndef GL_COMPRESSED_RGB_S3TC_DXT1_EXT
#define GL_COMPRESSED_RGB_S3TC_DXT1_EXT 0x83F0
#define GL_COMPRESSED_RGBA_S3TC_DXT1_EXT 0x83F1
#define GL_COMPRESSED_RGBA_S3TC_DXT3_EXT 0x83F2
#define GL_COMPRESSED_RGBA_S3TC_DXT5_EXT 0x83F3
#endif
#ifndef GL_RGB_S3TC
#define GL_RGB_S3TC 0x83A0
#define GL_RGB4_S3TC 0x83A1
#define GL_RGBA_S3TC 0x83A2
#define GL_RGBA4_S3TC 0x83A3
#endif

static const GLenum formats[4] = {GL_COMPRESSED_RGB_S3TC_DXT1_EXT,
                                  GL_COMPRESSED_RGBA_S3TC_DXT1_EXT,
                                  GL_COMPRESSED_RGBA_S3TC_DXT3_EXT,
                                  GL_COMPRESSED_RGBA_S3TC_DXT5_EXT};

static unsigned seed = 2024;

static int block_bytes(GLenum f)
{
    return f == GL_COMPRESSED_RGB_S3TC_DXT1_EXT || f == GL_COMPRESSED_RGBA_S3TC_DXT1_EXT ? 8 : 16;
}

/* n random blocks of format f; every other colour block in DXT1's 3-colour order,
 * every other DXT5 alpha block in its 6-alpha order. */
static void blocks(GLenum f, GLubyte *p, int n)
{
    int bs = block_bytes(f), b, i;
    for (i = 0; i < n * bs; i++)
        p[i] = (GLubyte)(ct_rand(&seed) >> 5);
    for (b = 0; b < n; b++) {
        GLubyte *c = p + b * bs + (bs == 16 ? 8 : 0);
        unsigned c0 = (unsigned)(c[0] | c[1] << 8), c1 = (unsigned)(c[2] | c[3] << 8);
        int three = b & 1;
        if ((three && c0 > c1) || (!three && c0 < c1)) {
            GLubyte t0 = c[0], t1 = c[1];
            c[0] = c[2]; c[1] = c[3]; c[2] = t0; c[3] = t1;
        }
        if (f == GL_COMPRESSED_RGBA_S3TC_DXT5_EXT && (b & 2) && p[b * bs] > p[b * bs + 1]) {
            GLubyte t = p[b * bs];
            p[b * bs] = p[b * bs + 1];
            p[b * bs + 1] = t;
        }
    }
}

static void cell(int c)
{
    glViewport((c % 6) * 50, 250 - (c / 6) * 50, 50, 50);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void filter(GLenum f)
{
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)f);
}

static unsigned checksum(const GLubyte *p, int n)
{
    unsigned h = 2166136261u;
    int i;
    for (i = 0; i < n; i++)
        h = (h ^ p[i]) * 16777619u;
    return h;
}

static void query(const char *what)
{
    GLint c = -1, f = -1, s = -1, r, a;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED, &c);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &f);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, &r);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_ALPHA_SIZE, &a);
    ct_check(what);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &s);
    printf("%s: compressed %d, internal format 0x%x, red %d alpha %d, size %d, ", what, c, f, r, a, s);
    ct_check("size query");
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(300, 300);
    static GLubyte data[4][16 * 16], back[4096], texels[16 * 16 * 4];
    GLuint tex[8], list;
    GLint v, n, list_formats[64];
    int c = 0, k, i;

    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glGenTextures(8, tex);

    /* Rows 0-1: the four formats, 16x16, nearest 1:1, nearest magnified, linear
     * with repeat, linear with clamp; each format's two rows' cells. */
    for (k = 0; k < 4; k++) {
        blocks(formats[k], data[k], 16);
        glBindTexture(GL_TEXTURE_2D, tex[k]);
        glCompressedTexImage2D(GL_TEXTURE_2D, 0, formats[k], 16, 16, 0, 16 * block_bytes(formats[k]),
                               data[k]);
        filter(GL_NEAREST);
        c = k < 2 ? k * 3 : 6 + (k - 2) * 3;
        glViewport((c % 6) * 50 + 17, 250 - (c / 6) * 50 + 17, 16, 16);
        tex_quad(-1, -1, 1, 1, 0, 0, 0, 1, 1);
        c++;
        cell(c++);
        tex_quad(-0.9f, -0.9f, 0.9f, 0.9f, 0, 0.1f, 0.2f, 0.6f, 0.7f);
        filter(GL_LINEAR);
        cell(c++);
        glRotatef(20.0f, 0, 0, 1);
        tex_quad(-0.8f, -0.8f, 0.8f, 0.8f, 0, -0.3f, -0.2f, 1.4f, 1.1f);
    }
    c = 12;
    for (k = 0; k < 4; k++) {
        glBindTexture(GL_TEXTURE_2D, tex[k]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
        cell(c++);
        tex_quad(-0.9f, -0.9f, 0.9f, 0.9f, 0, -0.1f, -0.1f, 0.9f, 1.05f);
    }

    /* Row 2, last two cells: a 10x6 DXT5 image (3x2 blocks, partial ones at the
     * edges), linear, then a block replaced by glCompressedTexSubImage2D at the
     * right edge (2 texels wide) and one inside. */
    glBindTexture(GL_TEXTURE_2D, tex[4]);
    blocks(GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, back, 6);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 10, 6, 0, 96, back);
    filter(GL_LINEAR);
    cell(c++);
    tex_quad(-0.9f, -0.9f, 0.9f, 0.9f, 0, 0, 0, 1, 1);
    filter(GL_NEAREST);
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 8, 4, 2, 2, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 16,
                              data[3]);
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 0, 4, 4, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 16,
                              data[3] + 16);
    cell(c++);
    tex_quad(-0.9f, -0.9f, 0.9f, 0.9f, 0, 0, 0, 1, 1);
    ct_check("drawn 1");

    /* Row 3: a DXT1 mipmap chain (8x8, 4x4, 2x2, 1x1) on a receding floor, linear
     * and nearest mipmapping. */
    glBindTexture(GL_TEXTURE_2D, tex[5]);
    for (i = 0; i < 4; i++) {
        int size = 8 >> i;
        blocks(GL_COMPRESSED_RGB_S3TC_DXT1_EXT, back, 4);
        glCompressedTexImage2D(GL_TEXTURE_2D, i, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, size, size, 0,
                               size >= 8 ? 32 : 8, back);
    }
    for (i = 0; i < 2; i++) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                        i ? GL_NEAREST_MIPMAP_NEAREST : GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glViewport(i * 150, 100, 150, 50);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-0.5, 0.5, -0.2, 0.2, 0.5, 100.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0); glVertex3f(-2.0f, -0.5f, -0.6f);
        glTexCoord2f(4, 0); glVertex3f(2.0f, -0.5f, -0.6f);
        glTexCoord2f(4, 40); glVertex3f(2.0f, -0.5f, -60.0f);
        glTexCoord2f(0, 40); glVertex3f(-2.0f, -0.5f, -60.0f);
        glEnd();
    }

    /* Row 4: an image compiled into a display list (its bytes changed after
     * compiling), a bad one in the same list failing when it runs; S3_s3tc's
     * GL_RGBA_S3TC as glCompressedTexImage2D's format. */
    glBindTexture(GL_TEXTURE_2D, tex[6]);
    filter(GL_NEAREST);
    memcpy(back, data[2], 256);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT3_EXT, 8, 8, 0, 64, back);
    glCompressedTexImage2D(GL_TEXTURE_2D, 1, GL_COMPRESSED_RGBA_S3TC_DXT3_EXT, 4, 4, 0, 15, back);
    glEndList();
    ct_check("compiled");
    memset(back, 0, sizeof back);
    glCallList(list);
    ct_check("list run");
    c = 24;
    cell(c++);
    tex_quad(-0.9f, -0.9f, 0.9f, 0.9f, 0, 0, 0, 1, 1);
    glBindTexture(GL_TEXTURE_2D, tex[7]);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA_S3TC, 8, 8, 0, 64, data[3] + 64);
    filter(GL_LINEAR);
    cell(c++);
    tex_quad(-0.9f, -0.9f, 0.9f, 0.9f, 0, 0, 0, 1, 1);
    query("GL_RGBA_S3TC blocks");
    printf("\n");
    ct_check("drawn 2");

    /* The images back: blocks and decoded texels. */
    for (k = 0; k < 4; k++) {
        int bytes = 16 * block_bytes(formats[k]);
        glBindTexture(GL_TEXTURE_2D, tex[k]);
        query("format");
        memset(back, 0, sizeof back);
        glGetCompressedTexImage(GL_TEXTURE_2D, 0, back);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
        printf("same blocks %d, texels %08x\n", memcmp(back, data[k], (size_t)bytes) == 0,
               checksum(texels, sizeof texels));
    }
    glBindTexture(GL_TEXTURE_2D, tex[4]);
    glGetCompressedTexImage(GL_TEXTURE_2D, 0, back);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    printf("10x6 after sub-images: blocks %08x texels %08x\n", checksum(back, 96),
           checksum(texels, 10 * 6 * 4));
    ct_check("read back");

    /* Formats, hint, generic formats. */
    glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &n);
    glGetIntegerv(GL_COMPRESSED_TEXTURE_FORMATS, list_formats);
    for (k = 0; k < 4; k++) {
        int listed = 0;
        for (i = 0; i < n && i < 64; i++)
            listed |= list_formats[i] == (GLint)formats[k];
        printf("0x%x listed %d\n", formats[k], listed);
    }
    glGetIntegerv(GL_TEXTURE_COMPRESSION_HINT, &v);
    printf("hint 0x%x", v);
    glHint(GL_TEXTURE_COMPRESSION_HINT, GL_NICEST);
    glGetIntegerv(GL_TEXTURE_COMPRESSION_HINT, &v);
    printf(" then 0x%x\n", v);
    {
        static const GLenum generic[] = {GL_COMPRESSED_ALPHA, GL_COMPRESSED_INTENSITY,
                                         GL_COMPRESSED_RGB, GL_COMPRESSED_RGBA,
                                         GL_COMPRESSED_RGB_S3TC_DXT1_EXT,
                                         GL_COMPRESSED_RGBA_S3TC_DXT1_EXT,
                                         GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, GL_RGB_S3TC,
                                         GL_RGB4_S3TC, GL_RGBA_S3TC, GL_RGBA4_S3TC};
        char what[64];
        tex_checker(texels, 6, 5, 2);
        glBindTexture(GL_TEXTURE_2D, tex[0]);
        for (k = 0; k < (int)(sizeof generic / sizeof generic[0]); k++) {
            glTexImage2D(GL_TEXTURE_2D, 0, (GLint)generic[k], 6, 5, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                         texels);
            sprintf(what, "glTexImage2D 0x%x", generic[k]);
            query(what);
            printf("\n");
        }
        glTexImage1D(GL_TEXTURE_1D, 0, GL_COMPRESSED_RGB, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
        glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_COMPRESSED, &v);
        printf("1D GL_COMPRESSED_RGB: compressed %d", v);
        glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
        printf(", internal format 0x%x\n", v);
        glTexImage3D(GL_TEXTURE_3D, 0, GL_COMPRESSED_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     texels);
        glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_COMPRESSED, &v);
        printf("3D GL_COMPRESSED_RGBA: compressed %d", v);
        glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
        printf(", internal format 0x%x\n", v);
        glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 0, 0, 8, 8, 0);
        query("glCopyTexImage2D DXT1");
        printf("\n");
    }
    ct_check("formats");

    /* Errors, as Mesa gives them. */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
#define TRY(what, call) do { call; ct_check(what); } while (0)
    TRY("1D", glCompressedTexImage1D(GL_TEXTURE_1D, 0, formats[0], 8, 0, 16, data[0]));
    TRY("3D", glCompressedTexImage3D(GL_TEXTURE_3D, 0, formats[0], 8, 8, 1, 0, 32, data[0]));
    TRY("GL_RGBA", glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, 32, data[0]));
    TRY("generic", glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB, 8, 8, 0, 32, data[0]));
    TRY("size 31", glCompressedTexImage2D(GL_TEXTURE_2D, 0, formats[0], 8, 8, 0, 31, data[0]));
    TRY("size -1", glCompressedTexImage2D(GL_TEXTURE_2D, 0, formats[0], 8, 8, 0, -1, data[0]));
    TRY("border", glCompressedTexImage2D(GL_TEXTURE_2D, 0, formats[0], 8, 8, 1, 32, data[0]));
    TRY("level -1", glCompressedTexImage2D(GL_TEXTURE_2D, -1, formats[0], 8, 8, 0, 32, data[0]));
    TRY("level 15", glCompressedTexImage2D(GL_TEXTURE_2D, 15, formats[0], 8, 8, 0, 32, data[0]));
    TRY("width -4", glCompressedTexImage2D(GL_TEXTURE_2D, 0, formats[0], -4, 8, 0, 32, data[0]));
    TRY("width 20000", glCompressedTexImage2D(GL_TEXTURE_2D, 0, formats[0], 20000, 4, 0, 40000, NULL));
    TRY("target 1D", glCompressedTexImage2D(GL_TEXTURE_1D, 0, formats[0], 8, 8, 0, 32, data[0]));
    TRY("proxy", glCompressedTexImage2D(GL_PROXY_TEXTURE_2D, 0, formats[3], 8, 8, 0, 64, NULL));
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED, &v);
    printf("proxy compressed %d\n", v);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
    printf("proxy internal format 0x%x\n", v);
    TRY("proxy size query", glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &v));
    TRY("NULL image", glCompressedTexImage2D(GL_TEXTURE_2D, 0, formats[0], 10, 6, 0, 48, NULL));
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_COMPRESSED, &v);
    printf("no image compressed %d\n", v);
    TRY("no image size", glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &v));
    TRY("get no image", glGetCompressedTexImage(GL_TEXTURE_2D, 1, back));
    TRY("get level -1", glGetCompressedTexImage(GL_TEXTURE_2D, -1, back));
    TRY("get proxy", glGetCompressedTexImage(GL_PROXY_TEXTURE_2D, 0, back));
    TRY("get 3D none", glGetCompressedTexImage(GL_TEXTURE_3D, 1, back));
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    TRY("get uncompressed", glGetCompressedTexImage(GL_TEXTURE_2D, 1, back));
    TRY("sub", glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 0, 4, 4, formats[0], 8, data[0]));
    TRY("sub edge", glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 8, 4, 2, 2, formats[0], 8, data[0]));
    TRY("sub x 2", glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 2, 0, 4, 4, formats[0], 8, data[0]));
    TRY("sub width 2", glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 4, formats[0], 8, data[0]));
    TRY("sub outside", glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 8, 0, 4, 4, formats[0], 8, data[0]));
    TRY("sub size 9", glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, formats[0], 9, data[0]));
    TRY("sub other format", glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, formats[3], 16, data[0]));
    TRY("sub GL_RGBA", glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, 8, data[0]));
    TRY("sub no level", glCompressedTexSubImage2D(GL_TEXTURE_2D, 3, 0, 0, 4, 4, formats[0], 8, data[0]));
    TRY("sub x -4", glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, -4, 0, 4, 4, formats[0], 8, data[0]));
    TRY("sub width -4", glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, -4, 4, formats[0], 8, data[0]));
    TRY("sub empty", glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, formats[0], 0, data[0]));
    TRY("sub uncompressed", glCompressedTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 4, 4, formats[0], 8, data[0]));
    TRY("sub 1D", glCompressedTexSubImage1D(GL_TEXTURE_1D, 0, 0, 4, formats[0], 8, data[0]));
    TRY("sub 3D", glCompressedTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 4, 4, 1, formats[0], 8, data[0]));
    TRY("glTexSubImage2D x 2", glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    TRY("glTexSubImage2D width 3", glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 3, 4, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    TRY("glTexSubImage2D to the edge", glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 6, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    TRY("glCopyTexSubImage2D", glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 4, 4));
    TRY("glCopyTexSubImage2D x 1", glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 0, 0, 4, 4));
    TRY("glCopyTexImage2D border", glCopyTexImage2D(GL_TEXTURE_2D, 0, formats[0], 0, 0, 8, 8, 1));
    TRY("glTexImage2D border", glTexImage2D(GL_TEXTURE_2D, 0, formats[0], 8, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    TRY("glTexImage1D DXT1", glTexImage1D(GL_TEXTURE_1D, 0, formats[0], 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    TRY("glTexImage3D DXT1", glTexImage3D(GL_TEXTURE_3D, 0, formats[0], 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    TRY("glTexImage2D depth", glTexImage2D(GL_TEXTURE_2D, 0, formats[0], 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, texels));
    printf("extensions: %d %d %d\n",
           strstr((const char *)glGetString(GL_EXTENSIONS), "GL_ARB_texture_compression ") != NULL,
           strstr((const char *)glGetString(GL_EXTENSIONS), "GL_EXT_texture_compression_s3tc ") != NULL,
           strstr((const char *)glGetString(GL_EXTENSIONS), "GL_S3_s3tc ") != NULL);
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
