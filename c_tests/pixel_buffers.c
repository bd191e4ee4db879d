/* pixel_buffers: ARB_pixel_buffer_object. With a buffer bound to
 * GL_PIXEL_UNPACK_BUFFER the image pointer of glTexImage2D/3D, glTexSubImage2D,
 * glCompressedTexImage2D, glDrawPixels, glBitmap, glPolygonStipple and glPixelMapfv is
 * an offset into it; with one bound to GL_PIXEL_PACK_BUFFER glReadPixels,
 * glGetTexImage, glGetCompressedTexImage, glGetPolygonStipple and glGetPixelMapfv write
 * there (mapped and printed as checksums). Display lists copy the image out of the
 * buffer when they are compiled. The bindings' queries and glPushClientAttrib, and the
 * GL_INVALID_OPERATION cases (past the end, mapped, misaligned offsets), in Mesa's order
 * where Mesa checks nothing (an invalid raster position, an empty image). */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

#define OFFSET(n) ((GLvoid *)(size_t)(n))

/* FNV-1a over n bytes. */
static unsigned checksum(const void *p, size_t n)
{
    const unsigned char *b = (const unsigned char *)p;
    unsigned h = 2166136261u;
    size_t i;
    for (i = 0; i < n; i++)
        h = (h ^ b[i]) * 16777619u;
    return h;
}

/* Maps the bound pack buffer and prints the checksum of n bytes at offset. */
static void print_pack(const char *what, size_t offset, size_t n)
{
    const unsigned char *p = glMapBuffer(GL_PIXEL_PACK_BUFFER, GL_READ_ONLY);
    if (!p) {
        printf("%s: not mapped\n", what);
        ct_errors(what);
        return;
    }
    printf("%s: %08x\n", what, checksum(p + offset, n));
    glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
}

/* Copies n bytes at offset of the bound pack buffer to dst through a mapping. */
static int copy_pack(void *dst, size_t offset, size_t n)
{
    const unsigned char *p = glMapBuffer(GL_PIXEL_PACK_BUFFER, GL_READ_ONLY);
    if (!p)
        return 0;
    memcpy(dst, p + offset, n);
    glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
    return 1;
}

static void print_bindings(const char *what)
{
    GLint pack = -1, unpack = -1;
    glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &pack);
    glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &unpack);
    printf("%s: pack %d unpack %d\n", what, pack, unpack);
}

