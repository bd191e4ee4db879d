/* rasterpos_bitmap: glRasterPos (every form, ortho and perspective, clipping to the view
 * volume, lit raster colour), glWindowPos, glBitmap with the unpack pixel store
 * (alignment, row length, skips, LSB first), fractional positions and origins, xmove /
 * ymove, a bitmap-font string drawn the way freeglut's glutBitmapCharacter does it,
 * bitmaps through scissor, depth, stencil and blending, invalid raster positions,
 * display lists, queries and errors. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define W 240
#define H 180

/* A 5x7 font (rows top first), enough for the test string. */
static const char *glyph(char c)
{
    switch (c) {
    case 'H': return "#...##...##...#######...##...##...#";
    case 'E': return "######....#....####.#....#....#####";
    case 'L': return "#....#....#....#....#....#....#####";
    case 'O': return ".###.#...##...##...##...##...#.###.";
    case 'W': return "#...##...##...##.#.##.#.##.#.#.#.#.";
    case 'R': return "####.#...##...#####.#.#..#..#.#...#";
    case 'D': return "####.#...##...##...##...##...#####.";
    case 'G': return ".###.#...##....#.####...##...#.###.";
    case 'K': return "#...##..#.#.#..##...#.#..#..#.#...#";
    case '!': return "..#....#....#....#....#.........#..";
    default: return "...................................";
    }
}

/* Packs a 5x7 glyph as GL wants it: bottom row first, MSB first, rows of `stride`
 * bytes (at least 1). */
static void pack_glyph(char c, unsigned char *out, int stride)
{
    const char *g = glyph(c);
    int row, col;
    memset(out, 0, (size_t)(7 * stride));
    for (row = 0; row < 7; row++) {
        for (col = 0; col < 5; col++) {
            if (g[(6 - row) * 5 + col] == '#')
                out[row * stride] |= (unsigned char)(0x80 >> col);
        }
    }
}

/* freeglut's glutBitmapCharacter, for a 5x7 font with 6-pixel advance. */
static void bitmap_char(char c)
{
    unsigned char face[7];
    pack_glyph(c, face, 1);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBitmap(5, 7, 0.0f, 1.0f, 6.0f, 0.0f, face);
    glPopClientAttrib();
}

static void text(const char *s)
{
    for (; *s; s++)
        bitmap_char(*s);
}

static void print_raster(const char *label)
{
    GLfloat v[4];
    GLint valid = -1;
    char name[96];
    glGetFloatv(GL_CURRENT_RASTER_POSITION, v);
    glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    sprintf(name, "%s pos", label);
    ct_print_floats(name, v, 4);
    printf("%s valid: %d\n", label, valid);
}

static void print_raster_all(const char *label)
{
    GLfloat v[4];
    char name[96];
    print_raster(label);
    glGetFloatv(GL_CURRENT_RASTER_COLOR, v);
    sprintf(name, "%s colour", label);
    ct_print_floats(name, v, 4);
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, v);
    sprintf(name, "%s texcoord", label);
    ct_print_floats(name, v, 4);
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, v);
    sprintf(name, "%s distance", label);
    ct_print_floats(name, v, 1);
}

/* A 13x9 test pattern: bit (i, j) set when (i * 3 + j * 5) % 7 < 3, packed with the
 * given unpack parameters into `out` (zeroed first, `size` bytes). */
static void pack_pattern(unsigned char *out, int size, int alignment, int row_length,
                         int skip_rows, int skip_pixels, int lsb_first)
{
    int len = row_length ? row_length : 13;
    int stride = ((len + 7) / 8 + alignment - 1) / alignment * alignment;
    int i, j;
    memset(out, 0, (size_t)size);
    for (j = 0; j < 9; j++) {
        for (i = 0; i < 13; i++) {
            int bit = skip_pixels + i;
            unsigned char *b = out + (skip_rows + j) * stride + bit / 8;
            if ((i * 3 + j * 5) % 7 < 3)
                *b |= (unsigned char)(lsb_first ? 1 << (bit % 8) : 0x80 >> (bit % 8));
        }
    }
}

