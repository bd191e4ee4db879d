/* osmesa_types: one picture drawn into an OSMesa buffer of every format and type Mesa
 * takes (GL_UNSIGNED_BYTE RGBA, BGRA, ARGB; GL_UNSIGNED_SHORT_5_6_5; GL_UNSIGNED_SHORT
 * and GL_FLOAT RGBA, BGRA, ARGB), to compare the caller's buffer and glReadPixels in
 * GL_FLOAT with Mesa's in every bit. The picture: clears (one out of [0, 1], which a
 * float buffer keeps), a smooth triangle, a lit quad, a blended and an additive rect
 * (past 1 in a float buffer), a textured quad, a fogged quad, glDrawPixels of float
 * data, glCopyPixels (a blit, and zoomed), glAccum, with GL_DITHER on. Prints, per
 * buffer: whether OSMesaMakeCurrent took it, GL_*_BITS, and (by glReadPixels) a few
 * values. The image is each buffer brought
 * to 8 bits a channel side by side; the raw records (ct_raw_write) are every buffer's
 * values and its glReadPixels(GL_RGBA, GL_FLOAT), which tests/c_tests.rs compares with
 * Mesa's bit for bit. OSMESA_RGB is only asked whether it is taken: Mesa 22.3 renders
 * garbage into 3-channel buffers. OSMESA_BGR is left out: Mesa 22.3 creates the
 * context but refuses it every type (no gallium format), where softgl takes it with
 * GL_UNSIGNED_BYTE. */
#include "common.h"

#define W 48
#define H 32

struct buffer_kind {
    const char *name;
    GLenum format, type;
    int channels, size;
};

static const struct buffer_kind kinds[] = {
    { "RGBA ubyte", OSMESA_RGBA, GL_UNSIGNED_BYTE, 4, 1 },
    { "BGRA ubyte", OSMESA_BGRA, GL_UNSIGNED_BYTE, 4, 1 },
    { "ARGB ubyte", OSMESA_ARGB, GL_UNSIGNED_BYTE, 4, 1 },
    { "565", OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, 1, 2 },
    { "RGBA ushort", OSMESA_RGBA, GL_UNSIGNED_SHORT, 4, 2 },
    { "BGRA ushort", OSMESA_BGRA, GL_UNSIGNED_SHORT, 4, 2 },
    { "ARGB ushort", OSMESA_ARGB, GL_UNSIGNED_SHORT, 4, 2 },
    { "RGBA float", OSMESA_RGBA, GL_FLOAT, 4, 4 },
    { "BGRA float", OSMESA_BGRA, GL_FLOAT, 4, 4 },
    { "ARGB float", OSMESA_ARGB, GL_FLOAT, 4, 4 },
};
#define KINDS ((int)(sizeof(kinds) / sizeof(kinds[0])))