/* Fills the bound unpack buffer's bytes [offset, offset + n) with `data`. */
static void put(size_t offset, const void *data, size_t n)
{
    glBufferSubData(GL_PIXEL_UNPACK_BUFFER, (GLintptr)offset, (GLsizeiptr)n, data);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(128, 128);
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    GLuint bufs[4], tex[3], list;
    GLubyte texels[16 * 16 * 4], image[24 * 24 * 4], bits[32 * 4 * 2], stipple[32 * 4];
    GLushort wide[8 * 8 * 4];
    GLfloat map[8], got[8];
    GLubyte dxt1[8] = {0x00, 0xf8, 0xe0, 0x07, 0x50, 0x50, 0x50, 0x50};
    GLint size = -1;
    void *p;
    int i, j;

    printf("extensions listed: ARB %d EXT %d\n",
           strstr(ext, "GL_ARB_pixel_buffer_object ") != NULL,
           strstr(ext, "GL_EXT_pixel_buffer_object ") != NULL);
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 128, 128);

    for (j = 0; j < 16; j++)
        for (i = 0; i < 16; i++) {
            GLubyte *t = texels + (j * 16 + i) * 4;
            int on = ((i / 4) + (j / 4)) % 2;
            t[0] = (GLubyte)(on ? 240 : 16 * i);
            t[1] = (GLubyte)(on ? 200 : 16 * j);
            t[2] = (GLubyte)(on ? 40 : 128);
            t[3] = 255;
        }
    for (j = 0; j < 24; j++)
        for (i = 0; i < 24; i++) {
            GLubyte *t = image + (j * 24 + i) * 4;
            t[0] = (GLubyte)(10 * i);
            t[1] = (GLubyte)(250 - 10 * j);
            t[2] = (GLubyte)((i ^ j) * 8);
            t[3] = 255;
        }
    for (i = 0; i < (int)sizeof(bits); i++)
        bits[i] = (GLubyte)(i % 3 == 0 ? 0xF0 : i % 3 == 1 ? 0x3C : 0xA5);
    for (i = 0; i < (int)sizeof(stipple); i++)
        stipple[i] = (GLubyte)((i / 4) % 2 ? 0xCC : 0x33);
    for (i = 0; i < 8 * 8; i++) {
        wide[i * 4 + 0] = (GLushort)(257 * 200);
        wide[i * 4 + 1] = (GLushort)(257 * (i * 4));
        wide[i * 4 + 2] = (GLushort)(257 * 60);
        wide[i * 4 + 3] = 65535;
    }
    for (i = 0; i < 8; i++)
        map[i] = (float)i / 8.0f;

    print_bindings("initial");
    glGenBuffers(4, bufs);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, bufs[0]);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, bufs[1]);
    print_bindings("bound");
    {
        GLint arb = -1, ext_name = -1;
        glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING_ARB, &arb);
        glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING_EXT, &ext_name);
        printf("by the ARB and EXT names: pack %d unpack %d\n", arb, ext_name);
    }
    ct_check("bind");
    glBufferData(GL_PIXEL_UNPACK_BUFFER, 8192, NULL, GL_STATIC_DRAW);
    glGetBufferParameteriv(GL_PIXEL_UNPACK_BUFFER, GL_BUFFER_SIZE, &size);
    printf("unpack buffer size %d\n", size);
    put(64, texels, sizeof(texels));
    put(1088, image, sizeof(image));
    put(3400, bits, sizeof(bits));
    put(3657, stipple, sizeof(stipple));
    put(3800, map, sizeof(map));
    put(3840, wide, sizeof(wide));
    put(4400, dxt1, sizeof(dxt1));
    ct_check("fill");

    /* a texture from offset 64, a sub-image from the 16-bit colours */
    glGenTextures(3, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(64));
    ct_check("glTexImage2D from the buffer");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 8, 8, GL_RGBA, GL_UNSIGNED_SHORT, OFFSET(3840));
    ct_check("glTexSubImage2D from the buffer");
    ct_textured_quad(8, 8, 48);

    /* glGetTexImage into the pack buffer at offset 16 */
    glBufferData(GL_PIXEL_PACK_BUFFER, 4096, NULL, GL_STREAM_READ);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(16));
    ct_check("glGetTexImage into the buffer");
    print_pack("texture", 16, 16 * 16 * 4);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(3072));
    ct_check("glGetTexImage up to the end");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(3073));
    ct_check("glGetTexImage past the end");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_SHORT, OFFSET(1));
    ct_check("glGetTexImage misaligned");

    /* a compressed texture from the buffer, read back compressed into the pack buffer */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, 8,
                           OFFSET(4400));
    ct_check("glCompressedTexImage2D from the buffer");
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, 8,
                           OFFSET(8190));
    ct_check("glCompressedTexImage2D past the end");
    glGetCompressedTexImage(GL_TEXTURE_2D, 0, OFFSET(5));
    ct_check("glGetCompressedTexImage into the buffer");
    print_pack("compressed", 5, 8);
    glGetCompressedTexImage(GL_TEXTURE_2D, 0, OFFSET(4090));
    ct_check("glGetCompressedTexImage past the end");
    ct_textured_quad(60, 8, 8);

    /* a 3D texture from the buffer, read back into client memory */
    glBindTexture(GL_TEXTURE_3D, tex[2]);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 OFFSET(1088));
    ct_check("glTexImage3D from the buffer");
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    {
        GLubyte back[4 * 4 * 4 * 4];
        glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
        printf("3D texture: %08x (buffer %08x)\n", checksum(back, sizeof(back)),
               checksum(image, sizeof(back)));
    }
    glBindBuffer(GL_PIXEL_PACK_BUFFER, bufs[1]);

    /* glDrawPixels with a row length and skips, glBitmap at an odd offset */
    glRasterPos2i(72, 8);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 24);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glDrawPixels(20, 20, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(1088));
    ct_check("glDrawPixels from the buffer");
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glColor3f(1, 0.5f, 0);
    glRasterPos2i(100, 8);
    glBitmap(20, 16, 0, 0, 0, 0, OFFSET(3400));
    ct_check("glBitmap from the buffer");
    glColor3f(1, 1, 1);

    /* glReadPixels into the pack buffer: the drawn pixels at offset 4 */
    glReadPixels(72, 8, 20, 20, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(4));
    ct_check("glReadPixels into the buffer");
    print_pack("drawn pixels", 4, 20 * 20 * 4);
    glReadPixels(100, 8, 20, 16, GL_RGBA, GL_UNSIGNED_SHORT, OFFSET(2));
    ct_check("glReadPixels GL_UNSIGNED_SHORT at offset 2");
    print_pack("bitmap", 2, 20 * 16 * 8);
    glReadPixels(72, 8, 20, 20, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(2600));
    ct_check("glReadPixels past the end");
    glReadPixels(72, 8, 2, 2, GL_RGBA, GL_FLOAT, OFFSET(6));
    ct_check("glReadPixels GL_FLOAT at offset 6");
    glReadPixels(72, 8, 2, 2, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, OFFSET(2));
    ct_check("glReadPixels packed at offset 2");
    glReadPixels(72, 8, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(3));
    ct_check("glReadPixels GL_UNSIGNED_BYTE at offset 3");
    p = glMapBuffer(GL_PIXEL_PACK_BUFFER, GL_READ_WRITE);
    glReadPixels(72, 8, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(0));
    ct_check("glReadPixels while mapped");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(0));
    ct_check("glGetTexImage while mapped");
    glGetPolygonStipple(OFFSET(0));
    ct_check("glGetPolygonStipple while mapped");
    glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, OFFSET(0));
    ct_check("glGetPixelMapfv while mapped");
    glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
    (void)p;

    /* polygon stipple from and to the buffers */
    glPolygonStipple(OFFSET(3657));
    ct_check("glPolygonStipple from the buffer");
    glEnable(GL_POLYGON_STIPPLE);
    glColor3f(0.3f, 0.9f, 0.6f);
    glRecti(8, 72, 40, 104);
    glDisable(GL_POLYGON_STIPPLE);
    glColor3f(1, 1, 1);
    glGetPolygonStipple(OFFSET(7));
    ct_check("glGetPolygonStipple into the buffer");
    print_pack("stipple", 7, 128);
    glGetPolygonStipple(OFFSET(4000));
    ct_check("glGetPolygonStipple past the end");

    /* pixel maps from and to the buffers */
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 8, OFFSET(3800));
    ct_check("glPixelMapfv from the buffer");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 8, OFFSET(3802));
    ct_check("glPixelMapfv misaligned");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 8, OFFSET(8180));
    ct_check("glPixelMapfv past the end");
    glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, OFFSET(12));
    ct_check("glGetPixelMapfv into the buffer");
    if (copy_pack(got, 12, sizeof(got)))
        ct_print_floats("R to R map", got, 8);
    glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, OFFSET(2));
    ct_check("glGetPixelMapfv misaligned");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, map);
    ct_check("glPixelMapfv with a client pointer");

    /* a list compiled while the buffer is bound keeps the image of then */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glRasterPos2i(72, 40);
    glDrawPixels(24, 24, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(1088));
    glRasterPos2i(100, 40);
    glBitmap(20, 16, 0, 0, 0, 0, OFFSET(3400));
    glEndList();
    ct_check("compile");
    glNewList(glGenLists(1), GL_COMPILE);
    glDrawPixels(24, 24, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(8000));
    ct_check("compile past the end");
    glEndList();
    memset(image, 0, sizeof(image));
    memset(bits, 0xFF, sizeof(bits));
    put(1088, image, sizeof(image));
    put(3400, bits, sizeof(bits));
    glColor3f(0.2f, 0.6f, 1.0f);
    glCallList(list);
    ct_check("call");
    glColor3f(1, 1, 1);

    /* the unpack errors */
    glDrawPixels(24, 24, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(8000));
    ct_check("glDrawPixels past the end");
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_SHORT, OFFSET(1));
    ct_check("glDrawPixels misaligned");
    glDrawPixels(0, 2, GL_RGBA, GL_UNSIGNED_SHORT, OFFSET(1));
    ct_check("glDrawPixels empty, misaligned");
    glDrawPixels(2, 2, GL_RGBA, GL_FLOAT, OFFSET(6));
    ct_check("glDrawPixels GL_FLOAT at offset 6");
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, OFFSET(2));
    ct_check("glDrawPixels bad format and type first");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(0));
    ct_check("glTexImage2D past the end");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_INT, OFFSET(2));
    ct_check("glTexImage2D misaligned");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, 0, GL_RGBA, GL_UNSIGNED_INT, OFFSET(2));
    ct_check("glTexImage2D empty, misaligned");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(8190));
    ct_check("glTexSubImage2D past the end");
    glBitmap(32, 32, 0, 0, 0, 0, OFFSET(8100));
    ct_check("glBitmap past the end");
    glPolygonStipple(OFFSET(8100));
    ct_check("glPolygonStipple past the end");
    p = glMapBuffer(GL_PIXEL_UNPACK_BUFFER, GL_WRITE_ONLY);
    ct_check("map the unpack buffer");
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(0));
    ct_check("glDrawPixels while mapped");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(0));
    ct_check("glTexSubImage2D while mapped");
    glBitmap(8, 8, 0, 0, 0, 0, OFFSET(0));
    ct_check("glBitmap while mapped");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, OFFSET(0));
    ct_check("glPixelMapfv while mapped");
    glPolygonStipple(OFFSET(0));
    ct_check("glPolygonStipple while mapped");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(0));
    ct_check("glTexImage2D while mapped");
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, 8,
                           OFFSET(4400));
    ct_check("glCompressedTexImage2D while mapped");
    glNewList(glGenLists(1), GL_COMPILE);
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(0));
    glPolygonStipple(OFFSET(0));
    glBitmap(8, 8, 0, 0, 0, 0, OFFSET(0));
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(0));
    glEndList();
    ct_check("compile while mapped");
    glRasterPos2i(-10, 10);
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(0));
    ct_check("glDrawPixels while mapped, raster position invalid");
    glUnmapBuffer(GL_PIXEL_UNPACK_BUFFER);
    (void)p;

    /* the other commands: integer maps, 1D and 3D (sub-)images, a compressed sub-image,
     * a proxy, a list compiled and executed, an empty buffer, clipped reads */
    {
        static const GLuint umap[4] = {0, 3, 1, 2};
        static const GLushort smap[4] = {0, 21845, 43690, 65535};
        static const GLuint stencil_map[2] = {0, 5};
        GLuint t1, l2, uv[4];
        put(5000, umap, sizeof(umap));
        put(5016, smap, sizeof(smap));
        glPixelMapuiv(GL_PIXEL_MAP_I_TO_I, 4, OFFSET(5000));
        ct_check("glPixelMapuiv from the buffer");
        glPixelMapusv(GL_PIXEL_MAP_I_TO_R, 4, OFFSET(5016));
        ct_check("glPixelMapusv from the buffer");
        glPixelMapuiv(GL_PIXEL_MAP_I_TO_I, 4, OFFSET(5002));
        ct_check("glPixelMapuiv misaligned");
        glPixelMapusv(GL_PIXEL_MAP_I_TO_R, 4, OFFSET(5017));
        ct_check("glPixelMapusv misaligned");
        glGetPixelMapuiv(GL_PIXEL_MAP_I_TO_I, OFFSET(100));
        ct_check("glGetPixelMapuiv into the buffer");
        if (copy_pack(uv, 100, 4 * sizeof(GLuint)))
            printf("index map: %u %u %u %u\n", uv[0], uv[1], uv[2], uv[3]);
        put(5032, stencil_map, sizeof(stencil_map));
        glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 2, OFFSET(5032));
        glGetPixelMapuiv(GL_PIXEL_MAP_S_TO_S, OFFSET(240));
        ct_check("glGetPixelMapuiv(GL_PIXEL_MAP_S_TO_S) into the buffer");
        if (copy_pack(uv, 240, 2 * sizeof(GLuint)))
            printf("stencil map: %u %u\n", uv[0], uv[1]);
        glGetPixelMapusv(GL_PIXEL_MAP_I_TO_R, OFFSET(200));
        ct_check("glGetPixelMapusv into the buffer");
        print_pack("red map", 200, 8);
        glGetPixelMapusv(GL_PIXEL_MAP_I_TO_R, OFFSET(201));
        ct_check("glGetPixelMapusv misaligned");
        glGetPixelMapuiv(GL_PIXEL_MAP_I_TO_I, OFFSET(4090));
        ct_check("glGetPixelMapuiv past the end");

        glGenTextures(1, &t1);
        glBindTexture(GL_TEXTURE_1D, t1);
        glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(64));
        ct_check("glTexImage1D from the buffer");
        glTexSubImage1D(GL_TEXTURE_1D, 0, 4, 4, GL_RGBA, GL_UNSIGNED_SHORT, OFFSET(3840));
        ct_check("glTexSubImage1D from the buffer");
        glTexSubImage1D(GL_TEXTURE_1D, 0, 4, 4, GL_RGBA, GL_UNSIGNED_SHORT, OFFSET(3841));
        ct_check("glTexSubImage1D misaligned");
        glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(8180));
        ct_check("glTexImage1D past the end");
        glGetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(300));
        print_pack("1D texture", 300, 64);
        glBindTexture(GL_TEXTURE_3D, tex[2]);
        glTexSubImage3D(GL_TEXTURE_3D, 0, 1, 1, 1, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE,
                        OFFSET(64));
        ct_check("glTexSubImage3D from the buffer");
        glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 4, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE,
                        OFFSET(8000));
        ct_check("glTexSubImage3D past the end");
        glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(400));
        print_pack("3D texture", 400, 256);
        glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(3900));
        ct_check("glGetTexImage 3D past the end");
        glBindTexture(GL_TEXTURE_2D, tex[1]);
        glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_COMPRESSED_RGB_S3TC_DXT1_EXT,
                                  8, OFFSET(64));
        ct_check("glCompressedTexSubImage2D from the buffer");
        glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_COMPRESSED_RGB_S3TC_DXT1_EXT,
                                  8, OFFSET(8188));
        ct_check("glCompressedTexSubImage2D past the end");
        glGetCompressedTexImage(GL_TEXTURE_2D, 0, OFFSET(700));
        print_pack("compressed sub-image", 700, 8);
        glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     OFFSET(0));
        ct_check("proxy past the end");

        l2 = glGenLists(1);
        glNewList(l2, GL_COMPILE_AND_EXECUTE);
        glRasterPos2i(100, 72);
        glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(64));
        glEndList();
        ct_check("compile and execute");

        glBindBuffer(GL_PIXEL_UNPACK_BUFFER, bufs[3]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(0));
        ct_check("empty glTexImage2D from an empty buffer");
        glDrawPixels(0, 4, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(0));
        ct_check("empty glDrawPixels from an empty buffer");
        glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, OFFSET(0));
        ct_check("glPixelMapfv from an empty buffer");
        glBindBuffer(GL_PIXEL_UNPACK_BUFFER, bufs[0]);

        glReadPixels(120, 120, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(3072));
        ct_check("glReadPixels clipped, up to the end");
        glReadPixels(120, 120, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(3328));
        ct_check("glReadPixels clipped, past the end unclipped");
        print_pack("clipped read", 3072, 1024);
        glReadPixels(120, 120, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(3900));
        ct_check("glReadPixels clipped, past the end");
        glReadPixels(200, 200, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(4090));
        ct_check("glReadPixels outside, past the end");
    }

    /* targets and the client attribute stack */
    glBindBuffer(GL_PIXEL_PACK_BUFFER_BINDING, bufs[2]);
    ct_check("glBindBuffer(GL_PIXEL_PACK_BUFFER_BINDING)");
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glBufferData(GL_PIXEL_UNPACK_BUFFER, 16, NULL, GL_STATIC_DRAW);
    ct_check("glBufferData with no unpack buffer");
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, bufs[2]);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, bufs[3]);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    print_bindings("pushed, rebound");
    glPopClientAttrib();
    print_bindings("popped");
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, bufs[3]);
    glPopClientAttrib();
    print_bindings("vertex array bit");
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glDeleteBuffers(1, &bufs[1]);
    print_bindings("pack buffer deleted");
    glPopClientAttrib();
    print_bindings("popped over the deleted one");
    printf("deleted is a buffer: %d\n", glIsBuffer(bufs[1]));
    ct_check("stack");

    /* no buffer bound: client memory again */
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    glRasterPos2i(8, 110);
    glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    ct_check("client glDrawPixels");

    ct_finish(&win, out);
    return 0;
}
