/* drawpixels: glDrawPixels of every GL 1.x colour format and type (packed types too),
 * GL_COLOR_INDEX, GL_DEPTH_COMPONENT and GL_STENCIL_INDEX, under the unpack pixel store
 * (alignment, row length, skips, byte swapping), glPixelZoom (magnify, minify, mirror,
 * fractional factors), at clipped and scissored positions, through the depth and
 * stencil tests and blending, in display lists; errors and the zoom queries. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define W 256
#define H 192

/* An 8x8 RGBA test image: red along x, green along y, blue and alpha varying. */
static void make_rgba(unsigned char *img, int w, int h)
{
    int i, j;
    for (j = 0; j < h; j++) {
        for (i = 0; i < w; i++) {
            unsigned char *p = img + 4 * (j * w + i);
            p[0] = (unsigned char)(i * 255 / (w - 1));
            p[1] = (unsigned char)(j * 255 / (h - 1));
            p[2] = (unsigned char)(((i + j) * 37) & 0xFF);
            p[3] = (unsigned char)(255 - ((i * j * 11) & 0x7F));
        }
    }
}

/* Values 0..1 as each component type, 8x8 pixels of `comps` components. */
static float value(int i, int j, int c)
{
    return (float)((i * 7 + j * 13 + c * 29) % 64) / 63.0f;
}

static void draw_typed(int x, int y, GLenum format, int comps, GLenum type)
{
    union {
        GLubyte ub[8 * 8 * 4];
        GLbyte b[8 * 8 * 4];
        GLushort us[8 * 8 * 4];
        GLshort s[8 * 8 * 4];
        GLuint ui[8 * 8 * 4];
        GLint si[8 * 8 * 4];
        GLfloat f[8 * 8 * 4];
    } data;
    int i, j, c;
    for (j = 0; j < 8; j++) {
        for (i = 0; i < 8; i++) {
            for (c = 0; c < comps; c++) {
                int k = (j * 8 + i) * comps + c;
                float v = value(i, j, c);
                switch (type) {
                case GL_UNSIGNED_BYTE: data.ub[k] = (GLubyte)(v * 255.0f); break;
                case GL_BYTE: data.b[k] = (GLbyte)(v * 254.0f - 127.0f); break;
                case GL_UNSIGNED_SHORT: data.us[k] = (GLushort)(v * 65535.0f); break;
                case GL_SHORT: data.s[k] = (GLshort)(v * 65534.0f - 32767.0f); break;
                case GL_UNSIGNED_INT: data.ui[k] = (GLuint)((double)v * 4294967295.0); break;
                case GL_INT: data.si[k] = (GLint)((double)v * 4294967294.0 - 2147483647.0); break;
                default: data.f[k] = v * 1.25f - 0.1f; break;
                }
            }
        }
    }
    glWindowPos2i(x, y);
    glDrawPixels(8, 8, format, type, &data);
}

/* Packed pixels: (i * 37 + j * 91 + 5) scrambled into the type's width. */
static void draw_packed(int x, int y, GLenum format, GLenum type, int bytes)
{
    union {
        GLubyte b[64];
        GLushort s[64];
        GLuint i[64];
    } data;
    int k;
    for (k = 0; k < 64; k++) {
        unsigned v = (unsigned)(k * 2654435761u + 12345u);
        if (bytes == 1)
            data.b[k] = (GLubyte)(v >> 24);
        else if (bytes == 2)
            data.s[k] = (GLushort)(v >> 16);
        else
            data.i[k] = v;
    }
    glWindowPos2i(x, y);
    glDrawPixels(8, 8, format, type, &data);
}

