/* readpixels_store: glPixelStorei pack state with glReadPixels:
 * GL_PACK_ALIGNMENT 1/2/4/8 (row padding left untouched), ROW_LENGTH,
 * SKIP_PIXELS, SKIP_ROWS, SWAP_BYTES (SHORT, FLOAT, depth as USHORT, stencil
 * as UINT and USHORT), all combined, and
 * regions partly or wholly outside the 37x29 window (bytes for pixels outside
 * stay as the 0xcd sentinel). Every pixel of the window has its own colour. */
#include "common.h"

#define WIN_W 37
#define WIN_H 29

static unsigned char buf[4096];

static void reset_pack(void)
{
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
}

/* Reads (x, y, w, h) and prints the first `bytes` bytes of the buffer in
 * groups of `group`. */
static void read_print(const char *label, int x, int y, int w, int h, GLenum format,
                       GLenum type, int bytes, int group)
{
    int i;
    memset(buf, 0xCD, sizeof buf);
    glReadPixels(x, y, w, h, format, type, buf);
    printf("%s:", label);
    for (i = 0; i < bytes; i++)
        printf("%s%02x", (i % group == 0) ? " " : "", buf[i]);
    printf("\n");
    ct_check("  error");
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(WIN_W, WIN_H);
    int x, y, a;

    /* Pixel (x, y) = (8x + 3, 8y + 5, x ^ y, 255 - x - y) via scissored clears. */
    glEnable(GL_SCISSOR_TEST);
    for (y = 0; y < WIN_H; y++) {
        for (x = 0; x < WIN_W; x++) {
            glScissor(x, y, 1, 1);
            glClearColor((8 * x + 3) / 255.0f, (8 * y + 5) / 255.0f, (x ^ y) / 255.0f,
                         (255 - x - y) / 255.0f);
            glClear(GL_COLOR_BUFFER_BIT);
        }
    }
    glDisable(GL_SCISSOR_TEST);
    glClearDepth(0.5);
    glClearStencil(0xA5);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    ct_check("setup");

    /* Alignment: 3 RGB pixels = 9 bytes a row, 2 rows. */
    for (a = 1; a <= 8; a *= 2) {
        char label[64];
        reset_pack();
        glPixelStorei(GL_PACK_ALIGNMENT, a);
        sprintf(label, "align %d RGB 3x2", a);
        read_print(label, 1, 2, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, 36, 3);
        sprintf(label, "align %d RED 5x3", a);
        read_print(label, 4, 1, 5, 3, GL_RED, GL_UNSIGNED_BYTE, 28, 1);
    }
    reset_pack();
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    read_print("align 8 RGB USHORT 3x2", 1, 2, 3, 2, GL_RGB, GL_UNSIGNED_SHORT, 48, 6);

    /* Row length. */
    reset_pack();
    glPixelStorei(GL_PACK_ROW_LENGTH, 5);
    read_print("row length 5, RGBA 3x3", 0, 0, 3, 3, GL_RGBA, GL_UNSIGNED_BYTE, 64, 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    read_print("row length 5 align 1, RGB 2x3", 0, 0, 2, 3, GL_RGB, GL_UNSIGNED_BYTE, 48, 3);

    /* Skip pixels / rows (need a row length to be meaningful). */
    reset_pack();
    glPixelStorei(GL_PACK_ROW_LENGTH, 4);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_PACK_SKIP_ROWS, 2);
    read_print("row length 4 skip 1 px 2 rows, RGBA 2x2", 10, 10, 2, 2, GL_RGBA,
               GL_UNSIGNED_BYTE, 64, 4);
    reset_pack();
    glPixelStorei(GL_PACK_SKIP_PIXELS, 3);
    read_print("skip 3 px, no row length, GREEN 4x2", 0, 5, 4, 2, GL_GREEN, GL_UNSIGNED_BYTE,
               24, 1);

    /* Swap bytes. */
    reset_pack();
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
    read_print("swap, RGBA UNSIGNED_BYTE 2x1", 7, 3, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, 12, 4);
    read_print("swap, RGBA UNSIGNED_SHORT 2x1", 7, 3, 2, 1, GL_RGBA, GL_UNSIGNED_SHORT, 20, 2);
    read_print("swap, RED UNSIGNED_INT 3x1", 7, 3, 3, 1, GL_RED, GL_UNSIGNED_INT, 16, 4);
    read_print("swap, ALPHA 1.0 FLOAT 1x1", 0, 0, 1, 1, GL_ALPHA, GL_FLOAT, 8, 4);
    read_print("swap, RGB SHORT 1x1", 7, 3, 1, 1, GL_RGB, GL_SHORT, 8, 2);
    read_print("swap, DEPTH 0.5 UNSIGNED_SHORT 1x1", 0, 0, 1, 1, GL_DEPTH_COMPONENT,
               GL_UNSIGNED_SHORT, 8, 2);
    read_print("swap, STENCIL 0xa5 UNSIGNED_INT 1x1", 0, 0, 1, 1, GL_STENCIL_INDEX,
               GL_UNSIGNED_INT, 8, 4);
    read_print("swap, STENCIL 0xa5 UNSIGNED_SHORT 1x1", 0, 0, 1, 1, GL_STENCIL_INDEX,
               GL_UNSIGNED_SHORT, 4, 2);

    /* Everything at once. */
    reset_pack();
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glPixelStorei(GL_PACK_ROW_LENGTH, 3);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
    read_print("combined, BGR UNSIGNED_SHORT 2x2", 20, 20, 2, 2, GL_BGR, GL_UNSIGNED_SHORT, 64, 2);

    /* Regions partly outside the window: only the inside pixels are written
     * (at the place they would have in the full region). */
    reset_pack();
    read_print("outside lower-left, RGBA 4x3 at -2,-1", -2, -1, 4, 3, GL_RGBA,
               GL_UNSIGNED_BYTE, 52, 4);
    read_print("outside upper-right, RGBA 4x3 at 35,27", WIN_W - 2, WIN_H - 2, 4, 3, GL_RGBA,
               GL_UNSIGNED_BYTE, 52, 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    read_print("outside left, RGB 3x2 at -1,10 align 1", -1, 10, 3, 2, GL_RGB,
               GL_UNSIGNED_BYTE, 21, 3);
    read_print("wholly outside, RGBA 2x2 at 40,40", 40, 40, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, 20,
               4);
    read_print("wholly outside, RGBA 2x2 at -5,-5", -5, -5, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, 20,
               4);
    reset_pack();
    glPixelStorei(GL_PACK_ROW_LENGTH, 6);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    read_print("outside with row length 6 skip 1, RGBA 3x2 at -1,-1", -1, -1, 3, 2, GL_RGBA,
               GL_UNSIGNED_BYTE, 56, 4);
    reset_pack();
    read_print("zero width", 0, 0, 0, 2, GL_RGBA, GL_UNSIGNED_BYTE, 8, 4);
    ct_finish(&win, out);
    return 0;
}