static void draw(void)
{
    static const GLfloat light_pos[4] = { 0.3f, 0.5f, 1.0f, 0.0f };
    static const GLfloat diffuse[4] = { 0.9f, 0.7f, 0.35f, 0.8f };
    static const GLfloat fog_color[4] = { 0.15f, 0.25f, 0.9f, 1.0f };
    static GLubyte texels[4 * 4 * 4];
    static GLfloat image[6 * 5 * 4];
    GLuint tex;
    int i;

    glClearColor(0.3f, 0.6f, 0.1f, 0.7f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
    ct_pixel_projection(0, 0, W, H);

    /* A clear out of [0, 1] in a corner. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(40, 26, 8, 6);
    glClearColor(1.5f, -0.25f, 0.5f, 2.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);

    /* Smooth triangle. */
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 0.1f, 0.0f, 1.0f); glVertex2f(1, 1);
    glColor4f(0.0f, 0.9f, 0.3f, 0.5f); glVertex2f(23, 3);
    glColor4f(0.2f, 0.0f, 1.0f, 0.25f); glVertex2f(9, 15);
    glEnd();

    /* Lit quad, a normal per vertex. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glBegin(GL_QUADS);
    glNormal3f(-0.5f, -0.3f, 0.8f); glVertex2f(25, 1);
    glNormal3f(0.6f, -0.2f, 0.7f); glVertex2f(38, 1);
    glNormal3f(0.4f, 0.5f, 0.75f); glVertex2f(38, 14);
    glNormal3f(-0.3f, 0.6f, 0.7f); glVertex2f(25, 14);
    glEnd();
    glDisable(GL_LIGHTING);

    /* Blended over the triangle, then additive over the lit quad. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.8f, 0.9f, 0.05f, 0.35f);
    glRectf(6, 4, 20, 12);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor4f(0.55f, 0.45f, 0.7f, 0.6f);
    glRectf(30, 6, 45, 18);
    glDisable(GL_BLEND);

    /* Textured quad: a 4x4 RGBA8 texture, linear, modulated by a smooth colour. */
    for (i = 0; i < 4 * 4 * 4; i++)
        texels[i] = (GLubyte)((i * 53 + 17) & 0xFF);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glColor4f(1.0f, 0.8f, 0.6f, 1.0f); glTexCoord2f(0, 0); glVertex2f(1, 17);
    glColor4f(0.7f, 1.0f, 0.9f, 0.9f); glTexCoord2f(1, 0); glVertex2f(15, 17);
    glColor4f(0.9f, 0.6f, 1.0f, 0.8f); glTexCoord2f(1, 1); glVertex2f(15, 31);
    glColor4f(0.6f, 0.9f, 0.7f, 1.0f); glTexCoord2f(0, 1); glVertex2f(1, 31);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &tex);

    /* Fogged quad, depth from 0 to -1 across it. */
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 1.2f);
    glFogfv(GL_FOG_COLOR, fog_color);
    glColor4f(0.95f, 0.5f, 0.2f, 1.0f);
    glBegin(GL_QUADS);
    glVertex3f(17, 20, 0.0f);
    glVertex3f(30, 20, 0.0f);
    glVertex3f(30, 31, 0.95f);
    glVertex3f(17, 31, 0.95f);
    glEnd();
    glDisable(GL_FOG);

    /* glDrawPixels of float data. */
    for (i = 0; i < 6 * 5 * 4; i++)
        image[i] = (float)((i * 37 + 11) % 101) / 100.0f;
    glRasterPos2i(32, 21);
    glDrawPixels(6, 5, GL_RGBA, GL_FLOAT, image);
    /* glCopyPixels of it (Mesa's blit), and of the blended rect scaled (drawn). */
    glRasterPos2i(40, 0);
    glCopyPixels(32, 21, 6, 5, GL_COLOR);
    glPixelZoom(2.0f, 1.0f);
    glRasterPos2i(39, 26);
    glCopyPixels(10, 6, 4, 4, GL_COLOR);
    glPixelZoom(1.0f, 1.0f);

    /* glAccum: the picture so far at 0.5, plus a third of itself back. */
    glAccum(GL_LOAD, 0.5f);
    glAccum(GL_ACCUM, 0.3333f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(9, 17, 12, 15);
    glAccum(GL_RETURN, 1.0f);
    glDisable(GL_SCISSOR_TEST);
    glFinish();
}

/* A buffer's value at (pixel i, channel c), in [0, 1] or beyond for floats. */
static double value(const struct buffer_kind *k, const unsigned char *buf, int i, int c)
{
    const unsigned char *p = buf + (size_t)i * k->channels * k->size;
    unsigned short u;
    float f;
    if (k->channels == 1) {
        static const int shift[4] = { 11, 5, 0, 0 }, max[4] = { 31, 63, 31, 1 };
        memcpy(&u, p, 2);
        return c == 3 ? 1.0 : (double)((u >> shift[c]) & max[c]) / max[c];
    }
    if (k->size == 1) {
        /* The bytes in the format's order. */
        static const int order[3][4] = { { 0, 1, 2, 3 }, { 2, 1, 0, 3 }, { 1, 2, 3, 0 } };
        int o = k->format == OSMESA_BGRA ? 1 : k->format == OSMESA_ARGB ? 2 : 0;
        return p[order[o][c]] / 255.0;
    }
    /* 16-bit and float buffers are R, G, B, A whatever the format. */
    if (k->size == 2) {
        memcpy(&u, p + 2 * c, 2);
        return u / 65535.0;
    }
    memcpy(&f, p + 4 * c, 4);
    return f;
}