static void zoomed(int x, int y, float zx, float zy, const unsigned char *img)
{
    glPixelZoom(zx, zy);
    glWindowPos2i(x, y);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(1.0f, 1.0f);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    unsigned char img[8 * 8 * 4];
    unsigned char big[24 * 20 * 4];
    GLfloat zoom[2];
    GLuint list;
    int i;

    make_rgba(img, 8, 8);
    make_rgba(big, 24, 20);

    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    ct_pixel_projection(0, 0, W, H);

    /* Row 1: every colour format with GL_UNSIGNED_BYTE, then with GL_FLOAT. */
    {
        static const GLenum formats[] = {GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_RED,
                                         GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE,
                                         GL_LUMINANCE_ALPHA};
        static const int comps[] = {4, 3, 4, 3, 1, 1, 1, 1, 1, 2};
        for (i = 0; i < 10; i++) {
            draw_typed(2 + 10 * i, 182, formats[i], comps[i], GL_UNSIGNED_BYTE);
            draw_typed(2 + 10 * i, 172, formats[i], comps[i], GL_FLOAT);
        }
    }

    /* Row 2: every type with GL_RGBA and GL_LUMINANCE_ALPHA. */
    {
        static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT,
                                       GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
        for (i = 0; i < 7; i++) {
            draw_typed(110 + 10 * i, 182, GL_RGBA, 4, types[i]);
            draw_typed(110 + 10 * i, 172, GL_LUMINANCE_ALPHA, 2, types[i]);
            draw_typed(180 + 10 * i, 172, GL_BGR, 3, types[i]);
        }
    }

    /* Row 3: the packed types. */
    draw_packed(2, 162, GL_RGB, GL_UNSIGNED_BYTE_3_3_2, 1);
    draw_packed(12, 162, GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, 1);
    draw_packed(22, 162, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 2);
    draw_packed(32, 162, GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, 2);
    draw_packed(42, 162, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, 2);
    draw_packed(52, 162, GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV, 2);
    draw_packed(62, 162, GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, 2);
    draw_packed(72, 162, GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, 2);
    draw_packed(82, 162, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, 4);
    draw_packed(92, 162, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, 4);
    draw_packed(102, 162, GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, 4);
    draw_packed(112, 162, GL_BGRA, GL_UNSIGNED_INT_2_10_10_10_REV, 4);
    draw_packed(122, 162, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, 2);
    draw_packed(132, 162, GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, 4);

    /* Unpack parameters on a 24x20 image: a 9x7 window of it. */
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 24);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 5);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 3);
    glWindowPos2i(150, 160);
    glDrawPixels(9, 7, GL_RGBA, GL_UNSIGNED_BYTE, big);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    {
        /* GL_RGB rows of 5 pixels: 15 bytes, padded to 16 (alignment 4 and 8) or not. */
        unsigned char rgb[16 * 6];
        for (i = 0; i < (int)sizeof rgb; i++)
            rgb[i] = (unsigned char)(i * 53 + 7);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glWindowPos2i(162, 160);
        glDrawPixels(5, 6, GL_RGB, GL_UNSIGNED_BYTE, rgb);
        /* Another copy: Mesa's glDrawPixels cache would take the same pointer and
         * bytes for the same image, whatever the alignment. */
        unsigned char rgb8[16 * 6];
        memcpy(rgb8, rgb, sizeof rgb8);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
        glWindowPos2i(170, 160);
        glDrawPixels(5, 6, GL_RGB, GL_UNSIGNED_BYTE, rgb8);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    }
    {
        /* Byte-swapped GL_UNSIGNED_SHORT and GL_FLOAT. */
        GLushort us[16];
        GLfloat f[16];
        for (i = 0; i < 16; i++) {
            GLushort v = (GLushort)(i * 4099);
            us[i] = (GLushort)((v >> 8) | (v << 8));
            {
                GLfloat x = (float)i / 15.0f;
                unsigned char *p = (unsigned char *)&x, *q = (unsigned char *)&f[i];
                q[0] = p[3]; q[1] = p[2]; q[2] = p[1]; q[3] = p[0];
            }
        }
        glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
        glWindowPos2i(178, 160);
        glDrawPixels(4, 4, GL_LUMINANCE, GL_UNSIGNED_SHORT, us);
        glWindowPos2i(184, 160);
        glDrawPixels(4, 4, GL_LUMINANCE, GL_FLOAT, f);
        glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    }

    /* Zoom: magnify, minify, mirror, fractional. */
    zoomed(2, 100, 3.0f, 3.0f, img);
    zoomed(30, 100, 2.0f, 1.0f, img);
    zoomed(64, 124, -2.0f, 1.0f, img);
    zoomed(66, 124, 1.0f, -3.0f, img);
    zoomed(80, 100, -1.0f, -1.0f, img);
    zoomed(88, 100, 0.5f, 0.5f, img);
    zoomed(94, 100, 1.5f, 1.5f, img);
    zoomed(108, 100, 2.5f, 0.75f, img);
    zoomed(130, 100, 0.3f, 2.6f, img);
    zoomed(140, 100, -0.5f, 1.5f, img);
    zoomed(150, 100, 1.25f, -2.25f, img);
    zoomed(170, 100, 1.0f / 3.0f, 1.0f / 3.0f, img);
    zoomed(175, 100, 4.0f, 0.5f, img);
    glGetFloatv(GL_ZOOM_X, &zoom[0]);
    glGetFloatv(GL_ZOOM_Y, &zoom[1]);
    ct_print_floats("zoom after reset", zoom, 2);
    glPixelZoom(1.5f, -0.5f);
    glGetFloatv(GL_ZOOM_X, &zoom[0]);
    glGetFloatv(GL_ZOOM_Y, &zoom[1]);
    ct_print_floats("zoom", zoom, 2);
    glPixelZoom(1.0f, 1.0f);

    /* Rounded raster positions, off-window and scissored images. */
    glRasterPos2f(212.5f, 130.49f);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glRasterPos2f(222.4999f, 130.5f);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glWindowPos2i(-4, 90);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glWindowPos2i(W - 3, 90);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
    zoomed(W - 10, H - 6, 2.5f, 1.5f, img);
    zoomed(-7, 60, 1.5f, 0.5f, img);
    glEnable(GL_SCISSOR_TEST);
    glScissor(236, 100, 6, 5);
    glWindowPos2i(234, 98);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glDisable(GL_SCISSOR_TEST);

    /* An invalid raster position draws nothing. */
    glRasterPos2f(-1.0f, 50.0f);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);

    /* Depth: a depth image under GL_LESS against a quad at 0.5, with the raster colour;
     * then a colour image at the raster z behind and in front of the quad. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColor3f(0.3f, 0.3f, 0.3f);
    glRectf(2.0f, 40.0f, 60.0f, 58.0f);
    {
        GLfloat d[16 * 8];
        GLushort ds[16 * 8];
        for (i = 0; i < 16 * 8; i++) {
            d[i] = (float)(i % 16) / 15.0f;
            ds[i] = (GLushort)((i % 16) * 4369);
        }
        glColor3f(1.0f, 0.5f, 0.0f);
        glWindowPos2i(4, 42);
        glDrawPixels(16, 8, GL_DEPTH_COMPONENT, GL_FLOAT, d);
        glColor3f(0.0f, 0.5f, 1.0f);
        glPixelZoom(1.5f, 1.0f);
        glWindowPos2i(24, 42);
        glDrawPixels(16, 8, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, ds);
        glPixelZoom(1.0f, 1.0f);
    }
    glRasterPos3f(4.0f, 51.0f, 0.5f); /* window z 0.25 */
    glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glRasterPos3f(14.0f, 51.0f, -0.5f); /* window z 0.75 */
    glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glDisable(GL_DEPTH_TEST);
    {
        GLuint z[4];
        glReadPixels(4, 42, 4, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z);
        printf("depth after draw: %08x %08x %08x %08x\n", z[0], z[1], z[2], z[3]);
    }

    /* Stencil: an index image (with zoom and a write mask), then quads where it
     * equals 0x11 and 0x22. */
    {
        GLubyte s[12 * 6];
        for (i = 0; i < 12 * 6; i++)
            s[i] = (GLubyte)((i % 3 == 0) ? 0x11 : (i % 3 == 1) ? 0x22 : 0x33);
        glWindowPos2i(70, 40);
        glDrawPixels(12, 6, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
        glPixelZoom(2.0f, 1.5f);
        glWindowPos2i(86, 40);
        glDrawPixels(12, 6, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
        glPixelZoom(1.0f, 1.0f);
        glStencilMask(0x0F);
        glWindowPos2i(112, 40);
        glDrawPixels(12, 6, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
        glStencilMask(0xFF);
    }
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 0x11, 0xFF);
    glColor3f(1.0f, 0.2f, 0.2f);
    glRectf(68.0f, 38.0f, 130.0f, 52.0f);
    glStencilFunc(GL_EQUAL, 0x22, 0xFF);
    glColor3f(0.2f, 1.0f, 0.2f);
    glRectf(68.0f, 38.0f, 130.0f, 52.0f);
    glStencilFunc(GL_EQUAL, 0x01, 0xFF);
    glColor3f(0.2f, 0.2f, 1.0f);
    glRectf(68.0f, 38.0f, 130.0f, 52.0f);
    glDisable(GL_STENCIL_TEST);
    {
        GLubyte s[4];
        glReadPixels(70, 40, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
        printf("stencil after draw: %02x %02x %02x %02x\n", s[0], s[1], s[2], s[3]);
    }

    /* Colour indices draw as (0, 0, 0, 0) through Mesa's default pixel maps. */
    {
        GLubyte ci[16];
        GLubyte bits[2] = {0xA5, 0x3C};
        for (i = 0; i < 16; i++)
            ci[i] = (GLubyte)i;
        glWindowPos2i(140, 40);
        glDrawPixels(4, 4, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, ci);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glWindowPos2i(146, 40);
        glDrawPixels(8, 2, GL_COLOR_INDEX, GL_BITMAP, bits);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    }

    /* Blending with the image's alpha. */
    glColor3f(0.8f, 0.8f, 0.2f);
    glRectf(160.0f, 38.0f, 200.0f, 60.0f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glWindowPos2i(164, 40);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
    zoomed(176, 40, 2.0f, 2.0f, img);
    glDisable(GL_BLEND);

    /* A display list copies the image when compiled. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glEndList();
    memset(img, 0, sizeof img);
    for (i = 0; i < 3; i++) {
        glWindowPos2i(210 + 12 * i, 40);
        glCallList(list);
    }

    /* Errors. */
    glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
    ct_check("negative width");
    glDrawPixels(1, 1, 0x1234, GL_UNSIGNED_BYTE, img);
    ct_check("bad format");
    glDrawPixels(1, 1, GL_RGBA, 0x1234, img);
    ct_check("bad type");
    glDrawPixels(1, 1, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, img);
    ct_check("packed type of the wrong size");
    glDrawPixels(1, 1, GL_RGBA, GL_BITMAP, img);
    ct_check("GL_BITMAP colour");
    glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_BITMAP, img);
    ct_check("GL_BITMAP depth");
    glBegin(GL_POINTS);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glEnd();
    ct_check("inside glBegin");
    glDrawPixels(0, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    ct_check("empty image");
    {
        /* A context without depth and stencil buffers. */
        OSMesaContext bare = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
        unsigned char buf[4 * 4 * 4];
        GLfloat d = 0.5f;
        if (!OSMesaMakeCurrent(bare, buf, GL_UNSIGNED_BYTE, 4, 4))
            ct_die("OSMesaMakeCurrent failed");
        glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d);
        ct_check("no depth buffer");
        glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, img);
        ct_check("no stencil buffer");
        glDrawPixels(-1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, img);
        ct_check("no stencil buffer, negative width");
        glDrawPixels(1, 1, GL_STENCIL_INDEX, 0x1234, img);
        ct_check("no stencil buffer, bad type");
        OSMesaDestroyContext(bare);
        if (!OSMesaMakeCurrent(win.ctx, win.buf, GL_UNSIGNED_BYTE, W, H))
            ct_die("OSMesaMakeCurrent failed");
    }
    ct_check("no error");

    ct_finish(&win, out);
    return 0;
}