static void pattern_with_store(int x, int y, int alignment, int row_length, int skip_rows,
                               int skip_pixels, int lsb_first)
{
    unsigned char data[256];
    pack_pattern(data, sizeof data, alignment, row_length, skip_rows, skip_pixels,
                 lsb_first);
    glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, row_length);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, skip_rows);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, skip_pixels);
    glPixelStorei(GL_UNPACK_LSB_FIRST, lsb_first);
    glRasterPos2i(x, y);
    glBitmap(13, 9, 0, 0, 0, 0, data);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    unsigned char block[4 * 6];
    unsigned char list_data[7];
    GLuint list;
    int i;

    print_raster_all("initial");
    {
        GLfloat z[2];
        glGetFloatv(GL_ZOOM_X, &z[0]);
        glGetFloatv(GL_ZOOM_Y, &z[1]);
        ct_print_floats("zoom", z, 2);
    }

    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    ct_pixel_projection(0, 0, W, H);

    /* A bitmap-font string, and the raster position it leaves. */
    glColor3f(1.0f, 1.0f, 0.3f);
    glRasterPos2i(8, 165);
    text("HELLO WORLD!");
    print_raster("after text");

    /* Fractional raster positions and origins: floor(x + 1e-4 - xorig). */
    glColor3f(0.4f, 0.9f, 1.0f);
    glRasterPos2f(8.4999f, 150.5f);
    text("GOOD");
    glRasterPos2f(38.99995f, 150.0f);
    text("GOOD");
    glRasterPos2f(70.0f, 149.9998f);
    text("GOOD");
    glColor3f(1.0f, 0.5f, 0.2f);
    for (i = 0; i < 6; i++) {
        unsigned char face[7];
        pack_glyph("HELLOW"[i], face, 1);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glRasterPos2f(104.0f + 9.0f * (float)i, 150.0f);
        glBitmap(5, 7, 0.25f * (float)i, -0.75f * (float)i + 0.5f, 0, 0, face);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);

    /* xmove/ymove walk the raster position; a NULL or empty bitmap still moves it. */
    glColor3f(0.9f, 0.3f, 0.9f);
    glRasterPos2i(170, 140);
    for (i = 0; i < 5; i++) {
        unsigned char face[7];
        pack_glyph('O', face, 1);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glBitmap(5, 7, 0, 0, 4.5f, 3.25f, face);
    }
    glBitmap(0, 0, 0, 0, 2.5f, -1.0f, NULL);
    glBitmap(8, 8, 0, 0, 1.0f, 1.0f, NULL);
    print_raster("after moves");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);

    /* Unpack parameters. */
    glColor3f(1.0f, 1.0f, 1.0f);
    pattern_with_store(8, 118, 4, 0, 0, 0, 0);
    pattern_with_store(26, 118, 1, 0, 0, 0, 0);
    pattern_with_store(44, 118, 2, 0, 0, 0, 0);
    pattern_with_store(62, 118, 8, 0, 0, 0, 0);
    pattern_with_store(80, 118, 4, 0, 0, 0, 1);
    pattern_with_store(98, 118, 1, 21, 0, 0, 0);
    pattern_with_store(116, 118, 4, 20, 2, 5, 0);
    pattern_with_store(134, 118, 2, 17, 1, 3, 1);
    pattern_with_store(152, 118, 1, 0, 3, 7, 0);

    /* The raster colour is latched by glRasterPos. */
    glColor3f(1.0f, 0.0f, 0.0f);
    glRasterPos2i(8, 100);
    glColor3f(0.0f, 1.0f, 0.0f);
    text("RED");
    text("RED");
    glRasterPos2i(50, 100);
    text("GREEN");
    /* Unclamped current colour in the raster colour, clamped when drawn. */
    glColor4f(2.0f, -1.0f, 0.5f, 1.0f);
    glRasterPos2i(90, 100);
    print_raster_all("unclamped");
    text("HOLD");
    glWindowPos2i(120, 100);
    print_raster_all("window pos");
    text("HOLD");

    /* Invalid raster positions draw nothing and do not move. */
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos2f(-10.0f, 90.0f);
    print_raster("invalid");
    text("WWWW");
    print_raster("invalid after text");
    glRasterPos3f(20.0f, 90.0f, 2.0f);
    print_raster("outside z");
    text("WWWW");
    glRasterPos2f((float)W, 90.0f);
    print_raster("on the right edge");

    /* glWindowPos outside the window is valid; the bitmap is clipped. */
    glColor3f(0.3f, 1.0f, 0.3f);
    glWindowPos2i(-3, 84);
    text("HOLD");
    glWindowPos2f(W - 10.5f, 84.0f);
    text("HOLD");
    glWindowPos3f(100.0f, H - 4.0f, 0.5f);
    text("DEEP");
    print_raster("window pos top");
    {
        GLint iv[2] = {150, 84};
        GLshort sv[3] = {160, 84, 0};
        GLfloat fv[2] = {170.0f, 84.0f};
        GLdouble dv[3] = {180.0, 84.0, 1.0};
        glWindowPos2iv(iv);
        text("H");
        glWindowPos3sv(sv);
        text("E");
        glWindowPos2fv(fv);
        text("L");
        glWindowPos3dv(dv);
        text("O");
        print_raster("window pos dv");
    }

    /* Scissor. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 70, 40, 5);
    glColor3f(1.0f, 0.8f, 0.0f);
    glRasterPos2i(8, 68);
    text("WORLD");
    glDisable(GL_SCISSOR_TEST);

    /* Depth: a quad at window z 0.5; bitmaps in front of it draw, behind do not. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColor3f(0.2f, 0.2f, 0.5f);
    glRectf(60.0f, 60.0f, 150.0f, 80.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos3f(62.0f, 70.0f, 0.5f); /* window z 0.25 */
    text("FRONT");
    glRasterPos3f(62.0f, 62.0f, -0.5f); /* window z 0.75 */
    text("BACK");
    glDepthMask(GL_FALSE);
    glRasterPos3f(100.0f, 62.0f, 0.9f);
    text("MASK");
    /* (Mesa's bitmap cache would draw these with the state of the next glBitmap.) */
    glFlush();
    glDepthMask(GL_TRUE);
    glDisable(GL_DEPTH_TEST);

    /* Stencil: bitmaps mark the stencil buffer, then a quad shows where. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    /* (A second raster colour: Mesa batches bitmaps of one colour and z into a cache
     * and draws the union once, so overlapping bitmaps of one colour count once.) */
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos2i(160, 62);
    text("DOG");
    glColor3f(0.9f, 0.9f, 0.9f);
    glRasterPos2i(162, 63);
    text("DOG");
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilFunc(GL_EQUAL, 2, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(1.0f, 0.2f, 0.2f);
    glRectf(155.0f, 55.0f, 200.0f, 75.0f);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glColor3f(0.2f, 1.0f, 0.2f);
    glRectf(155.0f, 55.0f, 200.0f, 75.0f);
    glDisable(GL_STENCIL_TEST);

    /* Blending with the raster colour's alpha. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1.0f, 1.0f, 1.0f, 0.5f);
    glRasterPos2i(8, 50);
    for (i = 0; i < 4; i++) {
        memset(block, 0xFF, sizeof block);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glBitmap(20, 6, 0, 0, 10, 6, block);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    /* Mesa draws cached bitmaps with the state of its next flush point; glFlush draws
     * these before blending is turned off. */
    glFlush();
    glDisable(GL_BLEND);

    /* Lit raster colour. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    {
        GLfloat diffuse[4] = {0.9f, 0.6f, 0.1f, 1.0f};
        GLfloat position[4] = {0.3f, 0.5f, 1.0f, 0.0f};
        glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
        glLightfv(GL_LIGHT0, GL_POSITION, position);
    }
    glNormal3f(0.0f, 0.0f, 1.0f);
    glRasterPos2i(70, 45);
    glDisable(GL_LIGHTING);
    print_raster_all("lit");
    text("LIGHT");

    /* Every glRasterPos form. */
    glColor3f(0.6f, 0.6f, 1.0f);
    {
        GLshort s2[2] = {8, 30}, s3[3] = {8, 30, 0}, s4[4] = {16, 60, 0, 2};
        GLint i2[2] = {8, 30}, i3[3] = {8, 30, 0}, i4[4] = {16, 60, 0, 2};
        GLfloat f2[2] = {8.5f, 30}, f3[3] = {8.5f, 30, 0}, f4[4] = {17, 60, 0, 2};
        GLdouble d2[2] = {8.25, 30}, d3[3] = {8.25, 30, 0}, d4[4] = {16.5, 60, 0, 2};
        int k = 0;
        glRasterPos2s(8, 30); text("H"); print_raster("2s");
        glRasterPos2sv(s2); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("E");
        glRasterPos3s(8, 30, 0); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("L");
        glRasterPos3sv(s3); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("L");
        glRasterPos4s(16, 60, 0, 2); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("O");
        glRasterPos4sv(s4); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("W");
        glRasterPos2i(8, 30); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("O");
        glRasterPos2iv(i2); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("R");
        glRasterPos3i(8, 30, 0); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("L");
        glRasterPos3iv(i3); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("D");
        glRasterPos4i(16, 60, 0, 2); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("H");
        glRasterPos4iv(i4); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("E");
        glRasterPos2f(8.5f, 30); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("L");
        glRasterPos2fv(f2); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("L");
        glRasterPos3f(8.5f, 30, 0); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("O");
        glRasterPos3fv(f3); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("W");
        glRasterPos4f(17, 60, 0, 2); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("O");
        glRasterPos4fv(f4); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("R");
        glRasterPos2d(8.25, 30); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("L");
        glRasterPos2dv(d2); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("D");
        glRasterPos3d(8.25, 30, 0); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("H");
        glRasterPos3dv(d3); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("E");
        glRasterPos4d(16.5, 60, 0, 2); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("L");
        glRasterPos4dv(d4); glBitmap(0, 0, 0, 0, 7.0f * ++k, 0, NULL); text("L");
        print_raster("4dv");
    }

    /* A display list copies the bitmap when compiled and takes the raster position from
     * the matrices when called. */
    pack_glyph('W', list_data, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glColor3f(1.0f, 0.6f, 0.6f);
    glRasterPos2i(0, 0);
    glBitmap(5, 7, 0, 0, 6, 0, list_data);
    glPixelZoom(2.0f, 2.0f);
    glEndList();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    memset(list_data, 0, sizeof list_data);
    for (i = 0; i < 4; i++) {
        glLoadIdentity();
        glTranslatef(180.0f + 12.0f * (float)(i % 2), 20.0f + 10.0f * (float)(i / 2), 0.0f);
        glCallList(list);
    }
    glLoadIdentity();
    print_raster("after list");
    {
        GLfloat z[2];
        glGetFloatv(GL_ZOOM_X, &z[0]);
        glGetFloatv(GL_ZOOM_Y, &z[1]);
        ct_print_floats("zoom after list", z, 2);
    }
    glPixelZoom(1.0f, 1.0f);

    /* Perspective: w and distance, and a raster position outside the near plane. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.75, 0.75, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1.0f, 1.0f, 1.0f);
    glTexCoord4f(0.5f, 0.25f, 0.0f, 1.0f);
    glRasterPos3f(0.5f, -0.25f, -3.0f);
    print_raster_all("perspective");
    text("FAR");
    glRasterPos3f(0.0f, 0.0f, -0.5f);
    print_raster("before the near plane");
    glRasterPos4f(0.25f, -0.5f, -2.0f, 0.5f);
    print_raster("w 0.5");
    text("W");
    {
        /* User clip planes make a raster position invalid too. */
        GLdouble eq[4] = {1.0, 0.0, 0.0, -0.2};
        glClipPlane(GL_CLIP_PLANE0, eq);
        glEnable(GL_CLIP_PLANE0);
        glRasterPos3f(0.1f, 0.5f, -3.0f);
        print_raster("outside a clip plane");
        text("WW");
        glRasterPos3f(0.7f, 0.5f, -3.0f);
        print_raster("inside a clip plane");
        text("OK");
        glDisable(GL_CLIP_PLANE0);
    }

    /* Errors. */
    glBitmap(-1, 2, 0, 0, 0, 0, NULL);
    ct_check("glBitmap negative width");
    glBegin(GL_POINTS);
    glRasterPos2i(1, 1);
    glEnd();
    ct_check("glRasterPos inside glBegin");
    glBegin(GL_POINTS);
    glBitmap(0, 0, 0, 0, 1, 1, NULL);
    glEnd();
    ct_check("glBitmap inside glBegin");
    glBegin(GL_POINTS);
    glWindowPos2i(1, 1);
    glEnd();
    ct_check("glWindowPos inside glBegin");
    glBegin(GL_POINTS);
    glPixelZoom(1, 1);
    glEnd();
    ct_check("glPixelZoom inside glBegin");
    ct_check("no error");

    ct_finish(&win, out);
    return 0;
}