static unsigned char to8(double v)
{
    double r = v * 255.0 + 0.5;
    return (unsigned char)(r < 0 ? 0 : r > 255 ? 255 : r);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    FILE *raw = ct_raw_open();
    unsigned char *canvas = (unsigned char *)calloc((size_t)KINDS * (W + 2) * H, 4);
    static float readback[W * H * 4];
    static float small[4 * 4 * 4];
    static const GLenum bit_names[8] = { GL_RED_BITS, GL_GREEN_BITS, GL_BLUE_BITS,
                                         GL_ALPHA_BITS, GL_DEPTH_BITS, GL_STENCIL_BITS,
                                         GL_ACCUM_RED_BITS, GL_ACCUM_ALPHA_BITS };
    OSMesaContext ctx;
    int n, i, c;

    for (n = 0; n < KINDS; n++) {
        const struct buffer_kind *k = &kinds[n];
        size_t bytes = (size_t)W * H * k->channels * k->size;
        unsigned char *buf = (unsigned char *)malloc(bytes);
        GLint bits[8];
        char label[80];
        memset(buf, 0x5A, bytes);
        ctx = OSMesaCreateContextExt(k->format, 24, 8, 16, NULL);
        printf("%s: make current %d\n", k->name, OSMesaMakeCurrent(ctx, buf, k->type, W, H));
        for (i = 0; i < 8; i++)
            glGetIntegerv(bit_names[i], &bits[i]);
        sprintf(label, "%s: bits r g b a depth stencil accum-r accum-a", k->name);
        ct_print_ints(label, bits, 8);
        draw();
        glReadPixels(0, 0, W, H, GL_RGBA, GL_FLOAT, readback);
        sprintf(label, "%s: read clear 1,20", k->name);
        ct_print_floats(label, readback + (20 * W + 1) * 4, 4);
        sprintf(label, "%s: read clear 44,30", k->name);
        ct_print_floats(label, readback + (30 * W + 44) * 4, 4);
        ct_check(k->name);
        {
            static const unsigned raw_kinds[5] = { 0, CT_RAW_U8, CT_RAW_U16, 0, CT_RAW_F32 };
            unsigned kind = k->channels == 1 ? CT_RAW_565 : raw_kinds[k->size];
            sprintf(label, "%s buffer", k->name);
            ct_raw_write(raw, label, kind, buf, (unsigned)(W * H * k->channels));
            sprintf(label, "%s glReadPixels", k->name);
            ct_raw_write(raw, label, CT_RAW_F32, readback, W * H * 4);
        }
        for (i = 0; i < W * H; i++) {
            int x = i % W, y = H - 1 - i / W;
            unsigned char *dst = canvas + ((size_t)y * KINDS * (W + 2) + n * (W + 2) + x) * 4;
            for (c = 0; c < 4; c++)
                dst[c] = to8(value(k, buf, i, c));
        }
        OSMesaDestroyContext(ctx);
        free(buf);
    }
    /* What else is taken: 3-channel buffers, and types a format does not take. */
    ctx = OSMesaCreateContextExt(OSMESA_RGB, 24, 8, 0, NULL);
    printf("RGB ubyte: make current %d\n", OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_BYTE, 4, 4));
    printf("RGB ushort: make current %d\n", OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_SHORT, 4, 4));
    printf("RGB float: make current %d\n", OSMesaMakeCurrent(ctx, small, GL_FLOAT, 4, 4));
    printf("RGB 565: make current %d\n", OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_SHORT_5_6_5, 4, 4));
    OSMesaDestroyContext(ctx);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    printf("RGBA 565: make current %d\n", OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_SHORT_5_6_5, 4, 4));
    printf("RGBA GL_SHORT: make current %d\n", OSMesaMakeCurrent(ctx, small, GL_SHORT, 4, 4));
    OSMesaDestroyContext(ctx);
    ctx = OSMesaCreateContextExt(OSMESA_RGB_565, 16, 0, 0, NULL);
    printf("565 ubyte: make current %d\n", OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_BYTE, 4, 4));
    OSMesaDestroyContext(ctx);
    if (raw)
        fclose(raw);
    ct_write_pam(out, KINDS * (W + 2), H, canvas, 0);
    free(canvas);
    return 0;
}
