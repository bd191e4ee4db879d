/* readpixels_formats: glReadPixels of a known 4x2 pattern (set by scissored
 * clears of colour and depth) in every format GL_RGBA, RGB, BGRA, BGR, RED,
 * GREEN, BLUE, ALPHA, LUMINANCE, LUMINANCE_ALPHA, DEPTH_COMPONENT and every
 * type UNSIGNED_BYTE, BYTE, UNSIGNED_SHORT, SHORT, UNSIGNED_INT, INT, FLOAT.
 * Integer types print the raw bytes (little-endian) of each row, plus the 4
 * bytes after the image (must stay 0xcd); FLOAT prints the values.
 * Left out because Mesa's results there are float round-off, not GL rules:
 * LUMINANCE and LUMINANCE_ALPHA as UNSIGNED_INT / INT (Mesa overflows for
 * 1.0), and depth values other than 0 and 1 as integer types (only row 0,
 * which holds 0 and 1, is read for those). */
#include "common.h"

#define W 4
#define H 2

static const unsigned char colours[H][W][4] = {
    { { 255, 0, 0, 255 }, { 0, 255, 0, 128 }, { 0, 0, 255, 0 }, { 200, 100, 50, 25 } },
    { { 10, 20, 30, 40 }, { 128, 128, 128, 255 }, { 1, 2, 3, 4 }, { 255, 255, 255, 255 } },
};
static const double depths[H][W] = {
    { 0.0, 1.0, 1.0, 0.0 },
    { 1.0 / 3.0, 0.1, 0.9, 0.75 },
};

struct named { GLenum e; const char *name; int n; };

static const struct named formats[] = {
    { GL_RGBA, "RGBA", 4 }, { GL_RGB, "RGB", 3 }, { GL_BGRA, "BGRA", 4 },
    { GL_BGR, "BGR", 3 }, { GL_RED, "RED", 1 }, { GL_GREEN, "GREEN", 1 },
    { GL_BLUE, "BLUE", 1 }, { GL_ALPHA, "ALPHA", 1 }, { GL_LUMINANCE, "LUMINANCE", 1 },
    { GL_LUMINANCE_ALPHA, "LUMINANCE_ALPHA", 2 }, { GL_DEPTH_COMPONENT, "DEPTH_COMPONENT", 1 },
};
static const struct named types[] = {
    { GL_UNSIGNED_BYTE, "UNSIGNED_BYTE", 1 }, { GL_BYTE, "BYTE", 1 },
    { GL_UNSIGNED_SHORT, "UNSIGNED_SHORT", 2 }, { GL_SHORT, "SHORT", 2 },
    { GL_UNSIGNED_INT, "UNSIGNED_INT", 4 }, { GL_INT, "INT", 4 }, { GL_FLOAT, "FLOAT", 4 },
};

static void read_and_print(const struct named *f, const struct named *t, int h)
{
    unsigned char buf[512];
    int row_bytes = W * f->n * t->n;
    int stride = (row_bytes + 3) / 4 * 4;
    int y, i;
    memset(buf, 0xCD, sizeof buf);
    glReadPixels(0, 0, W, h, f->e, t->e, buf);
    printf("%s/%s:", f->name, t->name);
    for (y = 0; y < h; y++) {
        const unsigned char *row = buf + y * stride;
        printf(" |");
        if (t->e == GL_FLOAT) {
            for (i = 0; i < W * f->n; i++) {
                float v;
                char tmp[32];
                memcpy(&v, row + i * 4, 4);
                ct_format_float(tmp, v, 5);
                printf(" %s", tmp);
            }
        } else {
            for (i = 0; i < row_bytes; i++)
                printf("%s%02x", (i % (f->n * t->n) == 0) ? " " : "", row[i]);
        }
    }
    printf(" | tail");
    for (i = h * stride; i < h * stride + 4; i++)
        printf(" %02x", buf[i]);
    printf("\n");
    ct_check("  error");
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(64, 32);
    unsigned fi, ti;
    int x, y;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    for (y = 0; y < H; y++) {
        for (x = 0; x < W; x++) {
            const unsigned char *c = colours[y][x];
            glScissor(x, y, 1, 1);
            glClearColor(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, c[3] / 255.0f);
            glClearDepth(depths[y][x]);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        }
    }
    /* A larger copy of the pattern for the image. */
    for (y = 0; y < H; y++) {
        for (x = 0; x < W; x++) {
            const unsigned char *c = colours[y][x];
            glScissor(8 + x * 14, 8 + y * 12, 14, 12);
            glClearColor(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, c[3] / 255.0f);
            glClear(GL_COLOR_BUFFER_BIT);
        }
    }
    glDisable(GL_SCISSOR_TEST);
    ct_check("setup");

    for (fi = 0; fi < sizeof formats / sizeof formats[0]; fi++) {
        for (ti = 0; ti < sizeof types / sizeof types[0]; ti++) {
            GLenum f = formats[fi].e, t = types[ti].e;
            int luminance = f == GL_LUMINANCE || f == GL_LUMINANCE_ALPHA;
            if (luminance && (t == GL_UNSIGNED_INT || t == GL_INT))
                continue;
            read_and_print(&formats[fi], &types[ti],
                           f == GL_DEPTH_COMPONENT && t != GL_FLOAT ? 1 : H);
        }
    }
    ct_finish(&win, out);
    return 0;
}
